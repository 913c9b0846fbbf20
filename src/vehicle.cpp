#include "auvsim/vehicle.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "auvsim/error.hpp"
#include "auvsim/util.hpp"
#include "toml_reader.hpp"

namespace auvsim {

namespace {
void require(bool ok, const Vehicle& v, const std::string& key, const std::string& message) {
  if (!ok) throw InputError(v.source_file, 0, key, message);
}
}  // namespace

void validate_vehicle(const Vehicle& v) {
  const auto finite = [&](double value, const char* key) {
    require(std::isfinite(value), v, key, "must be a finite number");
  };
  const HydroCoefficients& h = v.hydro;
  for (auto [value, key] : {std::pair{h.X_udot, "hydro.X_udot"},
                            {h.X_uu, "hydro.X_uu"},
                            {h.X_wq, "hydro.X_wq"},
                            {h.X_qq, "hydro.X_qq"},
                            {h.X_vr, "hydro.X_vr"},
                            {h.X_rr, "hydro.X_rr"},
                            {h.Y_vdot, "hydro.Y_vdot"},
                            {h.Y_vv, "hydro.Y_vv"},
                            {h.Y_rr, "hydro.Y_rr"},
                            {h.Y_uv, "hydro.Y_uv"},
                            {h.Y_ur, "hydro.Y_ur"},
                            {h.Z_wdot, "hydro.Z_wdot"},
                            {h.Z_ww, "hydro.Z_ww"},
                            {h.Z_qq, "hydro.Z_qq"},
                            {h.Z_uw, "hydro.Z_uw"},
                            {h.Z_uq, "hydro.Z_uq"},
                            {h.M_qdot, "hydro.M_qdot"},
                            {h.M_qq, "hydro.M_qq"},
                            {h.M_ww, "hydro.M_ww"},
                            {h.M_uw, "hydro.M_uw"},
                            {h.M_uq, "hydro.M_uq"},
                            {h.N_rdot, "hydro.N_rdot"},
                            {h.N_rr, "hydro.N_rr"},
                            {h.N_vv, "hydro.N_vv"},
                            {h.N_uv, "hydro.N_uv"},
                            {h.N_ur, "hydro.N_ur"}}) {
    finite(value, key);
  }
  const auto positive = [&](double value, const char* key) {
    require(std::isfinite(value) && value > 0, v, key,
            "must be a finite number > 0, got " + detail::number_text(value));
  };
  positive(v.water_density_kg_m3, "body.water_density_kg_m3");
  positive(v.mass_kg, "body.mass_kg");
  positive(v.length_m, "body.length_m");
  positive(v.weight_N, "body.weight_N");
  positive(v.buoyancy_N, "body.buoyancy_N");
  positive(v.Ixx_kg_m2, "body.Ixx_kg_m2");
  positive(v.Iyy_kg_m2, "body.Iyy_kg_m2");
  positive(v.Izz_kg_m2, "body.Izz_kg_m2");
  require(std::isfinite(v.z_B_m) && v.z_B_m >= 0, v, "body.z_B_m",
          "must be a finite number ≥ 0 (the centre of buoyancy above the centre of gravity; the "
          "sign of the restoring moment is chosen by model.pitch_restoring_sign)");
  // Added masses are negative by convention (X_udot < 0 adds mass): m − X_udot > 0 fails
  // only for a sign error or a coefficient too large for the body.
  using detail::number_text;
  const auto effective = [&](double body, double added, const char* body_key, const char* key,
                             const char* symbol, const char* unit) {
    const double value = body - added;
    require(value > 0, v, key,
            std::string(symbol) + " = " + number_text(body) + " − (" + number_text(added) +
                ") = " + number_text(value) + " " + unit + " must be > 0: " + key + " must be < " +
                body_key + " (added masses are normally ≤ 0)");
  };
  effective(v.mass_kg, h.X_udot, "body.mass_kg", "hydro.X_udot", "m − X_udot", "kg");
  effective(v.mass_kg, h.Y_vdot, "body.mass_kg", "hydro.Y_vdot", "m − Y_vdot", "kg");
  effective(v.mass_kg, h.Z_wdot, "body.mass_kg", "hydro.Z_wdot", "m − Z_wdot", "kg");
  effective(v.Iyy_kg_m2, h.M_qdot, "body.Iyy_kg_m2", "hydro.M_qdot", "Iyy − M_qdot", "kg·m²");
  effective(v.Izz_kg_m2, h.N_rdot, "body.Izz_kg_m2", "hydro.N_rdot", "Izz − N_rdot", "kg·m²");
  for (auto [fin, name] : {std::pair{&v.rudder, "fins.rudder"}, {&v.elevator, "fins.elevator"}}) {
    positive(fin->area_m2, (std::string(name) + ".area_m2").c_str());
    positive(fin->lift_slope_per_rad, (std::string(name) + ".lift_slope_per_rad").c_str());
    positive(fin->arm_m, (std::string(name) + ".arm_m").c_str());
  }
  positive(v.servo.gain, "servo.gain");
  positive(v.servo.time_constant_s, "servo.time_constant_s");
  require(std::isfinite(v.servo.max_angle_rad) && v.servo.max_angle_rad > 0 &&
              v.servo.max_angle_rad < kPi / 2,
          v, "servo.max_angle_deg", "must be in (0, 90) degrees");
  require(std::isfinite(v.thruster.thrust_coefficient_N_per_rpm2) &&
              v.thruster.thrust_coefficient_N_per_rpm2 >= 0,
          v, "thruster.thrust_coefficient_N_per_rpm2", "must be a finite number ≥ 0");
  positive(v.thruster.max_rpm, "thruster.max_rpm");
}

Vehicle load_vehicle(const std::string& path) {
  const toml::table root = detail::parse_toml_file(path);
  detail::TableReader top(root, path, "");
  Vehicle v;
  v.source_file = path;
  v.name = top.string("name");
  top.string_or("description", "");

  detail::TableReader body = top.table("body");
  body.expect({"water_density_kg_m3", "mass_kg", "length_m", "weight_N", "buoyancy_N", "Ixx_kg_m2",
               "Iyy_kg_m2", "Izz_kg_m2", "z_B_m"});
  v.water_density_kg_m3 = body.positive("water_density_kg_m3");
  v.mass_kg = body.positive("mass_kg");
  v.length_m = body.positive("length_m");
  v.weight_N = body.positive("weight_N");
  v.buoyancy_N = body.positive("buoyancy_N");
  v.Ixx_kg_m2 = body.positive("Ixx_kg_m2");
  v.Iyy_kg_m2 = body.positive("Iyy_kg_m2");
  v.Izz_kg_m2 = body.positive("Izz_kg_m2");
  v.z_B_m = body.number("z_B_m");
  body.finish();

  detail::TableReader hydro = top.table("hydro");
  HydroCoefficients& h = v.hydro;
  const std::pair<double*, const char*> coefficients[] = {
      {&h.X_udot, "X_udot"}, {&h.X_uu, "X_uu"},     {&h.X_wq, "X_wq"},     {&h.X_qq, "X_qq"},
      {&h.X_vr, "X_vr"},     {&h.X_rr, "X_rr"},     {&h.Y_vdot, "Y_vdot"}, {&h.Y_vv, "Y_vv"},
      {&h.Y_rr, "Y_rr"},     {&h.Y_uv, "Y_uv"},     {&h.Y_ur, "Y_ur"},     {&h.Z_wdot, "Z_wdot"},
      {&h.Z_ww, "Z_ww"},     {&h.Z_qq, "Z_qq"},     {&h.Z_uw, "Z_uw"},     {&h.Z_uq, "Z_uq"},
      {&h.M_qdot, "M_qdot"}, {&h.M_qq, "M_qq"},     {&h.M_ww, "M_ww"},     {&h.M_uw, "M_uw"},
      {&h.M_uq, "M_uq"},     {&h.N_rdot, "N_rdot"}, {&h.N_rr, "N_rr"},     {&h.N_vv, "N_vv"},
      {&h.N_uv, "N_uv"},     {&h.N_ur, "N_ur"}};
  std::vector<std::string> hydro_keys;
  for (const auto& [field, key] : coefficients) hydro_keys.emplace_back(key);
  hydro.expect(std::move(hydro_keys));
  for (const auto& [field, key] : coefficients) *field = hydro.number(key);
  hydro.finish();

  detail::TableReader fins = top.table("fins");
  for (auto [fin, key] : {std::pair{&v.rudder, "rudder"}, {&v.elevator, "elevator"}}) {
    detail::TableReader table = fins.table(key);
    fin->area_m2 = table.positive("area_m2");
    fin->lift_slope_per_rad = table.positive("lift_slope_per_rad");
    fin->arm_m = table.positive("arm_m");
    table.finish();
  }
  fins.finish();

  detail::TableReader servo = top.table("servo");
  v.servo.gain = servo.positive("gain");
  v.servo.time_constant_s = servo.positive("time_constant_s");
  const double max_angle_deg = servo.positive("max_angle_deg");
  if (max_angle_deg >= 90) {
    servo.fail("max_angle_deg",
               "must be in (0, 90) degrees, got " + detail::number_text(max_angle_deg));
  }
  v.servo.max_angle_rad = deg_to_rad(max_angle_deg);
  servo.finish();

  detail::TableReader thruster = top.table("thruster");
  v.thruster.thrust_coefficient_N_per_rpm2 = thruster.positive("thrust_coefficient_N_per_rpm2");
  v.thruster.max_rpm = thruster.positive_or("max_rpm", 3000);
  thruster.finish();

  if (auto model = top.optional_table("model")) {
    const std::string sign =
        model->choice("pitch_restoring_sign", {"physical", "paper_literal"}, "physical");
    v.pitch_restoring_sign =
        sign == "physical" ? PitchRestoringSign::physical : PitchRestoringSign::paper_literal;
    v.include_net_buoyancy = model->boolean_or("include_net_buoyancy", false);
    model->finish();
  }
  top.finish();
  try {
    validate_vehicle(v);
  } catch (const InputError& error) {
    detail::rethrow_with_line(error, root);
  }
  return v;
}

double rpm_for_steady_speed(const Vehicle& vehicle, double speed_mps) {
  return speed_mps *
         std::sqrt(-vehicle.hydro.X_uu / vehicle.thruster.thrust_coefficient_N_per_rpm2);
}

}  // namespace auvsim
