// The controller families, registered: each family is its own files (control/<name>.hpp/.cpp:
// its laws, its gains with their parameters() table) plus one entry here, which names it, gives
// its ControllerType, and for each axis its gains, where HeadingGainSet / DepthGainSet keep
// them, and its law. Everything that handles gains by family iterates this list with
// for_each_controller_family — the gain tables of files, the summary JSON, the parameters by
// name (run --set, Python, campaigns), validation, the factories, the Python classes — so none
// of them names a family, and a family missing from one of them cannot be.
#pragma once

#include <string_view>
#include <tuple>

#include "auvsim/control/bc.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/control/factory.hpp"
#include "auvsim/control/smc.hpp"

namespace auvsim {

/// Backstepping (control/bc.hpp).
struct BcFamily {
  static constexpr ControllerType type = ControllerType::bc;
  static constexpr const char* name = "bc";
  using HeadingGains = control::BcHeadingGains;
  using DepthGains = control::BcDepthGains;
  using HeadingLaw = control::BcHeadingController;
  using DepthLaw = control::BcDepthController;
  static constexpr auto heading_gains = &HeadingGainSet::bc;
  static constexpr auto depth_gains = &DepthGainSet::bc;
  /// Python: the gains classes' name stem ("BcHeadingGains") and what each axis's law is.
  static constexpr const char* class_stem = "Bc";
  static constexpr const char* heading_title = "BC heading";
  static constexpr const char* depth_title = "BC depth";
};

/// Sliding mode (control/smc.hpp).
struct SmcFamily {
  static constexpr ControllerType type = ControllerType::smc;
  static constexpr const char* name = "smc";
  using HeadingGains = control::SmcHeadingGains;
  using DepthGains = control::SmcDepthGains;
  using HeadingLaw = control::SmcHeadingController;
  using DepthLaw = control::SmcDepthController;
  static constexpr auto heading_gains = &HeadingGainSet::smc;
  static constexpr auto depth_gains = &DepthGainSet::smc;
  /// Python: the gains classes' name stem ("SmcHeadingGains") and what each axis's law is.
  static constexpr const char* class_stem = "Smc";
  static constexpr const char* heading_title = "SMC heading";
  static constexpr const char* depth_title = "SMC depth";
};

/// Backstepping integral sliding mode, the paper's (control/bismc.hpp).
struct BismcFamily {
  static constexpr ControllerType type = ControllerType::bismc;
  static constexpr const char* name = "bismc";
  using HeadingGains = control::BismcHeadingGains;
  using DepthGains = control::BismcDepthGains;
  using HeadingLaw = control::BismcHeadingController;
  using DepthLaw = control::BismcDepthController;
  static constexpr auto heading_gains = &HeadingGainSet::bismc;
  static constexpr auto depth_gains = &DepthGainSet::bismc;
  /// Python: the gains classes' name stem ("BismcHeadingGains") and what each axis's law is.
  static constexpr const char* class_stem = "Bismc";
  static constexpr const char* heading_title = "BISMC heading";
  static constexpr const char* depth_title = "ISMC + BISMC depth (double loop)";
};

/// Every family, in the order files, tables and listings show them.
using ControllerFamilies = std::tuple<BcFamily, SmcFamily, BismcFamily>;

/// Calls f(Family{}) for every family, in order.
template <class F>
void for_each_controller_family(F&& f) {
  [&]<class... Families>(std::tuple<Families...>*) {
    (f(Families{}), ...);
  }(static_cast<ControllerFamilies*>(nullptr));
}

/// Per axis: the gains struct, the law and where a gain set keeps the gains of `Family`.
template <class Family>
struct HeadingAxis {
  using Gains = typename Family::HeadingGains;
  using Law = typename Family::HeadingLaw;
  using GainSet = HeadingGainSet;
  static constexpr auto gains = Family::heading_gains;
};
template <class Family>
struct DepthAxis {
  using Gains = typename Family::DepthGains;
  using Law = typename Family::DepthLaw;
  using GainSet = DepthGainSet;
  static constexpr auto gains = Family::depth_gains;
};

}  // namespace auvsim
