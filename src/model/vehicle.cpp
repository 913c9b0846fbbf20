#include "auvsim/model/vehicle.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "body_parameters.hpp"

namespace auvsim {

namespace {
using R = Range;
template <auto Member>
constexpr auto coefficient(std::string_view name, std::string_view unit) {
  return real_parameter<Member>(name, unit, R::any(), "hydrodynamic derivative (Table 1)");
}
using H = HydroCoefficients;
constexpr std::array kHydro{
    coefficient<&H::X_udot>("X_udot", "kg"),
    coefficient<&H::X_uu>("X_uu", "kg/m"),
    coefficient<&H::X_wq>("X_wq", "kg/rad"),
    coefficient<&H::X_qq>("X_qq", "kg·m/rad²"),
    coefficient<&H::X_vr>("X_vr", "kg/rad"),
    coefficient<&H::X_rr>("X_rr", "kg·m/rad²"),
    coefficient<&H::Y_vdot>("Y_vdot", "kg"),
    coefficient<&H::Y_vv>("Y_vv", "kg/m"),
    coefficient<&H::Y_rr>("Y_rr", "kg·m/rad²"),
    coefficient<&H::Y_uv>("Y_uv", "kg/m"),
    coefficient<&H::Y_ur>("Y_ur", "kg/rad"),
    coefficient<&H::Z_wdot>("Z_wdot", "kg"),
    coefficient<&H::Z_ww>("Z_ww", "kg/m"),
    coefficient<&H::Z_qq>("Z_qq", "kg·m/rad²"),
    coefficient<&H::Z_uw>("Z_uw", "kg/m"),
    coefficient<&H::Z_uq>("Z_uq", "kg/rad"),
    coefficient<&H::M_qdot>("M_qdot", "kg·m²/rad"),
    coefficient<&H::M_qq>("M_qq", "kg·m²/rad²"),
    coefficient<&H::M_ww>("M_ww", "kg"),
    coefficient<&H::M_uw>("M_uw", "kg"),
    coefficient<&H::M_uq>("M_uq", "kg·m/rad"),
    coefficient<&H::N_rdot>("N_rdot", "kg·m²/rad"),
    coefficient<&H::N_rr>("N_rr", "kg·m²/rad²"),
    coefficient<&H::N_vv>("N_vv", "kg"),
    coefficient<&H::N_uv>("N_uv", "kg"),
    coefficient<&H::N_ur>("N_ur", "kg·m/rad"),
};

using B = RigidBody;
constexpr auto kBody = body_rows::joined(
    std::array{real_parameter<&B::water_density_kg_m3>("water_density_kg_m3", "kg/m³",
                                                       R::positive(), "ρ")},
    body_rows::shared<B>({"roll inertia", "pitch inertia", "yaw inertia"}),
    std::array{real_parameter<&B::z_B_m>(
        "z_B_m", "m", R::non_negative(),
        "centre of buoyancy above the centre of gravity (the sign of the restoring moment is "
        "model.pitch_restoring_sign)")});

using F = FinParams;
constexpr std::array kFin{
    real_parameter<&F::area_m2>("area_m2", "m²", R::positive(), "A, planform area of the pair"),
    real_parameter<&F::lift_slope_per_rad>("lift_slope_per_rad", "1/rad", R::positive(),
                                           "C_L, lift coefficient slope"),
    real_parameter<&F::arm_m>("arm_m", "m", R::positive(), "x, fin to centre of gravity"),
};

using S = ServoParams;
/// An angle in degrees for which NaN means "as max_angle_deg".
template <auto Member>
constexpr auto fin_limit(std::string_view name, std::string_view description) {
  auto p = real_parameter<Member>(name, "deg", R::open(0, 90), description, Conversion::degrees);
  p.nan_means_derived = true;
  return p;
}
constexpr std::array kServo{
    real_parameter<&S::gain>("gain", "-", R::positive(), "K, steady angle per command"),
    real_parameter<&S::time_constant_s>("time_constant_s", "s", R::positive(), "T"),
    real_parameter<&S::max_angle_rad>("max_angle_deg", "deg", R::open(0, 90), "δ_max of both fins",
                                      Conversion::degrees),
    fin_limit<&S::rudder_max_angle_rad>("rudder_max_angle_deg",
                                        "the rudder's own δ_max; absent: max_angle_deg"),
    fin_limit<&S::elevator_max_angle_rad>("elevator_max_angle_deg",
                                          "the elevator's own δ_max; absent: max_angle_deg"),
    real_parameter<&S::rate_limit_rad_per_s>("rate_limit_degps", "deg/s", R::non_negative(),
                                             "|δ̇| limit of both servos; 0 or absent: none "
                                             "(the paper's servo)",
                                             Conversion::degrees),
};

using T = ThrusterParams;
constexpr std::array kThruster{
    real_parameter<&T::thrust_coefficient_N_per_rpm2>("thrust_coefficient_N_per_rpm2", "N/rpm²",
                                                      R::positive(), "c_T in τ_x = c_T n|n|"),
    real_parameter<&T::max_rpm>("max_rpm", "rpm", R::positive(), "|n| ≤ max_rpm"),
};

}  // namespace

std::span<const Parameter<HydroCoefficients>> HydroCoefficients::parameters() { return kHydro; }
std::span<const Parameter<RigidBody>> RigidBody::parameters() { return kBody; }
std::span<const Parameter<FinParams>> FinParams::parameters() { return kFin; }
std::span<const Parameter<ServoParams>> ServoParams::parameters() { return kServo; }
std::span<const Parameter<ThrusterParams>> ThrusterParams::parameters() { return kThruster; }

std::optional<ParameterError> check_effective_inertias(
    std::initializer_list<EffectiveInertia> entries) {
  for (const EffectiveInertia& e : entries) {
    const double value = e.body - e.added;
    if (!(value > 0)) {
      return ParameterError{e.added_key, std::string(e.symbol) + " = " + number_text(e.body) +
                                             " − (" + number_text(e.added) +
                                             ") = " + number_text(value) + " " + e.unit +
                                             " must be > 0: " + e.added_key + " must be < " +
                                             e.body_key + " (added masses are normally ≤ 0)"};
    }
  }
  return std::nullopt;
}

void ServoParams::clamp_to_limits(double& rudder_rad, double& elevator_rad) const {
  const double rudder = rudder_limit_rad();
  const double elevator = elevator_limit_rad();
  rudder_rad = std::clamp(rudder_rad, -rudder, rudder);
  elevator_rad = std::clamp(elevator_rad, -elevator, elevator);
}

std::optional<ParameterError> Vehicle::validate() const {
  if (auto e = with_key_prefix(hydro.validate(), "hydro.")) return e;
  if (auto e = with_key_prefix(body.validate(), "body.")) return e;
  if (auto e = check_mass_matrix_diagonal(body, hydro)) return e;
  if (auto e = with_key_prefix(rudder.validate(), "fins.rudder.")) return e;
  if (auto e = with_key_prefix(elevator.validate(), "fins.elevator.")) return e;
  if (auto e = with_key_prefix(servo.validate(), "servo.")) return e;
  if (auto e = with_key_prefix(thruster.validate(), "thruster.")) return e;
  return std::nullopt;
}

double rpm_for_steady_speed(const Vehicle& vehicle, double speed_mps) {
  return speed_mps *
         std::sqrt(-vehicle.hydro.X_uu / vehicle.thruster.thrust_coefficient_N_per_rpm2);
}

}  // namespace auvsim
