#include "auvsim/model/prestero6dof.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/sincos.hpp"
#include "auvsim/core/text.hpp"
#include "body_parameters.hpp"

namespace auvsim {

namespace {
using R = Range;

template <auto Member>
constexpr auto coefficient(std::string_view name, std::string_view unit,
                           std::string_view description) {
  return real_parameter<Member>(name, unit, R::any(), description);
}

using Bd = SixDofBody;
constexpr auto kBody = body_rows::joined(
    body_rows::shared<Bd>({"roll inertia about the origin", "pitch inertia about the origin",
                           "yaw inertia about the origin"}),
    std::array{
        coefficient<&Bd::x_g_m>("x_g_m", "m", "centre of gravity, forward of the origin"),
        coefficient<&Bd::y_g_m>("y_g_m", "m", "centre of gravity, starboard of the origin"),
        coefficient<&Bd::z_g_m>("z_g_m", "m", "centre of gravity, below the origin"),
        coefficient<&Bd::x_b_m>("x_b_m", "m", "centre of buoyancy, forward of the origin"),
        coefficient<&Bd::y_b_m>("y_b_m", "m", "centre of buoyancy, starboard of the origin"),
        coefficient<&Bd::z_b_m>("z_b_m", "m", "centre of buoyancy, below the origin"),
    });

using H = SixDofHydro;
constexpr std::string_view kAdded = "added mass";
constexpr std::string_view kDamping = "cross-flow drag (multiplies x|x|)";
constexpr std::string_view kCross = "added-mass cross term";
constexpr std::string_view kLift = "body lift, Munk moment and fin lift, combined";
constexpr std::array kHydro{
    coefficient<&H::X_udot>("X_udot", "kg", kAdded),
    coefficient<&H::Y_vdot>("Y_vdot", "kg", kAdded),
    coefficient<&H::Z_wdot>("Z_wdot", "kg", kAdded),
    coefficient<&H::K_pdot>("K_pdot", "kg·m²/rad", kAdded),
    coefficient<&H::M_qdot>("M_qdot", "kg·m²/rad", kAdded),
    coefficient<&H::N_rdot>("N_rdot", "kg·m²/rad", kAdded),
    coefficient<&H::Y_rdot>("Y_rdot", "kg·m/rad", kAdded),
    coefficient<&H::Z_qdot>("Z_qdot", "kg·m/rad", kAdded),
    coefficient<&H::M_wdot>("M_wdot", "kg·m", kAdded),
    coefficient<&H::N_vdot>("N_vdot", "kg·m", kAdded),
    coefficient<&H::X_uu>("X_uu", "kg/m", "axial drag X_u|u| (multiplies u|u|)"),
    coefficient<&H::X_wq>("X_wq", "kg/rad", kCross),
    coefficient<&H::X_qq>("X_qq", "kg·m/rad", "added-mass cross term (multiplies q²)"),
    coefficient<&H::X_vr>("X_vr", "kg/rad", kCross),
    coefficient<&H::X_rr>("X_rr", "kg·m/rad", "added-mass cross term (multiplies r²)"),
    coefficient<&H::Y_vv>("Y_vv", "kg/m", kDamping),
    coefficient<&H::Y_rr>("Y_rr", "kg·m/rad²", kDamping),
    coefficient<&H::Y_uv>("Y_uv", "kg/m", kLift),
    coefficient<&H::Y_wp>("Y_wp", "kg/rad", kCross),
    coefficient<&H::Y_ur>("Y_ur", "kg/rad", kLift),
    coefficient<&H::Y_pq>("Y_pq", "kg·m/rad", kCross),
    coefficient<&H::Z_ww>("Z_ww", "kg/m", kDamping),
    coefficient<&H::Z_qq>("Z_qq", "kg·m/rad²", kDamping),
    coefficient<&H::Z_uw>("Z_uw", "kg/m", kLift),
    coefficient<&H::Z_uq>("Z_uq", "kg/rad", kLift),
    coefficient<&H::Z_vp>("Z_vp", "kg/rad", kCross),
    coefficient<&H::Z_rp>("Z_rp", "kg/rad", kCross),
    coefficient<&H::K_pp>("K_pp", "kg·m²/rad²", "rolling resistance K_p|p|"),
    coefficient<&H::M_ww>("M_ww", "kg", kDamping),
    coefficient<&H::M_qq>("M_qq", "kg·m²/rad²", kDamping),
    coefficient<&H::M_rp>("M_rp", "kg·m²/rad²", kCross),
    coefficient<&H::M_uq>("M_uq", "kg·m/rad", kLift),
    coefficient<&H::M_uw>("M_uw", "kg", kLift),
    coefficient<&H::M_vp>("M_vp", "kg·m/rad", kCross),
    coefficient<&H::N_vv>("N_vv", "kg", kDamping),
    coefficient<&H::N_rr>("N_rr", "kg·m²/rad²", kDamping),
    coefficient<&H::N_uv>("N_uv", "kg", kLift),
    coefficient<&H::N_pq>("N_pq", "kg·m²/rad²", kCross),
    coefficient<&H::N_wp>("N_wp", "kg·m/rad", kCross),
    coefficient<&H::N_ur>("N_ur", "kg·m/rad", kLift),
};

using Fn = SixDofFins;
constexpr std::array<std::string_view, 2> kLiftSpeedNames{"surge", "water_speed"};
constexpr std::array kFins{
    coefficient<&Fn::Y_uudr>("Y_uudr", "kg/(m·rad)", "rudder sway force Y_uuδr (× u² δr)"),
    coefficient<&Fn::N_uudr>("N_uudr", "kg/rad", "rudder yaw moment N_uuδr (× u² δr)"),
    coefficient<&Fn::Z_uuds>("Z_uuds", "kg/(m·rad)", "stern-plane heave force Z_uuδs (× u² δs)"),
    coefficient<&Fn::M_uuds>("M_uuds", "kg/rad", "stern-plane pitch moment M_uuδs (× u² δs)"),
    choice_parameter<&Fn::lift_speed>("lift_speed", kLiftSpeedNames,
                                      "the speed squared in the fin law: surge (u², Prestero) or "
                                      "water_speed (u² + v² + w²)"),
};

using Pr = SixDofPropulsion;
constexpr std::array kPropulsion{
    // ≥ 0: the hydrodynamic model is a forward-speed one (0 for coasting tests); the autopilot's
    // view derives its thrust coefficient from it.
    real_parameter<&Pr::thrust_N>("thrust_N", "N", R::non_negative(),
                                  "constant thrust X_T along x_B"),
    coefficient<&Pr::roll_torque_Nm>("roll_torque_Nm", "N·m", "propeller roll torque K_T"),
};

constexpr int kRoll = 3;  // index of p in ν

/// The inverse of M restricted to the degrees of freedom `active`, computed block by block:
/// degrees of freedom that M does not couple (for an axisymmetric vehicle, the longitudinal
/// u, w, q and the lateral v, p, r) are factorised apart, so that their inverse has exact
/// zeros between blocks and a motion in one plane picks up no round-off from the other (mirror
/// symmetry is then exact). Each block is factorised once with Eigen's partial-pivot LU.
std::array<double, 36> block_inverse(const std::array<double, 36>& mass,
                                     const std::array<bool, 6>& active) {
  std::array<int, 6> block{-1, -1, -1, -1, -1, -1};
  int blocks = 0;
  for (int start = 0; start < 6; ++start) {
    if (!active[start] || block[start] >= 0) continue;
    std::vector<int> stack{start};
    block[start] = blocks;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      for (int j = 0; j < 6; ++j) {
        if (active[j] && block[j] < 0 && (mass[i * 6 + j] != 0 || mass[j * 6 + i] != 0)) {
          block[j] = blocks;
          stack.push_back(j);
        }
      }
    }
    ++blocks;
  }
  std::array<double, 36> inverse{};
  for (int b = 0; b < blocks; ++b) {
    std::vector<int> members;
    for (int i = 0; i < 6; ++i) {
      if (block[i] == b) members.push_back(i);
    }
    const auto n = static_cast<Eigen::Index>(members.size());
    Eigen::MatrixXd sub(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) sub(i, j) = mass[members[i] * 6 + members[j]];
    }
    const Eigen::MatrixXd sub_inverse = sub.partialPivLu().inverse();
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        inverse[members[i] * 6 + members[j]] = sub_inverse(i, j);
      }
    }
  }
  return inverse;
}

