// The 6-DOF Prestero model (model/prestero6dof.hpp) on REMUS-100: invariants and limits
// (equilibrium, exact mirror symmetry, energy, roll lock, frames) and its vehicle files (the
// shipped ones load; bad ones are refused naming file, line and key).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "auvsim/analysis/straight_line_stability.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "auvsim/model/prestero6dof.hpp"
#include "file_edit_support.hpp"
#include "test_support.hpp"

namespace auvsim {
namespace {

namespace fs = std::filesystem;
using test::edit_lines;
using test::line_containing;
using test::read_text;
using test::source_path;

SixDofVehicle remus100() {
  return load_six_dof_vehicle(source_path("data/vehicles/remus100.toml"));
}

/// Classical RK4 of the rigid body with the fins held, no current.
SixDofState rk4(const SixDofRigidBody& body, const SixDofState& s, const FinAngles& fins,
                double h) {
  const auto add = [](const SixDofState& a, const SixDofState& b, double f) {
    SixDofState out;
    for (int i = 0; i < k6StateSize; ++i) out[i] = a[i] + f * b[i];
    return out;
  };
  const SixDofState k1 = body.derivative(s, fins, {});
  const SixDofState k2 = body.derivative(add(s, k1, h / 2), fins, {});
  const SixDofState k3 = body.derivative(add(s, k2, h / 2), fins, {});
  const SixDofState k4 = body.derivative(add(s, k3, h), fins, {});
  SixDofState next;
  for (int i = 0; i < k6StateSize; ++i) {
    next[i] = s[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return next;
}

SixDofState level_at(double u_mps) {
  SixDofState s{};
  s[k6U] = u_mps;
  s[k6Z] = 10;
  return s;
}

TEST(Remus100Test, ShippedFilesLoadWithThePrintedCoefficients) {
  const SixDofVehicle printed = remus100();
  EXPECT_EQ(printed.hydro.Y_vv, -1310.0);
  EXPECT_EQ(printed.hydro.Z_ww, -131.0);
  EXPECT_EQ(printed.fins.Y_uudr, 9.64);
  EXPECT_EQ(printed.fins.N_uudr, -6.15);
  EXPECT_EQ(printed.body.z_g_m, 0.0196);
  EXPECT_FALSE(printed.roll_locked);
  const SixDofVehicle alternative =
      load_six_dof_vehicle(source_path("data/vehicles/remus100-yvv131.toml"));
  EXPECT_EQ(alternative.hydro.Y_vv, -131.0);
  // The alternative differs in Y_vv only.
  SixDofVehicle same = alternative;
  same.hydro.Y_vv = printed.hydro.Y_vv;
  for (const auto& p : SixDofHydro::parameters()) {
    EXPECT_EQ(p.get(same.hydro), p.get(printed.hydro)) << p.name;
  }
}

TEST(Remus100Test, EveryShipped6DofVehicleLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(source_path("data/vehicles"))) {
    if (entry.path().extension() != ".toml" || !is_six_dof_vehicle_file(entry.path().string())) {
      continue;
    }
    SCOPED_TRACE(entry.path().string());
    SixDofVehicle v;
    ASSERT_NO_THROW(v = load_six_dof_vehicle(entry.path().string()));
    EXPECT_FALSE(v.validate().has_value());
    EXPECT_NO_THROW(SixDofRigidBody{v});
    ++count;
  }
  EXPECT_GE(count, 2);
}

TEST(Remus100Test, ParametersAreSetAndReadByTheirFileKeys) {
  SixDofVehicle v = remus100();
  const std::vector<std::string> names = six_dof_parameter_names();
  EXPECT_EQ(names.front(), "body.mass_kg");
  EXPECT_NE(std::find(names.begin(), names.end(), "fins.lift_speed"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "servo.max_angle_deg"), names.end());
  // Each key reads what the file wrote, and a set changes that one field only.
  for (const std::string& key : names) {
    SixDofVehicle changed = v;
    const double before = get_six_dof_parameter(v, key);
    // An absent fin limit of its own (NaN: the shared one) is given one.
    const double after = key == "fins.lift_speed" ? 1.0 : std::isnan(before) ? 20.0 : before + 0.5;
    set_six_dof_parameter(changed, key, after);
    EXPECT_NEAR(get_six_dof_parameter(changed, key), after, 1e-12) << key;
    for (const std::string& other : names) {
      if (other != key) {
        const double now = get_six_dof_parameter(changed, other);
        const double was = get_six_dof_parameter(v, other);
        EXPECT_TRUE(now == was || (std::isnan(now) && std::isnan(was)))
            << key << " changed " << other;
      }
    }
  }
  EXPECT_EQ(get_six_dof_parameter(v, "hydro.Y_vv"), -1310.0);
  EXPECT_NEAR(get_six_dof_parameter(v, "servo.max_angle_deg"), 13.6, 1e-12);
  try {
    set_six_dof_parameter(v, "hydro.Y_vw", 1);
    FAIL() << "an unknown key was taken";
  } catch (const InvalidParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("did you mean"), std::string::npos) << error.what();
  }
  EXPECT_THROW(get_six_dof_parameter(v, "Y_vv"), InvalidParameterError);
}

TEST(Remus100Test, MassMatrixHasPresterosCouplingsAndIsSymmetric) {
  const SixDofVehicle v = remus100();
  const SixDofRigidBody body(v);
  const auto& M = body.mass_matrix();
  const auto at = [&M](int i, int j) { return M[i * 6 + j]; };
  const double m = v.body.mass_kg, zg = v.body.z_g_m;
  EXPECT_DOUBLE_EQ(at(0, 0), m - v.hydro.X_udot);
  EXPECT_DOUBLE_EQ(at(3, 3), v.body.Ixx_kg_m2 - v.hydro.K_pdot);
  EXPECT_DOUBLE_EQ(at(0, 4), m * zg);   // u–q
  EXPECT_DOUBLE_EQ(at(1, 3), -m * zg);  // v–p
  EXPECT_DOUBLE_EQ(at(1, 5), -v.hydro.Y_rdot);
  EXPECT_DOUBLE_EQ(at(5, 1), -v.hydro.N_vdot);
  EXPECT_DOUBLE_EQ(at(2, 4), -v.hydro.Z_qdot);
  EXPECT_DOUBLE_EQ(at(4, 2), -v.hydro.M_wdot);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) EXPECT_EQ(at(i, j), at(j, i)) << i << "," << j;
  }
  // M ν̇ = τ is solved: the derivative's accelerations times M give back the wrench.
  SixDofState s = level_at(1.3);
  s[k6V] = 0.1, s[k6W] = -0.05, s[k6P] = 0.2, s[k6Q] = -0.03, s[k6R] = 0.15;
  s[k6Phi] = 0.1, s[k6Theta] = 0.05;
  const FinAngles fins{0.1, -0.05};
  const SixDofState d = body.derivative(s, fins, {});
  const BodyWrench tau = body.wrench(s, fins);
  for (int i = 0; i < 6; ++i) {
    double sum = 0;
    for (int j = 0; j < 6; ++j) sum += at(i, j) * d[k6U + j];
    EXPECT_NEAR(sum, tau[i], 1e-12 * (1 + std::abs(tau[i]))) << "row " << i;
  }
}

