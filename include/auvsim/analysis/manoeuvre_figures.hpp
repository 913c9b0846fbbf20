// The figures the field uses to characterise a vehicle's manoeuvring (ITTC Recommended
// Procedures 7.5-04-02-01, "Full scale manoeuvring trials"; Prestero 2001, Ch. 6), computed from
// a sampled manoeuvre: turning circle, zig-zag (horizontal with ψ, vertical with θ), spiral.
// Pure functions of a trace; the runs themselves are in sim/manoeuvre.hpp.
//
// Frames and signs: positions in {I} (NED, x north, y east, z down), velocities in {B} (x
// forward, y starboard, z down), angles in rad, ψ continuous (not wrapped). The reference point
// is the body origin. Samples need not be equally spaced (a zig-zag's switch instants are
// samples of their own).
#pragma once

#include <span>
#include <vector>

namespace auvsim {

/// One sample of a manoeuvre.
struct ManoeuvreSample {
  double t_s = 0;
  double x_m = 0, y_m = 0, z_m = 0;                ///< {I}
  double phi_rad = 0, theta_rad = 0, psi_rad = 0;  ///< ZYX Euler angles; ψ continuous
  double u_mps = 0, v_mps = 0, w_mps = 0;          ///< {B}, over ground
  double p_radps = 0, q_radps = 0, r_radps = 0;    ///< {B}
  double rudder_rad = 0, stern_rad = 0;            ///< fin angles acting at t
  double heading_rate_radps = 0;    ///< Euler ψ̇ (differs from r when banked or pitched)
  double pitch_rate_radps = 0;      ///< Euler θ̇
  double horizontal_speed_mps = 0;  ///< |(ẋ, ẏ)| of the body origin
};
using ManoeuvreTrace = std::vector<ManoeuvreSample>;

/// Least-squares circle through points (algebraic fit, Kåsa 1976, refined by Gauss–Newton on
/// the geometric distance). NaN fields for fewer than 3 points or collinear points.
struct CircleFit {
  double centre_x_m = 0, centre_y_m = 0;
  double radius_m = 0;
  double rms_residual_m = 0;  ///< root mean square of (distance to centre − radius)
};
CircleFit fit_circle(std::span<const double> x_m, std::span<const double> y_m);

/// Turning circle figures (ITTC definitions). Steady values are means over
/// [steady_from_s, steady_to_s]. Signs as they come out of the run (a port turn has r < 0);
/// transfer and tactical diameter are positive toward the turn. NaN where a figure is not
/// reached (t180 in a run that turns less than 180°).
struct TurningCircleFigures {
  double rudder_rad = 0;        ///< the rudder angle held (first sample's)
  double steady_speed_mps = 0;  ///< mean √(u² + v² + w²)
  double steady_u_mps = 0, steady_v_mps = 0;
  double steady_yaw_rate_radps = 0;      ///< mean body r
  double steady_heading_rate_radps = 0;  ///< mean Euler ψ̇
  double steady_drift_angle_rad = 0;     ///< mean β = atan2(v, u)
  double steady_bank_angle_rad = 0;      ///< mean φ
  double steady_pitch_angle_rad = 0;     ///< mean θ
  double turning_radius_m = 0;           ///< mean U_h / |mean ψ̇|
  CircleFit circle;                      ///< of the track over the steady window
  double t90_s = 0, t180_s = 0;          ///< first |Δψ| = 90°, 180°, interpolated linearly
  double advance_m = 0;                  ///< along the initial heading at t90
  double transfer_m = 0;                 ///< across it at t90, positive toward the turn
  double tactical_diameter_m = 0;        ///< across it at t180, positive toward the turn
  double max_advance_m = 0;              ///< largest along-track displacement before t180
};
TurningCircleFigures turning_circle_figures(const ManoeuvreTrace& trace, double steady_from_s,
                                            double steady_to_s);

/// Which angle a zig-zag switches on.
enum class ZigZagPlane {
  horizontal,  ///< ψ − ψ(0), rudder
  vertical,    ///< θ, stern planes
};

/// Zig-zag figures. `switch_times_s` are the instants the fin was reversed (t1, t2, ...), each
/// a sample of the trace. Overshoot k is |angle at the extremum after switch k| − the switch
/// angle, the extremum refined by a parabola through the largest sample and its neighbours.
struct ZigZagFigures {
  double switch_angle_rad = 0;
  std::vector<double> switch_times_s;
  std::vector<double> overshoot_rad;     ///< one per switch whose extremum was reached
  std::vector<double> overshoot_time_s;  ///< the refined instant of each extremum
  double initial_turning_time_s = 0;     ///< t1: first time the angle reaches the switch angle
  double first_overshoot_rad = 0, second_overshoot_rad = 0;  ///< NaN if not reached
  double period_s = 0;            ///< t3 − t1, NaN with fewer than 3 switches
  double late_period_s = 0;       ///< t_n − t_{n−2} of the last full cycle
  double late_overshoot_rad = 0;  ///< mean of the last two overshoots
};
ZigZagFigures zigzag_figures(const ManoeuvreTrace& trace, std::span<const double> switch_times_s,
                             double switch_angle_rad, ZigZagPlane plane);

/// One hold of a spiral test: the rudder and the steady rates reached at its end.
struct SpiralPoint {
  double rudder_rad = 0;
  double yaw_rate_radps = 0;      ///< mean body r over the last part of the hold
  double heading_rate_radps = 0;  ///< mean Euler ψ̇ over the same part
};

}  // namespace auvsim