std::array<double, 36> assemble_mass_matrix(const SixDofVehicle& vehicle) {
  const SixDofBody& b = vehicle.body;
  const SixDofHydro& h = vehicle.hydro;
  const double m = b.mass_kg;
  std::array<double, 36> M{};
  const auto at = [&M](int i, int j) -> double& { return M[i * 6 + j]; };
  // Rigid body about the origin: [m I, −m S(r_g); m S(r_g), I_o].
  at(0, 0) = at(1, 1) = at(2, 2) = m;
  at(0, 4) = m * b.z_g_m;
  at(0, 5) = -m * b.y_g_m;
  at(1, 3) = -m * b.z_g_m;
  at(1, 5) = m * b.x_g_m;
  at(2, 3) = m * b.y_g_m;
  at(2, 4) = -m * b.x_g_m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 3; j < 6; ++j) at(j, i) = at(i, j);
  }
  at(3, 3) = b.Ixx_kg_m2;
  at(4, 4) = b.Iyy_kg_m2;
  at(5, 5) = b.Izz_kg_m2;
  // Added mass (signs: M_A = −[derivatives]).
  at(0, 0) -= h.X_udot;
  at(1, 1) -= h.Y_vdot;
  at(2, 2) -= h.Z_wdot;
  at(3, 3) -= h.K_pdot;
  at(4, 4) -= h.M_qdot;
  at(5, 5) -= h.N_rdot;
  at(1, 5) -= h.Y_rdot;
  at(5, 1) -= h.N_vdot;
  at(2, 4) -= h.Z_qdot;
  at(4, 2) -= h.M_wdot;
  return M;
}