TEST(Remus100Test, StraightAndLevelAtTheDesignSpeedIsAnEquilibrium) {
  const SixDofRigidBody body(remus100());
  const SixDofState d = body.derivative(level_at(1.5), {}, {});
  for (int i = k6Y; i < k6StateSize; ++i) EXPECT_NEAR(d[i], 0.0, 1e-14) << "index " << i;
  EXPECT_DOUBLE_EQ(d[k6X], 1.5);
  // Slower, the thrust accelerates it; faster, the drag slows it.
  EXPECT_GT(body.derivative(level_at(1.2), {}, {})[k6U], 0);
  EXPECT_LT(body.derivative(level_at(1.8), {}, {})[k6U], 0);
}

TEST(Remus100Test, WithFixedFinsThisCoefficientSetIsUnstableInBothPlanes) {
  // Why every reference manoeuvre holds pitch, and why the spiral test matters: the Munk
  // moments (M_uw = 24, N_uv = −24 kg) outweigh the fins' and the hull's damping. A nose-up
  // pitch of 0.01° at the design speed, fins at zero, grows more than a hundredfold within
  // 30 s; a yaw rate of 0.01 rad/s grows fivefold within 5 s (the linear sway–yaw system at 1.5 m/s
  // has det < 0: (Y_uv u)(N_ur u) < (Y_ur − m) u · N_uv u).
  const SixDofRigidBody body(remus100());
  SixDofState s = level_at(1.5);
  s[k6Theta] = deg_to_rad(0.01);
  for (int k = 0; k < 3000; ++k) s = rk4(body, s, {}, 0.01);
  EXPECT_GT(std::abs(s[k6Theta]), deg_to_rad(1.0));
  SixDofVehicle level = remus100();
  level.roll_locked = true;
  const SixDofRigidBody locked(level);
  SixDofState h = level_at(1.5);
  h[k6R] = 0.01;
  for (int k = 0; k < 500; ++k) h = rk4(locked, h, {}, 0.01);
  EXPECT_GT(std::abs(h[k6R]), 0.05);
  EXPECT_LT(std::abs(h[k6Theta]), 1e-3) << "the growth is in the horizontal plane";
}

