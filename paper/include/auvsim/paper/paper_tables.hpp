// The paper's Tables 4 and 5 as data (data/paper/paper_tables.json): the one reader that the
// reproduction report and the calibration share.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace auvsim::paper {

class PaperTables {
 public:
  /// Reads the file; throws InputError for a missing file or invalid JSON.
  static PaperTables load(const std::string& path);

  bool has_case(int case_number) const;
  /// A metric ("IAE", "AVE", "ITAE", "ASSE") of an axis ("heading", "depth") for a family
  /// ("bc", "smc", "bismc"); NaN where the paper gives none.
  double value(int case_number, const std::string& family, const std::string& axis,
               const std::string& metric) const;
  /// The paper's whole entry for a case and family (for metrics.json); null if absent.
  nlohmann::json entry(int case_number, const std::string& family) const;

 private:
  nlohmann::json cases_;
};

}  // namespace auvsim::paper