struct Trig {
  double cphi, sphi, cth, sth, cpsi, spsi;
};
Trig trig_of(double phi, double theta, double psi) {
  const SinCos p = trig::sincos_of(phi), t = trig::sincos_of(theta), y = trig::sincos_of(psi);
  return {p.cos, p.sin, t.cos, t.sin, y.cos, y.sin};
}

Vector3 rotate_body_to_ned(const Trig& t, const Vector3& v) {
  // R = R_z(ψ) R_y(θ) R_x(φ) (Fossen 2011, eq. 2.18).
  return {t.cpsi * t.cth * v.x + (t.cpsi * t.sth * t.sphi - t.spsi * t.cphi) * v.y +
              (t.spsi * t.sphi + t.cpsi * t.cphi * t.sth) * v.z,
          t.spsi * t.cth * v.x + (t.cpsi * t.cphi + t.sphi * t.sth * t.spsi) * v.y +
              (t.sth * t.spsi * t.cphi - t.cpsi * t.sphi) * v.z,
          -t.sth * v.x + t.cth * t.sphi * v.y + t.cth * t.cphi * v.z};
}

Vector3 rotate_ned_to_body(const Trig& t, const Vector3& v) {
  return {t.cpsi * t.cth * v.x + t.spsi * t.cth * v.y - t.sth * v.z,
          (t.cpsi * t.sth * t.sphi - t.spsi * t.cphi) * v.x +
              (t.cpsi * t.cphi + t.sphi * t.sth * t.spsi) * v.y + t.cth * t.sphi * v.z,
          (t.spsi * t.sphi + t.cpsi * t.cphi * t.sth) * v.x +
              (t.sth * t.spsi * t.cphi - t.cpsi * t.sphi) * v.y + t.cth * t.cphi * v.z};
}

}  // namespace

std::span<const Parameter<SixDofBody>> SixDofBody::parameters() { return kBody; }
std::span<const Parameter<SixDofHydro>> SixDofHydro::parameters() { return kHydro; }
std::span<const Parameter<SixDofFins>> SixDofFins::parameters() { return kFins; }
std::span<const Parameter<SixDofPropulsion>> SixDofPropulsion::parameters() { return kPropulsion; }