TEST(Remus100Test, LinearisedStabilityMatchesTheClosedFormSwayYawModes) {
  SixDofVehicle v = remus100();
  v.roll_locked = true;
  const SixDofRigidBody body(v);
  const double u = 1.5, m = v.body.mass_kg;
  const StraightLineStability stability = straight_line_stability(body, u);
  // The sway–yaw system by hand: M_h [v̇ ṙ]ᵀ = A [v r]ᵀ.
  const double m11 = m - v.hydro.Y_vdot, m12 = -v.hydro.Y_rdot;
  const double m21 = -v.hydro.N_vdot, m22 = v.body.Izz_kg_m2 - v.hydro.N_rdot;
  const double a11 = v.hydro.Y_uv * u, a12 = (v.hydro.Y_ur - m) * u;
  const double a21 = v.hydro.N_uv * u, a22 = v.hydro.N_ur * u;
  const double det_m = m11 * m22 - m12 * m21;
  const double b11 = (m22 * a11 - m12 * a21) / det_m, b12 = (m22 * a12 - m12 * a22) / det_m;
  const double b21 = (-m21 * a11 + m11 * a21) / det_m, b22 = (-m21 * a12 + m11 * a22) / det_m;
  const double trace = b11 + b22, det = b11 * b22 - b12 * b21;
  const double root = std::sqrt(trace * trace / 4 - det);
  ASSERT_EQ(stability.horizontal.eigenvalues.size(), 2U);
  EXPECT_NEAR(stability.horizontal.eigenvalues[0].real(), trace / 2 + root, 1e-6);
  EXPECT_NEAR(stability.horizontal.eigenvalues[1].real(), trace / 2 - root, 1e-6);
  EXPECT_FALSE(stability.horizontal.stable);
  EXPECT_FALSE(stability.vertical.stable);
  EXPECT_TRUE(stability.vertical_with_pitch_hold.stable) << "the reference pitch hold works";
  // With roll free the lateral system has four modes; still one unstable.
  const StraightLineStability free = straight_line_stability(SixDofRigidBody(remus100()), u);
  EXPECT_EQ(free.horizontal.eigenvalues.size(), 4U);
  EXPECT_GT(free.horizontal.eigenvalues[0].real(), 0);
  EXPECT_THROW(straight_line_stability(body, 0), InvalidParameterError);
}

