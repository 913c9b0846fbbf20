// The 6-DOF rigid body (model/prestero6dof.hpp) with fin servos as a VehicleModel
// (model/vehicle_model.hpp), so that the Simulator, the Autopilot, the sinks and the metrics run
// it as they run the Sprite 200 plant. State: the 12 rigid-body states, then the rudder and
// stern-plane angles reached by the servos.
//
// The Autopilot reads its model terms from a `Vehicle` (the 5-DOF description its controllers
// were written for), given at construction: for the Sprite 200 as a roll-locked 6-DOF vehicle
// (roll_locked_sprite200) it is the Sprite 200 itself. The autopilot's fin angles follow the
// paper's sign convention (a positive angle gives a positive moment); a vehicle whose fin
// moment coefficient is negative (Prestero's N_uuδr, M_uuδs < 0) gets them with the sign
// reversed, so a positive command still turns to starboard and pitches the nose up.
#pragma once

#include <array>
#include <span>

#include "auvsim/model/prestero6dof.hpp"
#include "auvsim/model/sprite200.hpp"  // PlantInput
#include "auvsim/model/vehicle.hpp"
#include "auvsim/model/vehicle_model.hpp"

namespace auvsim {

inline constexpr int kSixDofRudder = k6StateSize;     ///< rudder angle δr [rad]
inline constexpr int kSixDofStern = k6StateSize + 1;  ///< stern-plane angle δs [rad]
inline constexpr int kSixDofModelStateSize = k6StateSize + 2;

/// The factor (±1) that takes a fin angle in the autopilot's convention (the paper's: a
/// positive angle gives a positive moment) to the vehicle's own, and back: −1 for a fin whose
/// moment coefficient is negative (Prestero's N_uuδr, M_uuδs).
struct AutopilotFinSigns {
  double rudder = 1;
  double stern = 1;
};
AutopilotFinSigns autopilot_fin_signs(const SixDofVehicle& vehicle);

class SixDofModel {
 public:
  using Params = Vehicle;
  using State = std::array<double, kSixDofModelStateSize>;
  using Input = PlantInput;  ///< fin commands in the autopilot's convention, thrust [N]

  static constexpr bool kHasRoll = true;  ///< φ and p are states (RunStart::roll)
  static constexpr double kMaxSpeedThroughWater_mps = 20;
  static constexpr double kMaxDepthMagnitude_m = 1e4;

  /// `autopilot_view`: the 5-DOF terms the Autopilot reads (its thruster gives the thrust for
  /// the commanded rpm, its servo the servo model). Throws InvalidParameterError for a vehicle
  /// that fails validation.
  SixDofModel(SixDofVehicle vehicle, Vehicle autopilot_view);

  static std::span<const StateVariable> state_layout();
  const Vehicle& params() const { return view_; }
  const SixDofRigidBody& body() const { return body_; }

  State initial_state(const InitialCondition& initial) const;
  Input input(const ActuatorCommand& command) const;
  State derivative(const State& state, const Input& input, const Vector3& current_I) const;
  void project(State& state) const;
  void check(const State& state, double t_s) const;
  Measurement measure(const State& state, const Vector3& current_I, double t_s) const;
  VehicleLog log(const State& state, const Measurement& truth) const;

 private:
  SixDofRigidBody body_;
  Vehicle view_;
  AutopilotFinSigns fin_signs_;  ///< autopilot convention → the body's fins
};

static_assert(VehicleModel<SixDofModel>);

/// The 5-DOF description of a 6-DOF vehicle that the Autopilot and its model-based controllers
/// read: mass and inertias with the diagonal added masses, the 5-DOF hydrodynamic terms, the
/// righting arm z_g − z_b as z_B, fins whose moment coefficient ½ρAC_L x is |N_uuδr| and
/// |M_uuδs| (written as a fin of C_L = 1, x = 1 m and the area that gives it), the vehicle's
/// servo, and a thruster c_T = X_T / rpm² that gives the vehicle's thrust at `propeller_rpm`.
/// What it leaves out (roll, the off-diagonal added masses, the fin forces, the u² rather than
/// V² fin law) is the model error the controllers meet on the 6-DOF plant. Throws
/// InvalidParameterError for a non-positive rpm or a CG above the CB.
Vehicle autopilot_view(const SixDofVehicle& vehicle, double propeller_rpm);

}  // namespace auvsim