std::optional<ParameterError> SixDofVehicle::validate() const {
  if (auto e = with_key_prefix(body.validate(), "body.")) return e;
  if (auto e = with_key_prefix(hydro.validate(), "hydro.")) return e;
  if (auto e = with_key_prefix(fins.validate(), "fins.")) return e;
  if (auto e = with_key_prefix(propulsion.validate(), "propulsion.")) return e;
  if (auto e = with_key_prefix(servo.validate(), "servo.")) return e;
  if (auto e = check_mass_matrix_diagonal(body, hydro)) return e;
  // The kinetic energy ½ νᵀ M ν must be positive for every motion: M symmetric positive
  // definite. Prestero's added-mass cross terms are symmetric (Y_rdot = N_vdot, Z_qdot = M_wdot).
  const std::array<double, 36> M = assemble_mass_matrix(*this);
  Eigen::Matrix<double, 6, 6> matrix;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) matrix(i, j) = M[i * 6 + j];
  }
  const double scale = matrix.cwiseAbs().maxCoeff();
  if ((matrix - matrix.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    return ParameterError{"hydro.N_vdot",
                          "the mass matrix must be symmetric: hydro.Y_rdot (" +
                              number_text(hydro.Y_rdot) + ") must equal hydro.N_vdot (" +
                              number_text(hydro.N_vdot) + ") and hydro.Z_qdot (" +
                              number_text(hydro.Z_qdot) + ") must equal hydro.M_wdot (" +
                              number_text(hydro.M_wdot) + ")"};
  }
  if (matrix.llt().info() != Eigen::Success) {
    // Blame the CG offset if the matrix is positive definite without it.
    SixDofVehicle centred = *this;
    centred.body.x_g_m = centred.body.y_g_m = centred.body.z_g_m = 0;
    const std::array<double, 36> C = assemble_mass_matrix(centred);
    Eigen::Matrix<double, 6, 6> without_offset;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) without_offset(i, j) = C[i * 6 + j];
    }
    if (without_offset.llt().info() == Eigen::Success) {
      return ParameterError{"body.z_g_m",
                            "the mass matrix M = M_RB + M_A is not positive definite: the centre "
                            "of gravity (body.x_g_m, body.y_g_m, body.z_g_m) is too far from the "
                            "origin for the masses and inertias"};
    }
    return ParameterError{"hydro.Y_rdot",
                          "the mass matrix M = M_RB + M_A is not positive definite: the "
                          "added-mass couplings (hydro.Y_rdot = hydro.N_vdot, hydro.Z_qdot = "
                          "hydro.M_wdot) are too large for the diagonal masses and inertias"};
  }
  return std::nullopt;
}

SixDofRigidBody::SixDofRigidBody(SixDofVehicle vehicle) : vehicle_(std::move(vehicle)) {
  throw_if_invalid(vehicle_.validate());
  mass_matrix_ = assemble_mass_matrix(vehicle_);
  std::array<bool, 6> active{true, true, true, true, true, true};
  if (vehicle_.roll_locked) active[kRoll] = false;
  inverse_mass_matrix_ = block_inverse(mass_matrix_, active);
}

BodyWrench SixDofRigidBody::wrench(const SixDofState& s, const FinAngles& fins) const {
  return wrench(s, fins, vehicle_.propulsion.thrust_N);
}

