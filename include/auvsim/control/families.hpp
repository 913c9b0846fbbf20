// The built-in controller families as types: each is its own files (control/<name>.hpp/.cpp:
// its laws, its gains with their parameters() table) plus one entry here, which names it and
// gives for each axis its gains and its law. The registry (control/family_registry.hpp)
// registers these first; every consumer asks the registry, not this list. Only what needs the
// C++ types iterates it with for_each_controller_family: the registration itself, the typed
// Python classes of the gains (BismcHeadingGains, ...) and typed tests.
#pragma once

#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "auvsim/control/bc.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/control/smc.hpp"

namespace auvsim {

/// What names a family: its key in files ("bc"), the stem of its Python gains classes ("Bc" for
/// BcHeadingGains) and the title of each axis's law.
struct FamilyNames {
  const char* name;
  const char* class_stem;
  const char* heading_title;
  const char* depth_title;
};

/// A family's two laws; the gains of each are the type its gains() returns.
template <class HeadingLawT, class DepthLawT>
struct FamilyLaws {
  using HeadingLaw = HeadingLawT;
  using DepthLaw = DepthLawT;
  using HeadingGains = std::remove_cvref_t<decltype(std::declval<const HeadingLaw&>().gains())>;
  using DepthGains = std::remove_cvref_t<decltype(std::declval<const DepthLaw&>().gains())>;
};

/// Backstepping (control/bc.hpp).
struct BcFamily : FamilyLaws<control::BcHeadingController, control::BcDepthController> {
  static constexpr FamilyNames names{"bc", "Bc", "BC heading", "BC depth"};
};

/// Sliding mode (control/smc.hpp).
struct SmcFamily : FamilyLaws<control::SmcHeadingController, control::SmcDepthController> {
  static constexpr FamilyNames names{"smc", "Smc", "SMC heading", "SMC depth"};
};

/// Backstepping integral sliding mode, the paper's (control/bismc.hpp).
struct BismcFamily : FamilyLaws<control::BismcHeadingController, control::BismcDepthController> {
  static constexpr FamilyNames names{"bismc", "Bismc", "BISMC heading",
                                     "ISMC + BISMC depth (double loop)"};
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
