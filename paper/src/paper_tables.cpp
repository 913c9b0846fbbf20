#include "auvsim/paper/paper_tables.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "auvsim/core/error.hpp"
#include "auvsim/paper/study.hpp"

namespace auvsim::paper {

PaperTables PaperTables::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "paper tables file not found");
  PaperTables tables;
  try {
    const nlohmann::json document = nlohmann::json::parse(in);
    tables.cases_ = document.at("cases");
  } catch (const nlohmann::json::exception& error) {
    throw InputError(path, 0, "", std::string("invalid paper tables: ") + error.what());
  }
  return tables;
}

bool PaperTables::has_case(int case_number) const {
  return cases_.contains(fmt::format("case{}", case_number));
}

nlohmann::json PaperTables::entry(int case_number, const std::string& family) const {
  const std::string key = fmt::format("case{}", case_number);
  if (!cases_.contains(key)) return nullptr;
  const nlohmann::json& c = cases_.at(key);
  const std::string name = display_name(family);
  return c.contains(name) ? c.at(name) : nlohmann::json();
}

double PaperTables::value(int case_number, const std::string& family, const std::string& axis,
                          const std::string& metric) const {
  const nlohmann::json e = entry(case_number, family);
  if (e.is_null() || !e.contains(axis) || !e.at(axis).contains(metric)) return std::nan("");
  return e.at(axis).at(metric).get<double>();
}

}  // namespace auvsim::paper