TEST(Remus100Test, FinSignsFollowPrestero) {
  const SixDofRigidBody body(remus100());
  const SixDofState s = level_at(1.5);
  const SixDofState rudder = body.derivative(s, {0.1, 0}, {});
  EXPECT_LT(rudder[k6R], 0) << "a positive rudder turns to port";
  const SixDofState stern = body.derivative(s, {0, 0.1}, {});
  EXPECT_LT(stern[k6Q], 0) << "a positive stern plane pitches the nose down";
  const BodyWrench tau = body.wrench(s, {0, 0.1});
  EXPECT_LT(tau[2], 0) << "and lifts (force up, −z)";
  const BodyWrench sway = body.wrench(s, {0.1, 0});
  EXPECT_NEAR(sway[1], 9.64 * 1.5 * 1.5 * 0.1, 1e-12) << "the rudder's sway force";
}

TEST(Remus100Test, MirrorImageStatesHaveMirrorImageDerivativesExactly) {
  const SixDofRigidBody body(remus100());
  SixDofState s = level_at(1.4);
  s[k6X] = 3, s[k6Y] = 2, s[k6V] = 0.12, s[k6W] = -0.04, s[k6P] = 0.3, s[k6Q] = 0.02;
  s[k6R] = -0.2, s[k6Phi] = 0.15, s[k6Theta] = -0.07, s[k6Psi] = 0.8;
  SixDofState mirror = s;
  for (int i : {k6Y, k6Phi, k6Psi, k6V, k6P, k6R}) mirror[i] = -s[i];
  const FinAngles fins{0.2, 0.05};
  const SixDofState d = body.derivative(s, fins, {});
  const SixDofState dm = body.derivative(mirror, {-fins.rudder_rad, fins.stern_rad}, {});
  for (int i = 0; i < k6StateSize; ++i) {
    const bool odd = i == k6Y || i == k6Phi || i == k6Psi || i == k6V || i == k6P || i == k6R;
    EXPECT_EQ(dm[i], odd ? -d[i] : d[i]) << "index " << i;
  }
}

/// A vehicle whose only forces are rigid-body ones and a conservative restoring couple: no
/// added mass, damping, lift, fins or thrust.
SixDofVehicle rigid_only() {
  SixDofVehicle v = remus100();
  v.hydro = SixDofHydro{};
  v.fins = SixDofFins{};
  v.propulsion = SixDofPropulsion{};
  return v;
}

/// Kinetic plus potential energy: with W = B and the CG z_g below the CB at the origin, the
/// restoring couple's potential is −z_g W cos φ cos θ.
double total_energy(const SixDofRigidBody& body, const SixDofState& s) {
  const SixDofBody& b = body.vehicle().body;
  return body.kinetic_energy(s) - b.z_g_m * b.weight_N * std::cos(s[k6Phi]) * std::cos(s[k6Theta]);
}

TEST(Remus100Test, WithoutDampingThrustOrFinsEnergyIsConservedToTheIntegratorsOrder) {
  SixDofVehicle v = rigid_only();
  v.body.x_g_m = 0.01;  // an offset CG in every direction exercises every Coriolis term
  v.body.y_g_m = -0.005;
  v.body.x_b_m = 0.01;
  v.body.y_b_m = -0.005;
  const SixDofRigidBody body(v);
  SixDofState start = level_at(1.2);
  start[k6V] = 0.3, start[k6W] = -0.2, start[k6P] = 0.8, start[k6Q] = 0.3, start[k6R] = -0.4;
  start[k6Phi] = 0.3, start[k6Theta] = 0.2;
  const double e0 = total_energy(body, start);
  const auto drift = [&](double h) {
    SixDofState s = start;
    double worst = 0;
    for (int k = 0; k < std::lround(20.0 / h); ++k) {
      s = rk4(body, s, {}, h);
      worst = std::max(worst, std::abs(total_energy(body, s) - e0));
    }
    return worst / std::abs(e0);
  };
  const double coarse = drift(0.02), fine = drift(0.01);
  EXPECT_LT(fine, 1e-7);
  EXPECT_GT(coarse / fine, 10.0) << "RK4: halving the step divides the drift by about 16";
  EXPECT_LT(coarse / fine, 64.0);
}

