// The arithmetic of the Sprite 200 derivative (eqs. 2, 3, 6, 7), written once for the scalar
// plant (model/sprite200.hpp) and for the lockstep lanes (model/sprite200_lanes.hpp): the same
// operations in the same order, so both give the same bits.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "auvsim/actuators/fins.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim {

/// The constants of the Sprite 200 derivative, taken from a Vehicle once: coefficients, the
/// effective masses and inertias, the fins' moment coefficients and the servo.
struct Sprite200Constants {
  HydroCoefficients hydro;
  double mass_kg = 0;
  double net_weight_N = 0;         ///< W − B where the model includes it, else 0 (ambiguity A2)
  double pitch_restoring_N_m = 0;  ///< the coefficient of sin θ (pitch_restoring_coefficient)
  double rudder_moment = 0;        ///< ½ ρ A C_L x of the vertical fins [N·m/(rad·(m/s)²)]
  double elevator_moment = 0;      ///< the same for the horizontal fins
  double surge_mass_kg = 0, sway_mass_kg = 0, heave_mass_kg = 0;
  double pitch_inertia_kg_m2 = 0, yaw_inertia_kg_m2 = 0;
  ServoParams servo;
  /// The fins' limits [rad] (servo.rudder_limit_rad(), elevator_limit_rad()), taken once: where
  /// the derivative chose between a fin's own limit and the common one at every call, GCC left
  /// the lanes' first RK4 stage unvectorised (model/sprite200_lanes.cpp).
  double rudder_limit_rad = 0, elevator_limit_rad = 0;

  explicit Sprite200Constants(const Vehicle& vehicle);
  /// Whether two plants are the same to the bit (so that lanes may share their constants).
  bool same_bits(const Sprite200Constants& other) const {
    return std::memcmp(this, &other, sizeof(Sprite200Constants)) == 0;
  }
};
static_assert(std::is_trivially_copyable_v<Sprite200Constants> &&
                  sizeof(Sprite200Constants) % sizeof(double) == 0,
              "same_bits compares the constants as bytes: doubles only, no padding");

/// The derivative d = f(x) of one plant. x and d hold the 12 variables of PlantState in its
/// order, `Stride` doubles apart (1 for a PlantState, the lane count for lanes); the inputs,
/// the current in {I} and the attitude's sines and cosines are given.
template <std::size_t Stride>
inline void sprite200_derivative(const Sprite200Constants& c, const double* x,
                                 double rudder_command_rad, double elevator_command_rad,
                                 double thrust_N, double current_x, double current_y,
                                 double current_z, double sin_theta, double cos_theta,
                                 double sin_psi, double cos_psi, double* d) {
  // Indices as StateIndex (model/sprite200.hpp), which includes this header's users.
  enum : std::size_t { X, Y, Z, Theta, Psi, Ur, Vr, Wr, Q, R, Rudder, Elevator };
  const auto at = [&](std::size_t i) { return x[i * Stride]; };
  const auto set = [&](std::size_t i, double value) { d[i * Stride] = value; };
  const HydroCoefficients& h = c.hydro;
  const double m = c.mass_kg;
  const double u = at(Ur), v = at(Vr), w = at(Wr), q = at(Q), r = at(R);
  const double ct = cos_theta, st = sin_theta, cp = cos_psi, sp = sin_psi;

  // Kinematics (eq. 6): inertial velocity = R ν_r + current.
  set(X, u * cp * ct - v * sp + w * cp * st + current_x);
  set(Y, u * sp * ct + v * cp + w * sp * st + current_y);
  set(Z, -u * st + w * ct + current_z);
  set(Theta, q);
  set(Psi, r / ct);

  // Fin moments (eq. 2) at the speed through the water.
  const double speed = std::sqrt(u * u + v * v + w * w);
  const double tau_r = c.rudder_moment * speed * speed * at(Rudder);
  const double tau_q = c.elevator_moment * speed * speed * at(Elevator);
  const double net_weight = c.net_weight_N;

  // Dynamics (eq. 7) in the relative velocity.
  const double surge = h.X_uu * u * std::abs(u) + h.X_wq * w * q + h.X_vr * v * r + h.X_qq * q * q +
                       h.X_rr * r * r + m * (v * r - w * q) + thrust_N - net_weight * st;
  const double sway = h.Y_rr * r * std::abs(r) + h.Y_vv * v * std::abs(v) + h.Y_uv * u * v +
                      h.Y_ur * u * r - m * u * r;
  const double heave = h.Z_uq * u * q + h.Z_ww * w * std::abs(w) + h.Z_qq * q * std::abs(q) +
                       h.Z_uw * u * w + m * u * q + net_weight * ct;
  const double yaw =
      h.N_vv * v * std::abs(v) + h.N_uv * u * v + h.N_ur * u * r + h.N_rr * r * std::abs(r) + tau_r;
  const double pitch = h.M_uw * u * w + h.M_qq * q * std::abs(q) + h.M_ww * w * std::abs(w) +
                       h.M_uq * u * q + c.pitch_restoring_N_m * st + tau_q;

  set(Ur, surge / c.surge_mass_kg);
  set(Vr, sway / c.sway_mass_kg);
  set(Wr, heave / c.heave_mass_kg);
  set(Q, pitch / c.pitch_inertia_kg_m2);
  set(R, yaw / c.yaw_inertia_kg_m2);

  // Fin servos (eq. 3).
  set(Rudder, servo_rate(c.servo, c.rudder_limit_rad, rudder_command_rad, at(Rudder)));
  set(Elevator, servo_rate(c.servo, c.elevator_limit_rad, elevator_command_rad, at(Elevator)));
}

}  // namespace auvsim