BodyWrench SixDofRigidBody::wrench(const SixDofState& s, const FinAngles& fins,
                                   double thrust_N) const {
  const SixDofBody& b = vehicle_.body;
  const SixDofHydro& h = vehicle_.hydro;
  const SixDofFins& f = vehicle_.fins;
  const double m = b.mass_kg;
  const double u = s[k6U], v = s[k6V], w = s[k6W];
  const double p = vehicle_.roll_locked ? 0.0 : s[k6P];
  const double q = s[k6Q], r = s[k6R];
  const double phi = vehicle_.roll_locked ? 0.0 : s[k6Phi];
  const SinCos phi_trig = trig::sincos_of(phi), theta_trig = trig::sincos_of(s[k6Theta]);
  const double cphi = phi_trig.cos, sphi = phi_trig.sin;
  const double cth = theta_trig.cos, sth = theta_trig.sin;

  // Rigid-body Coriolis and centripetal terms, on the right-hand side (Fossen 2011, eq. 3.55):
  // force −m [ν₂ × ν₁ + ν₂ × (ν₂ × r_g)], moment −ν₂ × (I_o ν₂) − m r_g × (ν₂ × ν₁).
  const double xg = b.x_g_m, yg = b.y_g_m, zg = b.z_g_m;
  const double wv_x = q * w - r * v, wv_y = r * u - p * w, wv_z = p * v - q * u;  // ν₂ × ν₁
  const double wg_x = q * zg - r * yg, wg_y = r * xg - p * zg, wg_z = p * yg - q * xg;
  const double wwg_x = q * wg_z - r * wg_y, wwg_y = r * wg_x - p * wg_z,
               wwg_z = p * wg_y - q * wg_x;  // ν₂ × (ν₂ × r_g)
  const double Ixx = b.Ixx_kg_m2, Iyy = b.Iyy_kg_m2, Izz = b.Izz_kg_m2;
  const double rigid_X = -m * (wv_x + wwg_x);
  const double rigid_Y = -m * (wv_y + wwg_y);
  const double rigid_Z = -m * (wv_z + wwg_z);
  const double rigid_K = -(q * Izz * r - r * Iyy * q) - m * (yg * wv_z - zg * wv_y);
  const double rigid_M = -(r * Ixx * p - p * Izz * r) - m * (zg * wv_x - xg * wv_z);
  const double rigid_N = -(p * Iyy * q - q * Ixx * p) - m * (xg * wv_y - yg * wv_x);

  // Restoring forces −g(η) (Fossen 2011, eq. 4.6).
  const double W = b.weight_N, B = b.buoyancy_N;
  const double net = W - B;
  const double gx = b.x_g_m * W - b.x_b_m * B, gy = b.y_g_m * W - b.y_b_m * B,
               gz = b.z_g_m * W - b.z_b_m * B;
  const double restoring_X = -net * sth;
  const double restoring_Y = net * cth * sphi;
  const double restoring_Z = net * cth * cphi;
  const double restoring_K = gy * cth * cphi - gz * cth * sphi;
  const double restoring_M = -gz * sth - gx * cth * cphi;
  const double restoring_N = gx * cth * sphi + gy * sth;

  const double water_speed = std::sqrt(u * u + v * v + w * w);
  const double uu = f.lift_speed == FinLiftSpeed::surge ? u * u : water_speed * water_speed;
  BodyWrench tau;
  tau[0] = h.X_uu * u * std::abs(u) + h.X_wq * w * q + h.X_qq * q * q + h.X_vr * v * r +
           h.X_rr * r * r + thrust_N + rigid_X + restoring_X;
  tau[1] = h.Y_vv * v * std::abs(v) + h.Y_rr * r * std::abs(r) + h.Y_uv * u * v + h.Y_wp * w * p +
           h.Y_ur * u * r + h.Y_pq * p * q + f.Y_uudr * uu * fins.rudder_rad + rigid_Y +
           restoring_Y;
  tau[2] = h.Z_ww * w * std::abs(w) + h.Z_qq * q * std::abs(q) + h.Z_uw * u * w + h.Z_uq * u * q +
           h.Z_vp * v * p + h.Z_rp * r * p + f.Z_uuds * uu * fins.stern_rad + rigid_Z + restoring_Z;
  tau[3] = h.K_pp * p * std::abs(p) + vehicle_.propulsion.roll_torque_Nm + rigid_K + restoring_K;
  tau[4] = h.M_ww * w * std::abs(w) + h.M_qq * q * std::abs(q) + h.M_rp * r * p + h.M_uq * u * q +
           h.M_uw * u * w + h.M_vp * v * p + f.M_uuds * uu * fins.stern_rad + rigid_M + restoring_M;
  tau[5] = h.N_vv * v * std::abs(v) + h.N_rr * r * std::abs(r) + h.N_uv * u * v + h.N_pq * p * q +
           h.N_wp * w * p + h.N_ur * u * r + f.N_uudr * uu * fins.rudder_rad + rigid_N +
           restoring_N;
  return tau;
}

SixDofState SixDofRigidBody::derivative(const SixDofState& s, const FinAngles& fins,
                                        const Vector3& current_I) const {
  return derivative(s, fins, current_I, vehicle_.propulsion.thrust_N);
}

