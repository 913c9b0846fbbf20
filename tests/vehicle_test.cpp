// Vehicle files: the shipped files load with the values they document, and every bad input is
// refused naming the file, the line and the dotted key, with what would be valid. Bad files are
// the shipped sprite200.toml with one thing changed, written to a temporary folder.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "file_edit_support.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

namespace fs = std::filesystem;
using test::edit_lines;
using test::Edits;
using test::line_containing;
using test::read_text;

class VehicleFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "auvsim_vehicle_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    shipped_ = read_text(test::source_path("data/vehicles/sprite200.toml"));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  std::string write(const std::string& text, const std::string& name = "bad") {
    const std::string path = (root_ / (name + ".toml")).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  /// sprite200.toml with each {key, value} edit applied (see edit_lines).
  std::string edit(const Edits& edits, const std::string& name = "bad") {
    return write(edit_lines(shipped_, edits), name);
  }
  /// sprite200.toml with the first `from` replaced by `to`.
  std::string variant(const std::string& from, const std::string& to,
                      const std::string& name = "bad") {
    std::string text = shipped_;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' not in sprite200.toml";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return write(text, name);
  }

  /// Asserts that loading `path` throws an InputError naming `path`, the line holding `needle`
  /// (0 when `needle` is empty), `key`, and every one of `parts`.
  ::testing::AssertionResult Rejects(const std::string& path, const std::string& needle,
                                     const std::string& key,
                                     const std::vector<std::string>& parts) {
    const int line = needle.empty() ? 0 : line_containing(read_text(path), needle);
    if (!needle.empty() && line == 0) {
      return ::testing::AssertionFailure() << "'" << needle << "' not in " << path;
    }
    try {
      (void)load_vehicle(path);
    } catch (const InputError& error) {
      const std::string message = error.what();
      std::string problems;
      if (error.file() != path) problems += "\n  file '" + error.file() + "'";
      if (error.line() != line) {
        problems +=
            "\n  line " + std::to_string(error.line()) + ", expected " + std::to_string(line);
      }
      if (error.key() != key) problems += "\n  key '" + error.key() + "', expected '" + key + "'";
      const std::string where = line > 0 ? path + ":" + std::to_string(line) + ":" : path + ":";
      if (message.rfind(where, 0) != 0) problems += "\n  message does not start with " + where;
      for (const std::string& part : parts) {
        if (message.find(part) == std::string::npos) problems += "\n  missing text '" + part + "'";
      }
      if (problems.empty()) return ::testing::AssertionSuccess();
      return ::testing::AssertionFailure()
             << "wrong InputError:" << problems << "\n  message: " << message;
    } catch (const std::exception& error) {
      return ::testing::AssertionFailure() << "threw a non-InputError: " << error.what();
    }
    return ::testing::AssertionFailure() << "did not throw";
  }

  fs::path root_;
  std::string shipped_;
};

// --- shipped files -------------------------------------------------------------------------------

TEST(VehicleTest, EveryShippedVehicleLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(test::source_path("data/vehicles"))) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    // 6-DOF vehicles (dynamics = "prestero-6dof") are the 6-DOF loader's: remus100_test.cpp.
    if (is_six_dof_vehicle_file(entry.path().string())) continue;
    Vehicle v;
    ASSERT_NO_THROW(v = load_vehicle(entry.path().string()));
    EXPECT_FALSE(v.name.empty());
    EXPECT_EQ(v.source_file, entry.path().string());
    EXPECT_FALSE(v.validate().has_value());
    EXPECT_GT(v.surge_mass(), 0);
    EXPECT_GT(v.sway_mass(), 0);
    EXPECT_GT(v.heave_mass(), 0);
    EXPECT_GT(v.pitch_inertia(), 0);
    EXPECT_GT(v.yaw_inertia(), 0);
    ++count;
  }
  EXPECT_GE(count, 2);
}

