// Factories and gain validation: every bad input is an InputError naming file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "auvsim/control/bc.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/control/controller.hpp"
#include "auvsim/control/smc.hpp"
#include "auvsim/error.hpp"

#ifndef AUVSIM_SOURCE_DIR
#define AUVSIM_SOURCE_DIR "."
#endif

namespace {

using namespace auvsim;

Vehicle simple_vehicle() {
  Vehicle v;
  v.mass_kg = 11;
  v.Iyy_kg_m2 = 0.8;
  v.Izz_kg_m2 = 0.8;
  v.buoyancy_N = 107.9;
  v.z_B_m = 0.0296;
  v.hydro.M_qdot = -2.918;
  v.hydro.N_rdot = -2.918;
  return v;
}

ControllerSpec spec(const std::string& type, std::vector<GainEntry> gains = {},
                    const std::string& table = "heading.controller") {
  ControllerSpec s;
  s.type = type;
  s.gains = std::move(gains);
  s.file = "scenario.toml";
  s.table = table;
  s.line = 12;
  return s;
}

// Runs `make` and returns the InputError it throws (fails the test when none is thrown).
template <class F>
InputError expect_input_error(F&& make) {
  try {
    make();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", 0, "", "");
}

TEST(ControllerFactory, TypeNames) {
  const auto& names = controller_type_names();
  EXPECT_EQ(names, (std::vector<std::string>{"none", "fixed", "bc", "smc", "bismc"}));
}

TEST(ControllerFactory, NoneAndFixedGiveNoController) {
  const Vehicle v = simple_vehicle();
  EXPECT_EQ(make_heading_controller(spec("none"), v), nullptr);
  EXPECT_EQ(make_heading_controller(spec("fixed"), v), nullptr);
  EXPECT_EQ(make_depth_controller(spec("none"), v), nullptr);
  EXPECT_EQ(make_depth_controller(spec("fixed"), v), nullptr);
  const InputError e = expect_input_error([&] {
    make_heading_controller(spec("fixed", {{"k1", 1, 14}}), v);
  });
  EXPECT_EQ(e.key(), "heading.controller.k1");
  EXPECT_EQ(e.line(), 14);
}

TEST(ControllerFactory, BuildsEveryTypeWithItsName) {
  const Vehicle v = simple_vehicle();
  for (const char* type : {"bc", "smc", "bismc"}) {
    auto h = make_heading_controller(spec(type), v);
    auto d = make_depth_controller(spec(type, {}, "depth.controller"), v);
    ASSERT_NE(h, nullptr);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(h->name(), type);
    EXPECT_EQ(d->name(), type);
  }
}

TEST(ControllerFactory, DefaultsAreTheTablesAndOverridesApply) {
  const Vehicle v = simple_vehicle();
  auto h = make_heading_controller(spec("bismc", {{"k1", 3, 13}, {"tau", 0.05, 14}}), v);
  const auto* b = dynamic_cast<const control::BismcHeadingController*>(h.get());
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->gains().k1, 3);
  EXPECT_EQ(b->gains().tau, 0.05);
  EXPECT_EQ(b->gains().c1, 0.5);
  EXPECT_EQ(b->gains().E, 6);
  EXPECT_EQ(b->gains().P, 2);
  EXPECT_EQ(b->gains().M, 5);

  auto d = make_depth_controller(spec("bismc", {}, "depth.controller"), v);
  const auto* bd = dynamic_cast<const control::BismcDepthController*>(d.get());
  ASSERT_NE(bd, nullptr);
  const auto& g = bd->gains();
  EXPECT_EQ(g.outer_c1, 1);
  EXPECT_EQ(g.outer_E, 10);
  EXPECT_EQ(g.outer_P, 3);
  EXPECT_EQ(g.outer_M, 5);
  EXPECT_EQ(g.inner_k1, 1.5);
  EXPECT_EQ(g.inner_tau, 0.025);
  EXPECT_EQ(g.inner_c2, 0.5);
  EXPECT_EQ(g.inner_E, 10);
  EXPECT_EQ(g.inner_P, 3);
  EXPECT_EQ(g.inner_M, 5);
  EXPECT_EQ(g.theta_limit_deg, 30);

  const control::BcDepthGains bc;
  EXPECT_EQ(bc.k1, 1.5);
  EXPECT_EQ(bc.k2, 6);
  EXPECT_EQ(bc.k3, 2);
  const control::SmcDepthGains smc;
  EXPECT_EQ(smc.c1, 2);
  EXPECT_EQ(smc.c2, 4);
  EXPECT_EQ(smc.E, 10);
  EXPECT_EQ(smc.P, 3);
  const control::BcHeadingGains bch;
  EXPECT_EQ(bch.k1, 2);
  EXPECT_EQ(bch.k2, 10);
  const control::SmcHeadingGains smch;
  EXPECT_EQ(smch.c1, 1);
  EXPECT_EQ(smch.E, 6);
  EXPECT_EQ(smch.P, 2);
}

TEST(ControllerFactory, UnknownTypeListsTheValidTypes) {
  const Vehicle v = simple_vehicle();
  const InputError e = expect_input_error([&] { make_heading_controller(spec("pid"), v); });
  EXPECT_EQ(e.file(), "scenario.toml");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "heading.controller.type");
  const std::string what = e.what();
  for (const char* t : {"none", "fixed", "bc", "smc", "bismc"}) {
    EXPECT_NE(what.find(std::string("'") + t + "'"), std::string::npos) << what;
  }
  const InputError typo = expect_input_error([&] { make_depth_controller(spec("BISMC"), v); });
  EXPECT_NE(std::string(typo.what()).find("did you mean 'bismc'"), std::string::npos)
      << typo.what();
}