SixDofState SixDofRigidBody::derivative(const SixDofState& s, const FinAngles& fins,
                                        const Vector3& current_I, double thrust_N) const {
  const bool locked = vehicle_.roll_locked;
  const double phi = locked ? 0.0 : s[k6Phi];
  const double p = locked ? 0.0 : s[k6P];
  const double q = s[k6Q], r = s[k6R];
  const Trig t = trig_of(phi, s[k6Theta], s[k6Psi]);

  SixDofState d{};
  const Vector3 velocity_I = rotate_body_to_ned(t, {s[k6U], s[k6V], s[k6W]});
  d[k6X] = velocity_I.x + current_I.x;
  d[k6Y] = velocity_I.y + current_I.y;
  d[k6Z] = velocity_I.z + current_I.z;
  // Euler angle rates (Fossen 2011, eq. 2.29); with roll locked θ̇ = q, ψ̇ = r / cos θ.
  d[k6Phi] = locked ? 0.0 : p + (q * t.sphi + r * t.cphi) * t.sth / t.cth;
  d[k6Theta] = q * t.cphi - r * t.sphi;
  d[k6Psi] = (q * t.sphi + r * t.cphi) / t.cth;

  const BodyWrench tau = wrench(s, fins, thrust_N);
  for (int i = 0; i < 6; ++i) {
    double acceleration = 0;
    for (int j = 0; j < 6; ++j) acceleration += inverse_mass_matrix_[i * 6 + j] * tau[j];
    d[k6U + i] = acceleration;
  }
  if (locked) d[k6P] = 0.0;
  return d;
}

double SixDofRigidBody::kinetic_energy(const SixDofState& s) const {
  double energy = 0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) energy += s[k6U + i] * mass_matrix_[i * 6 + j] * s[k6U + j];
  }
  return 0.5 * energy;
}

Vector3 SixDofRigidBody::absolute_body_velocity(const SixDofState& s,
                                                const Vector3& current_I) const {
  const Vector3 c_B = ned_to_body(s[k6Phi], s[k6Theta], s[k6Psi], current_I);
  return {s[k6U] + c_B.x, s[k6V] + c_B.y, s[k6W] + c_B.z};
}

namespace {
/// Calls `visit(prefix, object)` for each parameter table of the vehicle, in file order.
template <class Vehicle6, class Visit>
void for_each_table(Vehicle6& v, Visit&& visit) {
  visit("body.", v.body);
  visit("hydro.", v.hydro);
  visit("fins.", v.fins);
  visit("propulsion.", v.propulsion);
  visit("servo.", v.servo);
}
}  // namespace

std::vector<std::string> six_dof_parameter_names() {
  std::vector<std::string> names;
  SixDofVehicle v;
  for_each_table(v, [&](std::string_view prefix, auto& table) {
    for (const auto& p : std::remove_reference_t<decltype(table)>::parameters()) {
      names.push_back(std::string(prefix) + std::string(p.name));
    }
  });
  return names;
}

void set_six_dof_parameter(SixDofVehicle& vehicle, std::string_view key, double value) {
  bool found = false;
  for_each_table(vehicle, [&](std::string_view prefix, auto& table) {
    if (found || key.substr(0, prefix.size()) != prefix) return;
    using Table = std::remove_reference_t<decltype(table)>;
    if (find_parameter<Table>(key.substr(prefix.size())) == nullptr) return;
    set_parameter(table, key.substr(prefix.size()), value);
    found = true;
  });
  if (!found) {
    throw InvalidParameterError(
        {std::string(key), "unknown parameter; " + suggestion(key, six_dof_parameter_names())});
  }
}

double get_six_dof_parameter(const SixDofVehicle& vehicle, std::string_view key) {
  double value = 0;
  bool found = false;
  for_each_table(vehicle, [&](std::string_view prefix, const auto& table) {
    if (found || key.substr(0, prefix.size()) != prefix) return;
    using Table = std::remove_cvref_t<decltype(table)>;
    if (find_parameter<Table>(key.substr(prefix.size())) == nullptr) return;
    value = get_parameter(table, key.substr(prefix.size()));
    found = true;
  });
  if (!found) {
    throw InvalidParameterError(
        {std::string(key), "unknown parameter; " + suggestion(key, six_dof_parameter_names())});
  }
  return value;
}

