#include "auvsim/io/six_dof_vehicle_file.hpp"

#include "auvsim/core/error.hpp"
#include "parameter_reader.hpp"
#include "toml_reader.hpp"

namespace auvsim {

namespace {
using detail::line_of_path;
using detail::read_parameters;
using detail::TableReader;

SixDofVehicle read_six_dof_vehicle(TableReader& top, const toml::table& root,
                                   const std::string& path) {
  SixDofVehicle v;
  v.source_file = path;
  v.name = top.string("name");
  top.string_or("description", "");
  top.choice("kind", {"vehicle"}, "vehicle");
  top.choice("dynamics", {std::string(kSixDofDynamics)}, "");

  TableReader body = top.table("body");
  read_parameters(
      body, v.body,
      {"mass_kg", "length_m", "weight_N", "buoyancy_N", "Ixx_kg_m2", "Iyy_kg_m2", "Izz_kg_m2"});
  TableReader hydro = top.table("hydro");
  read_parameters(hydro, v.hydro);
  TableReader fins = top.table("fins");
  read_parameters(fins, v.fins, {"Y_uudr", "N_uudr", "Z_uuds", "M_uuds"});
  TableReader propulsion = top.table("propulsion");
  read_parameters(propulsion, v.propulsion, {"thrust_N"});
  if (auto servo = top.optional_table("servo")) read_parameters(*servo, v.servo);
  if (auto model = top.optional_table("model")) {
    v.roll_locked = model->boolean_or("roll_locked", false);
    model->finish();
  }
  top.finish();
  if (auto error = v.validate()) {
    throw InputError(path, line_of_path(root, error->key), error->key, error->message);
  }
  return v;
}

SixDofVehicle read_root(const toml::table& root, const std::string& path) {
  TableReader top(root, path, "");
  if (!top.has("dynamics")) {
    top.fail("dynamics", "missing: a 6-DOF vehicle file says dynamics = \"" +
                             std::string(kSixDofDynamics) +
                             "\" (a file without it is a Sprite 200 5-DOF vehicle)");
  }
  return read_six_dof_vehicle(top, root, path);
}

}  // namespace

bool is_six_dof_vehicle_file(const std::string& path) {
  return detail::parse_toml_file(path).contains("dynamics");
}

SixDofVehicle load_six_dof_vehicle(const std::string& path) {
  return read_root(detail::parse_toml_file(path), path);
}

SixDofVehicle load_six_dof_vehicle_from_text(std::string_view text, const std::string& path) {
  return read_root(detail::parse_toml_text(text, path), path);
}

}  // namespace auvsim