TEST(ControllerFactory, UnknownGainSuggestsTheClosestKey) {
  const Vehicle v = simple_vehicle();
  const InputError e = expect_input_error([&] {
    make_heading_controller(spec("bismc", {{"taau", 1, 17}}), v);
  });
  EXPECT_EQ(e.line(), 17);
  EXPECT_EQ(e.key(), "heading.controller.taau");
  EXPECT_NE(std::string(e.what()).find("did you mean 'tau'"), std::string::npos) << e.what();

  const InputError d = expect_input_error([&] {
    make_depth_controller(spec("bismc", {{"outer_c", 1, 21}}, "depth.controller"), v);
  });
  EXPECT_EQ(d.key(), "depth.controller.outer_c");
  EXPECT_NE(std::string(d.what()).find("did you mean 'outer_c1'"), std::string::npos) << d.what();

  // A gain of another type is unknown to this one.
  const InputError k3 = expect_input_error([&] {
    make_heading_controller(spec("bc", {{"k3", 1, 18}}), v);
  });
  EXPECT_EQ(k3.key(), "heading.controller.k3");
}

TEST(ControllerFactory, DuplicateGainIsAnError) {
  const Vehicle v = simple_vehicle();
  const InputError e = expect_input_error([&] {
    make_heading_controller(spec("bc", {{"k1", 1, 13}, {"k1", 2, 15}}), v);
  });
  EXPECT_EQ(e.line(), 15);
  EXPECT_EQ(e.key(), "heading.controller.k1");
}

struct BadGain {
  const char* type;
  const char* table;
  const char* key;
  double value;
};

class BadGains : public ::testing::TestWithParam<BadGain> {};

