#include "auvsim/io/file_kind.hpp"

#include <string>
#include <vector>

#include "auvsim/core/error.hpp"
#include "auvsim/core/text.hpp"
#include "toml_reader.hpp"

namespace auvsim {

namespace {
/// In the order of FileKind's values.
const std::vector<std::string>& file_kind_names() {
  static const std::vector<std::string> names{"vehicle", "scenario", "profile", "campaign",
                                              "tuning"};
  return names;
}
}  // namespace

const char* to_string(FileKind kind) {
  const auto index = static_cast<std::size_t>(kind);
  return index < file_kind_names().size() ? file_kind_names()[index].c_str() : "unknown";
}

namespace {

FileKind kind_of(const toml::table& root, const std::string& path) {
  if (const toml::node* kind = root.get("kind")) {
    const std::vector<std::string>& kinds = file_kind_names();
    const auto name = kind->value_exact<std::string>();
    for (std::size_t i = 0; name && i < kinds.size(); ++i) {
      if (*name == kinds[i]) return static_cast<FileKind>(i);
    }
    throw InputError(path, static_cast<int>(kind->source().begin.line), "kind",
                     "unknown file kind '" + name.value_or("") + "'; " +
                         suggestion(name.value_or(""), kinds, true));
  }
  if (root.get_as<toml::table>("body") != nullptr) return FileKind::vehicle;
  if (root.contains("variables") || root.contains("optimiser")) return FileKind::tuning;
  if (root.contains("arms") || (root.contains("scenario") && root.contains("samples"))) {
    return FileKind::campaign;
  }
  // A table only a scenario has makes it a scenario, also when a required key (vehicle) is
  // missing: the scenario reader then names what is missing. A profile has only gains, the
  // prefilters' time constants and perhaps a vehicle.
  for (const char* axis : {"heading", "depth"}) {
    if (const toml::table* table = root.get_as<toml::table>(axis)) {
      if (table->contains("controller") || table->contains("reference")) return FileKind::scenario;
    }
  }
  for (const char* key :
       {"seed", "timing", "propulsion", "initial", "current", "metrics", "sensors", "guidance"}) {
    if (root.contains(key)) return FileKind::scenario;
  }
  return FileKind::profile;
}

}  // namespace

FileKind detect_file_kind(const std::string& path) {
  return kind_of(detail::parse_toml_file(path), path);
}

FileKind detect_file_kind_from_text(std::string_view text, const std::string& path) {
  return kind_of(detail::parse_toml_text(text, path), path);
}

}  // namespace auvsim
