// Controller types, the factories, and gain tables in files: every bad gain is an InputError
// naming the file, the line of the gain and the key "<axis>.gains.<family>.<gain>".
#include "auvsim/control/factory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../file_edit_support.hpp"
#include "../test_support.hpp"
#include "auvsim/control/bc.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/control/family_registry.hpp"
#include "auvsim/control/smc.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/vehicle_file.hpp"

namespace auvsim {
namespace {

/// Case 1 with `extra` appended (gain tables), written to a temporary file. Returns the path
/// and sets `first_extra_line` to the file line of the first line of `extra`.
std::string case1_with(const std::string& extra, int& first_extra_line) {
  std::string text = test::read_text(test::source_path("data/scenarios/case1.toml"));
  const std::string vehicle = "vehicle = \"../vehicles/sprite200.toml\"";
  text.replace(text.find(vehicle), vehicle.size(),
               "vehicle = \"" + test::source_path("data/vehicles/sprite200.toml") + "\"");
  if (text.back() != '\n') text += "\n";
  first_extra_line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  const auto dir = std::filesystem::temp_directory_path() / "auvsim_factory_test";
  std::filesystem::create_directories(dir);
  const std::string path =
      (dir / (std::to_string(std::hash<std::string>{}(extra)) + ".toml")).string();
  std::ofstream(path) << text << extra;
  return path;
}

InputError load_error(const std::string& extra, int& first_line, std::string& path) {
  path = case1_with(extra, first_line);
  try {
    (void)load_scenario(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << extra;
  return InputError("", 0, "", "");
}

TEST(ControllerFactory, TypeNamesRoundTrip) {
  for (const ControlAxis axis : {ControlAxis::heading, ControlAxis::depth}) {
    // The built-in ones first, in this order; families registered by other tests may follow.
    const std::vector<std::string> names = controller_type_names(axis);
    ASSERT_GE(names.size(), 5U);
    EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 5),
              (std::vector<std::string>{"none", "fixed", "bc", "smc", "bismc"}));
  }
  const std::vector<std::string> names = controller_type_names(ControlAxis::heading);
  for (const std::string& name : names) EXPECT_EQ(to_string(*parse_controller_type(name)), name);
  EXPECT_FALSE(parse_controller_type("BISMC").has_value());
}

TEST(ControllerFactory, TheRegistryRefusesWhatCannotBeNamed) {
  // (Registrations that succeed are the toy extension's: tests/extension/.)
  const auto refused = [](std::string name, bool with_law, const char* words) {
    ControllerFamily family;
    family.name = std::move(name);
    if (with_law) {
      family.heading =
          typed_law<HeadingController, control::BcHeadingController, control::BcHeadingGains>(
              "copy of BC");
    }
    try {
      register_controller_family(std::move(family));
      ADD_FAILURE() << "registered";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("bc", true, "registered already");
  refused("none", true, "of its own");
  refused("fixed", true, "of its own");
  refused("Toy", true, "lower-case identifier");
  refused("", true, "lower-case identifier");
  refused("lawless", false, "registers no law");
  EXPECT_EQ(find_controller_family("lawless"), nullptr);
  EXPECT_THROW(number_block_kind({{"k", "-", "", Range::positive(), 0.0}}), std::invalid_argument);
  EXPECT_THROW(
      number_block_kind({{"k", "-", "", Range::any(), 1.0}, {"k", "-", "", Range::any(), 1.0}}),
      std::invalid_argument);
  // A gain set refuses a family it does not know, naming the ones it does.
  HeadingGainSet gains;
  try {
    (void)gains.of("bismcc");
    ADD_FAILURE() << "no error";
  } catch (const InvalidParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("bismc"), std::string::npos) << e.what();
  }
}

TEST(ControllerFactory, NoneAndFixedGiveNoControllerTheOthersTheirName) {
  const Vehicle v = test::sprite200();
  for (ControllerType type : {ControllerType::none, ControllerType::fixed}) {
    HeadingControlConfig h;
    h.type = type;
    DepthControlConfig d;
    d.type = type;
    EXPECT_EQ(make_heading_controller(h, v), nullptr);
    EXPECT_EQ(make_depth_controller(d, v), nullptr);
  }
  for (ControllerType type : {ControllerType::bc, ControllerType::smc, ControllerType::bismc}) {
    HeadingControlConfig h;
    h.type = type;
    DepthControlConfig d;
    d.type = type;
    EXPECT_EQ(make_heading_controller(h, v)->name(), to_string(type));
    EXPECT_EQ(make_depth_controller(d, v)->name(), to_string(type));
  }
}

TEST(ControllerFactory, DefaultsAreThePapersTables) {
  const control::BismcHeadingGains bh;
  EXPECT_EQ(bh.k1, 2);
  EXPECT_EQ(bh.tau, 0.025);
  EXPECT_EQ(bh.c1, 0.5);
  EXPECT_EQ(bh.E, 6);
  EXPECT_EQ(bh.P, 2);
  EXPECT_EQ(bh.M, 5);
  const control::BismcDepthGains g;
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

TEST(ControllerFactory, FileOverridesApplyAndTheRestStayAtTheTables) {
  int line = 0;
  const Scenario s =
      load_scenario(case1_with("[heading.gains.bismc]\nk1 = 3\ntau = 0.05\nform = \"lyapunov\"\n"
                               "[depth.gains.bismc]\ntheta_d_rate = \"filtered\"\n",
                               line));
  EXPECT_EQ(s.heading.gains.of<control::BismcHeadingGains>().k1, 3);
  EXPECT_EQ(s.heading.gains.of<control::BismcHeadingGains>().tau, 0.05);
  EXPECT_EQ(s.heading.gains.of<control::BismcHeadingGains>().c1, 0.5);
  EXPECT_EQ(s.heading.gains.of<control::BismcHeadingGains>().form, control::BismcForm::lyapunov);
  EXPECT_EQ(s.depth.gains.of<control::BismcDepthGains>().theta_d_rate,
            control::PitchRateMethod::filtered);
  EXPECT_EQ(s.depth.gains.of<control::BismcDepthGains>().outer_E, 10);
  HeadingControlConfig config = s.heading;
  auto h = make_heading_controller(config, s.vehicle);
  const auto* b = dynamic_cast<const control::BismcHeadingController*>(h.get());
  ASSERT_NE(b, nullptr);
  EXPECT_DOUBLE_EQ(b->gains().lambda, 0.5 / (2 * 3.0));  // resolved: c1/(2 k1)
}

TEST(ControllerFactory, UnknownFamilyAndGainSuggest) {
  int line = 0;
  std::string path;
  const InputError family = load_error("[heading.gains.bimsc]\nk1 = 1\n", line, path);
  EXPECT_EQ(family.key(), "heading.gains.bimsc");
  EXPECT_NE(std::string(family.what()).find("did you mean 'bismc'"), std::string::npos)
      << family.what();

  const InputError gain = load_error("[heading.gains.bismc]\ntaau = 1\n", line, path);
  EXPECT_EQ(gain.file(), path);
  EXPECT_EQ(gain.line(), line + 1);
  EXPECT_EQ(gain.key(), "heading.gains.bismc.taau");
  EXPECT_NE(std::string(gain.what()).find("did you mean 'tau'"), std::string::npos) << gain.what();

  const InputError depth = load_error("[depth.gains.bismc]\nouter_c = 1\n", line, path);
  EXPECT_NE(std::string(depth.what()).find("did you mean 'outer_c1'"), std::string::npos);
  // A gain of another family is unknown to this one.
  const InputError k3 = load_error("[heading.gains.bc]\nk3 = 1\n", line, path);
  EXPECT_EQ(k3.key(), "heading.gains.bc.k3");
}

TEST(ControllerFactory, ChoicesAreNamesNotNumbers) {
  int line = 0;
  std::string path;
  const InputError number = load_error("[heading.gains.bismc]\nform = 1\n", line, path);
  EXPECT_EQ(number.line(), line + 1);
  EXPECT_NE(std::string(number.what()).find("paper, lyapunov"), std::string::npos) << number.what();
  const InputError name =
      load_error("[depth.gains.bismc]\ntheta_d_rate = \"analytc\"\n", line, path);
  EXPECT_NE(std::string(name.what()).find("did you mean 'analytic'"), std::string::npos)
      << name.what();
}

struct BadGain {
  const char* table;  // e.g. "heading.gains.bc"
  const char* key;
  const char* value;
};

class BadGains : public ::testing::TestWithParam<BadGain> {};

TEST_P(BadGains, ThrowInputErrorAtTheLineOfTheGain) {
  const BadGain& bad = GetParam();
  int line = 0;
  std::string path;
  // Two lines before the bad gain, so the line must be the gain's, not the table's.
  const std::string extra =
      std::string("[") + bad.table + "]\n# a comment\n" + bad.key + " = " + bad.value + "\n";
  const InputError e = load_error(extra, line, path);
  EXPECT_EQ(e.key(), std::string(bad.table) + "." + bad.key);
  EXPECT_EQ(e.line(), line + 2);
  EXPECT_EQ(e.file(), path);
}

INSTANTIATE_TEST_SUITE_P(
    AllLaws, BadGains,
    ::testing::Values(
        BadGain{"heading.gains.bc", "k1", "0"}, BadGain{"heading.gains.bc", "k2", "-1"},
        BadGain{"heading.gains.smc", "c1", "0"}, BadGain{"heading.gains.smc", "E", "-6"},
        BadGain{"heading.gains.smc", "P", "0"}, BadGain{"heading.gains.bismc", "k1", "-2"},
        BadGain{"heading.gains.bismc", "tau", "0"}, BadGain{"heading.gains.bismc", "c1", "0"},
        BadGain{"heading.gains.bismc", "E", "0"}, BadGain{"heading.gains.bismc", "P", "-2"},
        BadGain{"heading.gains.bismc", "M", "0"}, BadGain{"heading.gains.bismc", "form", "2"},
        BadGain{"heading.gains.bismc", "form", "\"lyapunv2\""},
        // lambda with the paper form is refused (it would be silently unused)
        BadGain{"heading.gains.bismc", "lambda", "1"}, BadGain{"depth.gains.bc", "k1", "0"},
        BadGain{"depth.gains.bc", "k2", "-6"}, BadGain{"depth.gains.bc", "k3", "0"},
        BadGain{"depth.gains.bc", "theta_limit_deg", "0"},
        BadGain{"depth.gains.bc", "theta_limit_deg", "90"}, BadGain{"depth.gains.smc", "c1", "0"},
        BadGain{"depth.gains.smc", "c2", "-4"}, BadGain{"depth.gains.smc", "E", "0"},
        BadGain{"depth.gains.smc", "P", "0"}, BadGain{"depth.gains.smc", "theta_limit_deg", "-30"},
        BadGain{"depth.gains.bismc", "outer_c1", "0"},
        BadGain{"depth.gains.bismc", "outer_E", "-10"},
        BadGain{"depth.gains.bismc", "outer_P", "0"}, BadGain{"depth.gains.bismc", "outer_M", "0"},
        BadGain{"depth.gains.bismc", "inner_k1", "0"},
        BadGain{"depth.gains.bismc", "inner_tau", "-0.025"},
        BadGain{"depth.gains.bismc", "inner_c2", "0"}, BadGain{"depth.gains.bismc", "inner_E", "0"},
        BadGain{"depth.gains.bismc", "inner_P", "0"}, BadGain{"depth.gains.bismc", "inner_M", "-5"},
        BadGain{"depth.gains.bismc", "inner_form", "3"},
        BadGain{"depth.gains.bismc", "inner_lambda", "0.2"},
        BadGain{"depth.gains.bismc", "theta_limit_deg", "120"},
        BadGain{"depth.gains.bismc", "theta_d_rate", "\"fast\""},
        BadGain{"depth.gains.bismc", "theta_d_rate_tau", "0"}));

TEST(ControllerFactory, LyapunovLambdaMustExceedTheBound) {
  int line = 0;
  std::string path;
  // Bound c1/(4 k1) = 0.5/8 = 0.0625.
  const InputError e =
      load_error("[heading.gains.bismc]\nform = \"lyapunov\"\nlambda = 0.06\n", line, path);
  EXPECT_EQ(e.key(), "heading.gains.bismc.lambda");
  EXPECT_EQ(e.line(), line + 2);
  EXPECT_NE(std::string(e.what()).find("0.0625"), std::string::npos) << e.what();
  EXPECT_NO_THROW(load_scenario(
      case1_with("[heading.gains.bismc]\nform = \"lyapunov\"\nlambda = 0.07\n", line)));
  EXPECT_NO_THROW(load_scenario(
      case1_with("[depth.gains.bismc]\ninner_form = \"lyapunov\"\ninner_lambda = 0.2\n", line)));
  const InputError d = load_error(
      "[depth.gains.bismc]\ninner_form = \"lyapunov\"\ninner_lambda = 0.05\n", line, path);
  EXPECT_EQ(d.key(), "depth.gains.bismc.inner_lambda");
}

TEST(ControllerFactory, ConstructorsValidateWithoutAFile) {
  // Built directly, a controller still refuses bad gains; the key is then the bare gain name.
  const Vehicle v = test::sprite200();
  control::BcHeadingGains g;
  g.k2 = 0;
  try {
    control::BcHeadingController c(v, g);
    FAIL() << "no InvalidParameterError";
  } catch (const InvalidParameterError& e) {
    EXPECT_EQ(e.error().key, "k2");
  }
}

TEST(ControllerFactory, BuildsFromTheShippedVehicleFiles) {
  // Both vehicle files give working controllers whose first output at rest on the reference
  // is zero (no error, no motion, g_θ(0) = 0).
  for (const char* file : {"sprite200.toml", "sprite200-corrected.toml"}) {
    SCOPED_TRACE(file);
    const Vehicle v = load_vehicle(test::source_path(std::string("data/vehicles/") + file));
    for (ControllerType type : {ControllerType::bc, ControllerType::smc, ControllerType::bismc}) {
      HeadingControlConfig hc;
      hc.type = type;
      DepthControlConfig dc;
      dc.type = type;
      auto h = make_heading_controller(hc, v);
      auto d = make_depth_controller(dc, v);
      Measurement m;
      m.u_mps = 2.5;
      EXPECT_EQ(h->update(m, {}, 0.005), 0.0) << to_string(type);
      EXPECT_EQ(d->update(m, {}, 0.005), 0.0) << to_string(type);
    }
  }
}

}  // namespace
}  // namespace auvsim