TEST(VehicleTest, Sprite200ReadsTable1AsPrinted) {
  const Vehicle v = test::sprite200();
  EXPECT_DOUBLE_EQ(v.body.mass_kg, 11.0);
  EXPECT_DOUBLE_EQ(v.body.length_m, 1.2);
  EXPECT_DOUBLE_EQ(v.body.Iyy_kg_m2, 0.8);
  EXPECT_DOUBLE_EQ(v.hydro.X_udot, -0.683);
  EXPECT_DOUBLE_EQ(v.hydro.N_rdot, -2.918);
  EXPECT_DOUBLE_EQ(v.hydro.Z_qq, -41.9);  // printed value, not the corrected one
  EXPECT_DOUBLE_EQ(v.pitch_inertia(), 0.8 + 2.918);
  EXPECT_NEAR(v.servo.max_angle_rad, deg_to_rad(30), 1e-15);  // degrees in the file
  EXPECT_EQ(v.model.pitch_restoring_sign, PitchRestoringSign::physical);
  EXPECT_FALSE(v.model.include_net_buoyancy);

  const Vehicle corrected =
      load_vehicle(test::source_path("data/vehicles/sprite200-corrected.toml"));
  EXPECT_DOUBLE_EQ(corrected.hydro.Z_qq, -0.419);
  EXPECT_DOUBLE_EQ(corrected.hydro.M_uw, 15.9);
}

// --- values out of range -------------------------------------------------------------------------

TEST_F(VehicleFileTest, NonPositiveBodyValues) {
  for (const auto& [key, value, shown] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"mass_kg", "-11.0", "-11"},
           {"mass_kg", "0", "0"},
           {"length_m", "-1.2", "-1.2"},
           {"water_density_kg_m3", "0", "0"},
           {"Iyy_kg_m2", "-0.8", "-0.8"},
           {"Ixx_kg_m2", "0.0", "0"}}) {
    SCOPED_TRACE(key + " = " + value);
    const std::string path = edit({{key, value}});
    EXPECT_TRUE(Rejects(path, key + " = " + value, "body." + key,
                        {"must be a finite number > 0", "(got " + shown + ")"}));
  }
}

TEST_F(VehicleFileTest, AddedMassMustLeaveAPositiveEffectiveMass) {
  // m − X_udot ≤ 0: an added mass of the wrong sign and as large as the body.
  const std::string surge = edit({{"X_udot", "11.0"}}, "surge");
  EXPECT_TRUE(Rejects(surge, "X_udot = 11.0", "hydro.X_udot",
                      {"m − X_udot", "must be > 0", "body.mass_kg"}));
  const std::string sway = edit({{"Y_vdot", "20.0"}}, "sway");
  EXPECT_TRUE(Rejects(sway, "Y_vdot = 20.0", "hydro.Y_vdot", {"m − Y_vdot", "-9"}));
  const std::string heave = edit({{"Z_wdot", "12"}}, "heave");
  EXPECT_TRUE(Rejects(heave, "Z_wdot = 12", "hydro.Z_wdot", {"m − Z_wdot"}));
}

TEST_F(VehicleFileTest, AddedInertiaMustLeaveAPositiveEffectiveInertia) {
  // I − added inertia > 0: Iyy = Izz = 0.8 kg·m².
  const std::string pitch = edit({{"M_qdot", "0.9"}}, "pitch");
  EXPECT_TRUE(Rejects(pitch, "M_qdot = 0.9", "hydro.M_qdot",
                      {"Iyy − M_qdot", "= -0.1", "must be > 0", "body.Iyy_kg_m2"}));
  const std::string yaw = edit({{"N_rdot", "0.8"}}, "yaw");
  EXPECT_TRUE(Rejects(yaw, "N_rdot = 0.8", "hydro.N_rdot", {"Izz − N_rdot", "= 0 "}));
  // Just below the body inertia is accepted.
  const std::string edge = edit({{"N_rdot", "0.79"}}, "edge");
  EXPECT_NEAR(load_vehicle(edge).yaw_inertia(), 0.01, 1e-12);
}

TEST(VehicleTest, ValidateChecksAVehicleBuiltInCode) {
  // No file and no line: validate() names the key only (the loaders add where it was written).
  Vehicle v = test::sprite200();
  v.hydro.M_qdot = v.body.Iyy_kg_m2 + 1;
  ASSERT_TRUE(v.validate().has_value());
  EXPECT_EQ(v.validate()->key, "hydro.M_qdot");
  v = test::sprite200();
  v.hydro.N_uv = std::nan("");
  ASSERT_TRUE(v.validate().has_value());
  EXPECT_EQ(v.validate()->key, "hydro.N_uv");
  v = test::sprite200();
  v.servo.max_angle_rad = deg_to_rad(95);
  ASSERT_TRUE(v.validate().has_value());
  EXPECT_EQ(v.validate()->key, "servo.max_angle_deg");
}

