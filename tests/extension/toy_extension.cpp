// A controller family and a guidance law that live in this file only, registered the way a
// user's own would be: one static registration each, no edit of the library. Linked into a
// copy of the command line (auvsim_toy_cli, tests/CMakeLists.txt), they must work through a
// scenario file, --set and a campaign variation (toy_extension_test.sh).
//
// Family "toy", heading only — a proportional-derivative law on the yaw model's inertia:
//   ψ_e = wrap(ψ − ψ_d);  τ_r = −I_r (k_p ψ_e + k_d (r − ψ̇_d))       [N·m]
// Law "toy_hold": hold a heading and a depth given as parameters, logging the heading error:
//   ψ_d = heading_deg (in rad), z_d = depth_m, rates zero;  log toy_heading_error_deg = ψ_e
#include <cmath>
#include <memory>
#include <numbers>

#include "auvsim/control/family_registry.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/guidance/guidance_registry.hpp"

namespace {

using namespace auvsim;

class ToyHeadingLaw final : public HeadingController {
 public:
  ToyHeadingLaw(const Vehicle& vehicle, double k_p, double k_d)
      : inertia_(vehicle.yaw_inertia()), k_p_(k_p), k_d_(k_d) {}
  void reset() override {}
  double update(const Measurement& m, const ReferenceSample& psi_ref, double) override {
    const double psi_e = wrap_angle(m.psi_rad - psi_ref.value);
    return -inertia_ * (k_p_ * psi_e + k_d_ * (m.r_radps - psi_ref.rate));
  }
  std::string_view name() const override { return "toy"; }

 private:
  double inertia_, k_p_, k_d_;
};

ControllerFamily toy_family() {
  ControllerFamily family;
  family.name = "toy";
  LawRegistration<HeadingController> heading;
  heading.title = "toy PD heading";
  heading.gains = number_block_kind({
      {"k_p", "1/s^2", "heading-error gain", Range::positive(), 1.0},
      {"k_d", "1/s", "yaw-rate-error gain", Range::positive(), 2.0},
  });
  heading.make = [kind = heading.gains](const Vehicle& vehicle, const std::any& gains) {
    return std::make_unique<ToyHeadingLaw>(vehicle, number_block_value(kind, gains, "k_p"),
                                           number_block_value(kind, gains, "k_d"));
  };
  family.heading = std::move(heading);
  return family;
}

class ToyHold final : public Guidance {
 public:
  ToyHold(double heading_rad, double depth_m) : heading_rad_(heading_rad), depth_m_(depth_m) {}
  void reset() override {}
  GuidanceOutput update(const Measurement& m, double) override {
    GuidanceOutput out;
    out.heading_tracked = out.heading_reported = {heading_rad_, 0, 0};
    out.depth_tracked = out.depth_reported = {depth_m_, 0, 0};
    out.log.values[0] = rad_to_deg(wrap_angle(m.psi_rad - heading_rad_));
    out.log.count = 1;
    return out;
  }
  std::span<const GuidanceLogField> log_fields() const override { return fields_; }
  std::string_view name() const override { return "toy_hold"; }

 private:
  double heading_rad_, depth_m_;
  std::array<GuidanceLogField, 1> fields_{
      GuidanceLogField{"toy_heading_error_deg", "deg", "ψ − ψ_d, wrapped"}};
};

GuidanceLaw toy_hold() {
  GuidanceLaw law;
  law.name = "toy_hold";
  law.description = "hold a heading and a depth given as parameters";
  law.parameters = number_block_kind({
      {"heading_deg", "deg", "the heading to hold", Range::closed(-180, 180), 0.0},
      {"depth_m", "m", "the depth to hold (NED)", Range::any(), 0.0},
  });
  law.make = [kind = law.parameters](const ReferenceGuidance&, const std::any& parameters) {
    return std::make_unique<ToyHold>(
        deg_to_rad(number_block_value(kind, parameters, "heading_deg")),
        number_block_value(kind, parameters, "depth_m"));
  };
  return law;
}

[[maybe_unused]] const bool registered =
    (register_controller_family(toy_family()), register_guidance_law(toy_hold()), true);

}  // namespace