SixDofVehicle roll_locked_sprite200(const Vehicle& sprite) {
  SixDofVehicle v;
  v.name = sprite.name + " (as a roll-locked 6-DOF vehicle)";
  v.source_file = sprite.source_file;
  v.body.mass_kg = sprite.body.mass_kg;
  v.body.length_m = sprite.body.length_m;
  v.body.buoyancy_N = sprite.body.buoyancy_N;
  // The 5-DOF plant adds the net buoyancy only where the vehicle asks (docs/model.md, A2).
  v.body.weight_N =
      sprite.model.include_net_buoyancy ? sprite.body.weight_N : sprite.body.buoyancy_N;
  v.body.Ixx_kg_m2 = sprite.body.Ixx_kg_m2;
  v.body.Iyy_kg_m2 = sprite.body.Iyy_kg_m2;
  v.body.Izz_kg_m2 = sprite.body.Izz_kg_m2;
  // Origin at the CG; the CB z_B above it gives −z_B B sin θ (the physical sign, A1), below it
  // the printed +z_B B sin θ.
  v.body.z_b_m = sprite.model.pitch_restoring_sign == PitchRestoringSign::physical
                     ? -sprite.body.z_B_m
                     : sprite.body.z_B_m;
  const HydroCoefficients& h = sprite.hydro;
  SixDofHydro& x = v.hydro;
  x.X_udot = h.X_udot, x.Y_vdot = h.Y_vdot, x.Z_wdot = h.Z_wdot;
  x.M_qdot = h.M_qdot, x.N_rdot = h.N_rdot;
  x.X_uu = h.X_uu, x.X_wq = h.X_wq, x.X_qq = h.X_qq, x.X_vr = h.X_vr, x.X_rr = h.X_rr;
  x.Y_vv = h.Y_vv, x.Y_rr = h.Y_rr, x.Y_uv = h.Y_uv, x.Y_ur = h.Y_ur;
  x.Z_ww = h.Z_ww, x.Z_qq = h.Z_qq, x.Z_uw = h.Z_uw, x.Z_uq = h.Z_uq;
  x.M_ww = h.M_ww, x.M_qq = h.M_qq, x.M_uq = h.M_uq, x.M_uw = h.M_uw;
  x.N_vv = h.N_vv, x.N_rr = h.N_rr, x.N_uv = h.N_uv, x.N_ur = h.N_ur;
  const double rho = sprite.body.water_density_kg_m3;
  v.fins.N_uudr = sprite.rudder.moment_coefficient(rho);
  v.fins.M_uuds = sprite.elevator.moment_coefficient(rho);
  v.fins.lift_speed = FinLiftSpeed::water_speed;
  v.servo = sprite.servo;
  v.roll_locked = true;
  return v;
}

void check_six_dof_state(const SixDofState& s, double t_s) {
  static constexpr std::array<const char*, k6StateSize> kNames{
      "x", "y", "z", "phi", "theta", "psi", "u_r", "v_r", "w_r", "p", "q", "r"};
  for (int i = 0; i < k6StateSize; ++i) {
    if (!std::isfinite(s[i])) throw SimulationError(t_s, kNames[i], "became non-finite");
  }
  constexpr double kMaxPitch_deg = 85;
  if (std::abs(s[k6Theta]) >= deg_to_rad(kMaxPitch_deg)) {
    throw SimulationError(t_s, "theta",
                          "pitch reached " + number_text(rad_to_deg(s[k6Theta])) +
                              "°; the Euler-angle kinematics are singular at ±90°");
  }
}

Vector3 body_to_ned(double phi_rad, double theta_rad, double psi_rad, const Vector3& v_B) {
  return rotate_body_to_ned(trig_of(phi_rad, theta_rad, psi_rad), v_B);
}

Vector3 ned_to_body(double phi_rad, double theta_rad, double psi_rad, const Vector3& v_I) {
  return rotate_ned_to_body(trig_of(phi_rad, theta_rad, psi_rad), v_I);
}

}  // namespace auvsim