TEST_F(VehicleFileTest, FinsServoAndThruster) {
  struct Case {
    const char* key;
    const char* value;
    const char* dotted;
    const char* valid;
  };
  for (const Case& c :
       {Case{"area_m2", "-0.01", "fins.rudder.area_m2", "> 0"},
        Case{"lift_slope_per_rad", "0", "fins.rudder.lift_slope_per_rad", "> 0"},
        Case{"gain", "0", "servo.gain", "> 0"},
        Case{"time_constant_s", "0", "servo.time_constant_s", "> 0"},
        Case{"time_constant_s", "-0.1", "servo.time_constant_s", "> 0"},
        Case{"max_angle_deg", "95", "servo.max_angle_deg", "(0, 90)"},
        Case{"max_angle_deg", "90", "servo.max_angle_deg", "(0, 90)"},
        Case{"max_angle_deg", "-5", "servo.max_angle_deg", "(0, 90)"},
        Case{"thrust_coefficient_N_per_rpm2", "0", "thruster.thrust_coefficient_N_per_rpm2", "> 0"},
        Case{"max_rpm", "-3000", "thruster.max_rpm", "> 0"}}) {
    SCOPED_TRACE(std::string(c.key) + " = " + c.value);
    const std::string path = edit({{c.key, c.value}});
    EXPECT_TRUE(Rejects(path, std::string(c.key) + " = " + c.value, c.dotted, {c.valid}));
  }
}

TEST_F(VehicleFileTest, NonFiniteNumbers) {
  for (const auto& [key, value, dotted] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"N_ur", "inf", "hydro.N_ur"},
           {"z_B_m", "nan", "body.z_B_m"},
           {"mass_kg", "-inf", "body.mass_kg"},
           {"arm_m", "nan", "fins.rudder.arm_m"},
           {"max_rpm", "inf", "thruster.max_rpm"}}) {
    SCOPED_TRACE(dotted);
    const std::string path = edit({{key, value}});
    EXPECT_TRUE(Rejects(path, key + " = " + value, dotted, {"must be a finite number"}));
  }
}

// --- keys and types ------------------------------------------------------------------------------

TEST_F(VehicleFileTest, UnknownKeySuggests) {
  const std::string servo = variant("[servo]\n", "[servo]\ngian = 1.0\n");
  EXPECT_TRUE(Rejects(servo, "gian", "servo.gian",
                      {"unknown key in table [servo]", "did you mean 'gain'?"}));
  const std::string top = variant("[body]", "[bdy]\nx = 1\n[body]", "top");
  EXPECT_TRUE(Rejects(top, "[bdy]", "bdy", {"unknown key at the top level", "'body'"}));
  const std::string hydro = variant("[hydro]\n", "[hydro]\nK_pp = -0.1\n", "hydro");
  EXPECT_TRUE(Rejects(hydro, "K_pp", "hydro.K_pp", {"unknown key in table [hydro]"}));
}

TEST_F(VehicleFileTest, MisspeltRequiredKeyIsPointedAt) {
  const std::string path = variant("Y_vdot =", "Y_vdto =");
  EXPECT_TRUE(Rejects(path, "Y_vdto", "hydro.Y_vdot",
                      {"missing required key", "'Y_vdto'", "did you mean 'Y_vdot'?"}));
  const std::string fins = variant("lift_slope_per_rad =", "lift_slop_per_rad =", "fins");
  EXPECT_TRUE(Rejects(fins, "lift_slop_per_rad", "fins.rudder.lift_slope_per_rad",
                      {"did you mean 'lift_slope_per_rad'?"}));
}

TEST_F(VehicleFileTest, MissingKeyIsNotBlamedOnASimilarValidKey) {
  // Ixx, Iyy, Izz and Y_vv, Y_uv differ by one letter: deleting one must not suggest another.
  const std::string ixx = edit({{"Ixx_kg_m2", ""}}, "ixx");
  EXPECT_TRUE(Rejects(ixx, "[body]", "body.Ixx_kg_m2", {"missing required key (a number)"}));
  const std::string yvv = edit({{"Y_vv", ""}}, "yvv");
  EXPECT_TRUE(Rejects(yvv, "[hydro]", "hydro.Y_vv", {"missing required key (a number)"}));
  try {
    (void)load_vehicle(yvv);
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).find("Y_uv"), std::string::npos) << error.what();
  }
}