TEST_P(BadGains, ThrowInputErrorNamingTheKey) {
  const Vehicle v = simple_vehicle();
  const BadGain& bad = GetParam();
  const ControllerSpec s = spec(bad.type, {{bad.key, bad.value, 30}}, bad.table);
  const InputError e = expect_input_error([&] {
    if (std::string(bad.table).starts_with("heading"))
      make_heading_controller(s, v);
    else
      make_depth_controller(s, v);
  });
  EXPECT_EQ(e.key(), std::string(bad.table) + "." + bad.key);
  EXPECT_EQ(e.line(), 30);
  EXPECT_EQ(e.file(), "scenario.toml");
  EXPECT_NE(std::string(e.what()).find(bad.key), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    AllLaws, BadGains,
    ::testing::Values(
        BadGain{"bc", "heading.controller", "k1", 0}, BadGain{"bc", "heading.controller", "k2", -1},
        BadGain{"smc", "heading.controller", "c1", 0},
        BadGain{"smc", "heading.controller", "E", -6}, BadGain{"smc", "heading.controller", "P", 0},
        BadGain{"bismc", "heading.controller", "k1", -2},
        BadGain{"bismc", "heading.controller", "tau", 0},
        BadGain{"bismc", "heading.controller", "c1", 0},
        BadGain{"bismc", "heading.controller", "E", 0},
        BadGain{"bismc", "heading.controller", "P", -2},
        BadGain{"bismc", "heading.controller", "M", 0},
        BadGain{"bismc", "heading.controller", "form", 2},
        BadGain{"bismc", "heading.controller", "form", 0.5},
        // lambda with the paper form is refused (it would be silently unused)
        BadGain{"bismc", "heading.controller", "lambda", 1},
        BadGain{"bc", "depth.controller", "k1", 0}, BadGain{"bc", "depth.controller", "k2", -6},
        BadGain{"bc", "depth.controller", "k3", 0},
        BadGain{"bc", "depth.controller", "theta_limit_deg", 0},
        BadGain{"bc", "depth.controller", "theta_limit_deg", 90},
        BadGain{"smc", "depth.controller", "c1", 0}, BadGain{"smc", "depth.controller", "c2", -4},
        BadGain{"smc", "depth.controller", "E", 0}, BadGain{"smc", "depth.controller", "P", 0},
        BadGain{"smc", "depth.controller", "theta_limit_deg", -30},
        BadGain{"bismc", "depth.controller", "outer_c1", 0},
        BadGain{"bismc", "depth.controller", "outer_E", -10},
        BadGain{"bismc", "depth.controller", "outer_P", 0},
        BadGain{"bismc", "depth.controller", "outer_M", 0},
        BadGain{"bismc", "depth.controller", "inner_k1", 0},
        BadGain{"bismc", "depth.controller", "inner_tau", -0.025},
        BadGain{"bismc", "depth.controller", "inner_c2", 0},
        BadGain{"bismc", "depth.controller", "inner_E", 0},
        BadGain{"bismc", "depth.controller", "inner_P", 0},
        BadGain{"bismc", "depth.controller", "inner_M", -5},
        BadGain{"bismc", "depth.controller", "inner_form", 3},
        BadGain{"bismc", "depth.controller", "inner_lambda", 0.2},
        BadGain{"bismc", "depth.controller", "theta_limit_deg", 120},
        BadGain{"bismc", "depth.controller", "theta_d_rate", 3},
        BadGain{"bismc", "depth.controller", "theta_d_rate", 1.5},
        BadGain{"bismc", "depth.controller", "theta_d_rate_tau", 0}));

TEST(ControllerFactory, LyapunovLambdaMustExceedTheBound) {
  const Vehicle v = simple_vehicle();
  // Bound c1/(4 k1) = 0.5/8 = 0.0625.
  const InputError e = expect_input_error([&] {
    make_heading_controller(spec("bismc", {{"form", 1, 20}, {"lambda", 0.06, 21}}), v);
  });
  EXPECT_EQ(e.key(), "heading.controller.lambda");
  EXPECT_EQ(e.line(), 21);
  EXPECT_NE(std::string(e.what()).find("0.0625"), std::string::npos) << e.what();
  EXPECT_NE(make_heading_controller(spec("bismc", {{"form", 1, 20}, {"lambda", 0.07, 21}}), v),
            nullptr);
  EXPECT_NE(make_depth_controller(
                spec("bismc", {{"inner_form", 1, 20}, {"inner_lambda", 0.2, 21}}, "depth.c"), v),
            nullptr);
  const InputError d = expect_input_error([&] {
    make_depth_controller(
        spec("bismc", {{"inner_form", 1, 20}, {"inner_lambda", 0.05, 21}}, "depth.c"), v);
  });
  EXPECT_EQ(d.key(), "depth.c.inner_lambda");
}

TEST(ControllerFactory, ConstructorsValidateWithoutASpec) {
  // Built directly, a controller still refuses bad gains; the key is then the bare gain name.
  const Vehicle v = simple_vehicle();
  control::BcHeadingGains g;
  g.k2 = 0;
  try {
    control::BcHeadingController c(v, g);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "k2");
  }
}

TEST(ControllerFactory, BuildsFromTheShippedVehicleFile) {
  // Integration with the vehicle loader: both vehicle files give working controllers whose
  // first output at rest on the reference is zero (no error, no motion, g_θ(0) = 0).
  for (const char* file : {"sprite200.toml", "sprite200-corrected.toml"}) {
    SCOPED_TRACE(file);
    const Vehicle v = load_vehicle(std::string(AUVSIM_SOURCE_DIR) + "/data/vehicles/" + file);
    for (const char* type : {"bc", "smc", "bismc"}) {
      auto h = make_heading_controller(spec(type), v);
      auto d = make_depth_controller(spec(type, {}, "depth.controller"), v);
      Measurement m;
      m.u_mps = 2.5;
      EXPECT_EQ(h->update(m, {}, 0.005), 0.0) << type;
      EXPECT_EQ(d->update(m, {}, 0.005), 0.0) << type;
    }
  }
}

}  // namespace