TEST(Remus100Test, RollLockedKeepsRollAndRollRateAtZero) {
  SixDofVehicle v = remus100();
  v.roll_locked = true;
  const SixDofRigidBody locked(v);
  SixDofState s = level_at(1.5);
  for (int k = 0; k < 2000; ++k) s = rk4(locked, s, {deg_to_rad(-15), 0.02}, 0.01);
  EXPECT_EQ(s[k6Phi], 0.0);
  EXPECT_EQ(s[k6P], 0.0);
  EXPECT_GT(s[k6R], 0.05) << "it still turns to starboard";
  // The free vehicle banks in the same turn.
  const SixDofRigidBody free(remus100());
  SixDofState f = level_at(1.5);
  for (int k = 0; k < 2000; ++k) f = rk4(free, f, {deg_to_rad(-15), 0.02}, 0.01);
  EXPECT_GT(std::abs(f[k6Phi]), deg_to_rad(0.5));
}

TEST(Remus100Test, RotationsAreOrthonormalAndInverse) {
  const Vector3 v{0.3, -1.2, 0.7};
  for (const auto& [phi, theta, psi] :
       {std::tuple{0.0, 0.0, 0.0}, std::tuple{0.4, -0.3, 2.0}, std::tuple{-1.0, 1.2, -2.5}}) {
    const Vector3 ned = body_to_ned(phi, theta, psi, v);
    EXPECT_NEAR(std::hypot(ned.x, ned.y, ned.z), std::hypot(v.x, v.y, v.z), 1e-14);
    const Vector3 back = ned_to_body(phi, theta, psi, ned);
    EXPECT_NEAR(back.x, v.x, 1e-14);
    EXPECT_NEAR(back.y, v.y, 1e-14);
    EXPECT_NEAR(back.z, v.z, 1e-14);
  }
  // Pure yaw of 90°: body forward is east.
  const Vector3 east = body_to_ned(0, 0, kPi / 2, {1, 0, 0});
  EXPECT_NEAR(east.y, 1.0, 1e-15);
  // Pure pitch nose-up: body forward climbs (z decreases).
  EXPECT_LT(body_to_ned(0, 0.3, 0, {1, 0, 0}).z, 0);
  // Pure roll to starboard: body y points down.
  EXPECT_GT(body_to_ned(0.3, 0, 0, {0, 1, 0}).z, 0);
}

TEST(Remus100Test, NearTheEulerSingularityTheRunStopsWithAClearError) {
  SixDofState s = level_at(1.5);
  s[k6Theta] = deg_to_rad(86);
  try {
    check_six_dof_state(s, 12.5);
    FAIL() << "did not throw";
  } catch (const SimulationError& error) {
    EXPECT_EQ(error.variable(), "theta");
    EXPECT_NE(std::string(error.what()).find("singular at ±90°"), std::string::npos);
  }
  s[k6Theta] = 0;
  s[k6V] = std::nan("");
  EXPECT_THROW(check_six_dof_state(s, 1), SimulationError);
}

class SixDofVehicleFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("auvsim_six_dof_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(root_);
    shipped_ = read_text(source_path("data/vehicles/remus100.toml"));
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string write(const std::string& text) {
    const fs::path path = root_ / "vehicle.toml";
    std::ofstream(path) << text;
    return path.string();
  }

  /// Loading `text` throws an InputError at the line holding `needle` with `key` and `part`.
  void expect_rejected(const std::string& text, const std::string& needle, const std::string& key,
                       const std::string& part) {
    const std::string path = write(text);
    try {
      (void)load_six_dof_vehicle(path);
      ADD_FAILURE() << "did not throw for key " << key;
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), path);
      EXPECT_EQ(error.key(), key) << error.what();
      EXPECT_EQ(error.line(), needle.empty() ? 0 : line_containing(text, needle)) << error.what();
      EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
    }
  }

  fs::path root_;
  std::string shipped_;
};

TEST_F(SixDofVehicleFileTest, BadValuesAreRefusedWithFileLineKeyAndWhatIsValid) {
  expect_rejected(edit_lines(shipped_, {{"mass_kg", "-30.51"}}), "mass_kg", "body.mass_kg", "> 0");
  expect_rejected(edit_lines(shipped_, {{"X_udot", "40.0"}}), "X_udot", "hydro.X_udot",
                  "m − X_udot");
  // The roll entry of the diagonal, which only the 6-DOF model has: Ixx = 0.177 kg·m².
  expect_rejected(edit_lines(shipped_, {{"K_pdot", "0.2"}}), "K_pdot", "hydro.K_pdot",
                  "Ixx − K_pdot = 0.177 − (0.2)");
  expect_rejected(edit_lines(shipped_, {{"N_vdot", "2.5"}}), "N_vdot", "hydro.N_vdot",
                  "must be symmetric");
  expect_rejected(edit_lines(shipped_, {{"z_g_m", "0.9"}}), "z_g_m", "body.z_g_m",
                  "not positive definite");
  expect_rejected(edit_lines(shipped_, {{"Y_rdot", "40.0"}, {"N_vdot", "40.0"}}), "Y_rdot",
                  "hydro.Y_rdot", "not positive definite");
  expect_rejected(edit_lines(shipped_, {{"thrust_N", "\"fast\""}}), "thrust_N",
                  "propulsion.thrust_N", "number");
  expect_rejected(edit_lines(shipped_, {{"max_angle_deg", "95"}}), "max_angle_deg",
                  "servo.max_angle_deg", "(0, 90)");
  const std::string with_lift = edit_lines(shipped_, {{"M_uuds", "-6.15\nlift_speed = \"speed\""}});
  expect_rejected(with_lift, "lift_speed", "fins.lift_speed", "water_speed");
  const std::string path =
      write(edit_lines(shipped_, {{"M_uuds", "-6.15\nlift_speed = \"water_speed\""}}));
  EXPECT_EQ(load_six_dof_vehicle(path).fins.lift_speed, FinLiftSpeed::water_speed);
}

TEST_F(SixDofVehicleFileTest, UnknownMissingAndMisplacedKeysAreRefused) {
  std::string misspelt = shipped_;
  misspelt.replace(misspelt.find("Y_uudr"), 6, "Y_uudR");
  expect_rejected(misspelt, "Y_uudR", "fins.Y_uudr", "did you mean 'Y_uudr'");
  expect_rejected(edit_lines(shipped_, {{"N_uudr", ""}}), "[fins]", "fins.N_uudr", "missing");
  expect_rejected(edit_lines(shipped_, {{"dynamics", ""}}), "# REMUS-100 in 6-DOF", "dynamics",
                  "prestero-6dof");
  expect_rejected(edit_lines(shipped_, {{"dynamics", "\"prestero\""}}), "dynamics", "dynamics",
                  "prestero-6dof");
  // The Sprite 200 loader does not take a 6-DOF file, and says what it is.
  const std::string path = write(shipped_);
  try {
    (void)load_vehicle(path);
    ADD_FAILURE() << "the 5-DOF loader took a 6-DOF file";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "dynamics");
    EXPECT_NE(std::string(error.what()).find("6-DOF"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace auvsim