TEST_F(VehicleFileTest, MissingTablesAndKeys) {
  const std::string fins = variant("[fins.elevator]", "[fins.elevatr]");
  EXPECT_TRUE(Rejects(fins, "[fins.elevatr]", "fins.elevator",
                      {"missing required key (a table)", "did you mean 'elevator'?"}));
  const std::string name = edit({{"name", ""}}, "name");
  EXPECT_TRUE(Rejects(name, "", "name", {"missing required key (a string)"}));
  const std::string thrust = edit({{"thrust_coefficient_N_per_rpm2", ""}}, "thrust");
  EXPECT_TRUE(Rejects(thrust, "[thruster]", "thruster.thrust_coefficient_N_per_rpm2",
                      {"missing required key"}));
}

TEST_F(VehicleFileTest, WrongTypes) {
  const std::string mass = edit({{"mass_kg", "\"11\""}}, "mass");
  EXPECT_TRUE(Rejects(mass, "mass_kg", "body.mass_kg", {"expected a number, got a string"}));
  const std::string flag = edit({{"include_net_buoyancy", "0"}}, "flag");
  EXPECT_TRUE(Rejects(flag, "include_net_buoyancy", "model.include_net_buoyancy",
                      {"expected true or false, got an integer"}));
  const std::string body = edit({{"name", "\"x\"\nbody = 3"}}, "body");
  // "body = 3" at the top level and then [body]: TOML itself refuses the redefinition.
  EXPECT_TRUE(Rejects(body, "[body]", "", {"TOML syntax error"}));
}

TEST_F(VehicleFileTest, ChoicesSuggest) {
  const std::string path = edit({{"pitch_restoring_sign", "\"physicl\""}});
  EXPECT_TRUE(Rejects(path, "pitch_restoring_sign", "model.pitch_restoring_sign",
                      {"unknown value 'physicl'", "did you mean 'physical'?", "paper_literal"}));
  const std::string literal = edit({{"pitch_restoring_sign", "\"paper_literal\""}}, "literal");
  EXPECT_EQ(load_vehicle(literal).model.pitch_restoring_sign, PitchRestoringSign::paper_literal);
}

TEST_F(VehicleFileTest, OptionalPartsTakeTheirDefaults) {
  std::string text = shipped_;
  text.erase(text.find("[model]"));  // the last table
  const Vehicle v = load_vehicle(write(edit_lines(text, {{"max_rpm", ""}}), "defaults"));
  EXPECT_EQ(v.model.pitch_restoring_sign, PitchRestoringSign::physical);
  EXPECT_FALSE(v.model.include_net_buoyancy);
  EXPECT_DOUBLE_EQ(v.thruster.max_rpm, 3000);
}

TEST_F(VehicleFileTest, IntegersAreAcceptedWhereNumbersAre) {
  const std::string path = edit({{"mass_kg", "11"}});
  EXPECT_DOUBLE_EQ(load_vehicle(path).body.mass_kg, 11.0);
}

// --- files ---------------------------------------------------------------------------------------

TEST_F(VehicleFileTest, MissingFileAndSyntaxError) {
  const std::string missing = (root_ / "nope.toml").string();
  EXPECT_TRUE(Rejects(missing, "", "", {"file not found"}));
  const std::string syntax = edit({{"mass_kg", "11.0.0"}}, "syntax");
  EXPECT_TRUE(Rejects(syntax, "mass_kg", "", {"TOML syntax error"}));
  const std::string duplicate = variant("mass_kg =", "mass_kg = 12\nmass_kg =", "dup");
  EXPECT_TRUE(Rejects(duplicate, "mass_kg = 11", "", {"TOML syntax error", "mass_kg"}));
}

TEST_F(VehicleFileTest, MessageFormatIsFileLineKeyWhat) {
  const std::string path = edit({{"mass_kg", "-11"}});
  const int line = line_containing(read_text(path), "mass_kg = -11");
  try {
    (void)load_vehicle(path);
    ADD_FAILURE() << "did not throw";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ":" + std::to_string(line) +
                  ": key 'body.mass_kg': must be a finite number > 0 kg (got -11)");
  }
}

}  // namespace
}  // namespace auvsim
