#include "auvsim/io/vehicle_file.hpp"

#include "auvsim/core/error.hpp"
#include "parameter_reader.hpp"
#include "toml_reader.hpp"

namespace auvsim {

namespace {
using detail::line_of_path;
using detail::read_parameters;
using detail::TableReader;

Vehicle read_vehicle(TableReader& top, const toml::table& root, const std::string& path) {
  Vehicle v;
  v.source_file = path;
  v.name = top.string("name");
  top.string_or("description", "");
  top.choice("kind", {"vehicle"}, "vehicle");
  if (top.has("dynamics")) {
    top.fail("dynamics",
             "this is a 6-DOF vehicle file; scenarios run the 5-DOF Sprite 200 model, whose "
             "files have no 'dynamics' key (6-DOF vehicles run with `auvsim manoeuvre`, "
             "docs/remus100.md)");
  }

  TableReader body = top.table("body");
  read_parameters(body, v.body, parameter_names<RigidBody>());
  TableReader hydro = top.table("hydro");
  read_parameters(hydro, v.hydro, parameter_names<HydroCoefficients>());
  TableReader fins = top.table("fins");
  for (auto [fin, key] : {std::pair{&v.rudder, "rudder"}, {&v.elevator, "elevator"}}) {
    TableReader table = fins.table(key);
    read_parameters(table, *fin, parameter_names<FinParams>());
  }
  fins.finish();
  TableReader servo = top.table("servo");
  // The fin limits of their own and the rate limit are optional (the paper's servo has none).
  read_parameters(servo, v.servo, {"gain", "time_constant_s", "max_angle_deg"});
  TableReader thruster = top.table("thruster");
  read_parameters(thruster, v.thruster, {"thrust_coefficient_N_per_rpm2"});

  if (auto model = top.optional_table("model")) {
    const std::string sign =
        model->choice("pitch_restoring_sign", {"physical", "paper_literal"}, "physical");
    v.model.pitch_restoring_sign =
        sign == "physical" ? PitchRestoringSign::physical : PitchRestoringSign::paper_literal;
    v.model.include_net_buoyancy = model->boolean_or("include_net_buoyancy", false);
    model->finish();
  }
  top.finish();
  if (auto error = v.validate()) {
    const int line = line_of_path(root, error->key);
    throw InputError(path, line, error->key, error->message);
  }
  return v;
}

}  // namespace

Vehicle load_vehicle(const std::string& path) {
  const toml::table root = detail::parse_toml_file(path);
  detail::TableReader top(root, path, "");
  return read_vehicle(top, root, path);
}

Vehicle load_vehicle_from_text(std::string_view text, const std::string& path) {
  const toml::table root = detail::parse_toml_text(text, path);
  detail::TableReader top(root, path, "");
  return read_vehicle(top, root, path);
}

}  // namespace auvsim
