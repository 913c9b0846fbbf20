// The built-in controller families as types: each is its own files (control/<name>.hpp/.cpp:
// its laws, its gains with their parameters() table) plus one entry here, which names it and
// gives for each axis its gains and its law. The registry (control/family_registry.hpp)
// registers these first; every consumer asks the registry, not this list. Only what needs the
// C++ types iterates it with for_each_controller_family: the registration itself, the typed
// Python classes of the gains (BismcHeadingGains, ...) and typed tests.
#pragma once

#include <string_view>
#include <tuple>

#include "auvsim/control/bc.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/control/smc.hpp"

namespace auvsim {

/// Backstepping (control/bc.hpp).
struct BcFamily {
  static constexpr const char* name = "bc";
  using HeadingGains = control::BcHeadingGains;
  using DepthGains = control::BcDepthGains;
  using HeadingLaw = control::BcHeadingController;
  using DepthLaw = control::BcDepthController;
  /// Python: the gains classes' name stem ("BcHeadingGains") and what each axis's law is.
  static constexpr const char* class_stem = "Bc";
  static constexpr const char* heading_title = "BC heading";
  static constexpr const char* depth_title = "BC depth";
};

/// Sliding mode (control/smc.hpp).
struct SmcFamily {
  static constexpr const char* name = "smc";
  using HeadingGains = control::SmcHeadingGains;
  using DepthGains = control::SmcDepthGains;
  using HeadingLaw = control::SmcHeadingController;
  using DepthLaw = control::SmcDepthController;
  /// Python: the gains classes' name stem ("SmcHeadingGains") and what each axis's law is.
  static constexpr const char* class_stem = "Smc";
  static constexpr const char* heading_title = "SMC heading";
  static constexpr const char* depth_title = "SMC depth";
};

/// Backstepping integral sliding mode, the paper's (control/bismc.hpp).
struct BismcFamily {
  static constexpr const char* name = "bismc";
  using HeadingGains = control::BismcHeadingGains;
  using DepthGains = control::BismcDepthGains;
  using HeadingLaw = control::BismcHeadingController;
  using DepthLaw = control::BismcDepthController;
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

}  // namespace auvsim
