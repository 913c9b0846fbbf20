// libFuzzer harness for the file loaders (docs/dependencies.md, "Fuzzing the file loaders").
// Each input is read as the text of one file by `validate`'s kind detection and by the vehicle
// (5-DOF and 6-DOF), scenario, profile and campaign loaders; a profile that loads is also applied
// to a scenario. A loader may reject an input only with InputError: any other exception, a crash or
// a sanitizer report is a finding. A file that a loader accepts must also be detected as that
// loader's kind, or `auvsim validate` would check it as the wrong kind.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "auvsim/campaign/campaign_file.hpp"
#include "auvsim/campaign/tuning.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/io/file_kind.hpp"
#include "auvsim/io/profile_file.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/io/vehicle_file.hpp"

namespace {

// The input poses as a file in data/scenarios/, so the shipped scenarios' vehicle paths
// ("../vehicles/sprite200.toml") resolve and their runs load a real vehicle.
const std::string input_path = AUVSIM_FUZZ_DATA_DIR "/scenarios/fuzz-input.toml";

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "loaders_fuzzer: %s\n", what);
  std::abort();
}

// Runs one loader: true if it accepted the input, false if it threw InputError.
template <class Load>
bool accepts(Load load) {
  try {
    load();
    return true;
  } catch (const auvsim::InputError& error) {
    if (std::string_view(error.what()).empty()) finding("an InputError with no message");
    if (error.line() < 0) finding("an InputError with a negative line");
    return false;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  using auvsim::FileKind;

  std::optional<FileKind> kind;
  accepts([&] { kind = auvsim::detect_file_kind_from_text(text, input_path); });

  if (accepts([&] { (void)auvsim::load_vehicle_from_text(text, input_path); }) &&
      kind != FileKind::vehicle) {
    finding("a file the vehicle loader accepts is not detected as a vehicle");
  }
  std::optional<auvsim::SixDofVehicle> six_dof;
  if (accepts([&] { six_dof = auvsim::load_six_dof_vehicle_from_text(text, input_path); })) {
    if (kind != FileKind::vehicle) {
      finding("a file the 6-DOF vehicle loader accepts is not detected as a vehicle");
    }
    const auvsim::SixDofRigidBody body(*six_dof);  // a validated vehicle always builds
    (void)body;
  }
  if (accepts([&] { (void)auvsim::load_scenario_from_text(text, input_path); }) &&
      kind != FileKind::scenario) {
    finding("a file the scenario loader accepts is not detected as a scenario");
  }
  if (accepts([&] { (void)auvsim::campaign::load_campaign_from_text(text, input_path); }) &&
      kind != FileKind::campaign) {
    finding("a file the campaign loader accepts is not detected as a campaign");
  }
  if (accepts([&] { (void)auvsim::campaign::load_tuning_from_text(text, input_path); }) &&
      kind != FileKind::tuning) {
    finding("a file the tuning loader accepts is not detected as a tuning");
  }
  std::optional<auvsim::Profile> profile;
  if (accepts([&] { profile = auvsim::load_profile_from_text(text, input_path); })) {
    if (kind != FileKind::profile) {
      finding("a file the profile loader accepts is not detected as a profile");
    }
    static const auvsim::Scenario base =
        auvsim::load_scenario(AUVSIM_FUZZ_DATA_DIR "/scenarios/case1.toml");
    auvsim::Scenario applied = base;
    accepts([&] { auvsim::apply_profile(applied, *profile); });
  }
  return 0;
}
