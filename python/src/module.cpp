// The Python module auvsim._auvsim: the library's scenarios, vehicles, simulator, autopilot,
// controllers and campaigns for Python (docs/python.md). The package auvsim
// (python/auvsim/__init__.py) wraps it in Pythonic result objects. No control law or model is
// written here: every value comes from the library, every parameter from its tables.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "auvsim/analysis/metrics.hpp"
#include "auvsim/campaign/campaign.hpp"
#include "auvsim/campaign/campaign_file.hpp"
#include "auvsim/campaign/report.hpp"
#include "auvsim/campaign/store.hpp"
#include "auvsim/control/autopilot.hpp"
#include "auvsim/control/common.hpp"
#include "auvsim/control/families.hpp"
#include "auvsim/control/family_registry.hpp"
#include "auvsim/core/error.hpp"
#include "auvsim/core/numeric.hpp"
#include "auvsim/core/text.hpp"
#include "auvsim/guidance/guidance_registry.hpp"
#include "auvsim/io/json.hpp"
#include "auvsim/io/scenario_file.hpp"
#include "auvsim/io/six_dof_vehicle_file.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "auvsim/model/six_dof_model.hpp"
#include "auvsim/sim/manoeuvre_report.hpp"
#include "auvsim/sim/plant.hpp"
#include "auvsim/sim/scenario_parameters.hpp"
#include "auvsim/sim/simulate.hpp"
#include "auvsim/sim/simulator.hpp"
#include "auvsim/sim/trace_recorder.hpp"
#include "bindings.hpp"

namespace auvsim::python {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Errors: auvsim.InputError (a ValueError with file, line, key), auvsim.SimulationError (a
// RuntimeError with time_s, variable, file), auvsim.StoreError (a RuntimeError).

PyObject* g_input_error = nullptr;
PyObject* g_simulation_error = nullptr;
PyObject* g_store_error = nullptr;

void raise_input_error(const std::string& message, const std::string& file, int line,
                       const std::string& key) {
  py::object type = py::reinterpret_borrow<py::object>(g_input_error);
  py::object error = type(message);
  error.attr("file") = file.empty() ? py::object(py::none()) : py::object(py::str(file));
  error.attr("line") = line > 0 ? py::object(py::int_(line)) : py::object(py::none());
  error.attr("key") = key.empty() ? py::object(py::none()) : py::object(py::str(key));
  PyErr_SetObject(g_input_error, error.ptr());
}

/// Sets auvsim.SimulationError from `e`, with `trace` (the columns logged before the failure,
/// or None) as an attribute.
void raise_simulation_error(const SimulationError& e, const py::object& trace) {
  py::object type = py::reinterpret_borrow<py::object>(g_simulation_error);
  py::object error = type(std::string(e.what()));
  error.attr("time_s") = e.time_s();
  error.attr("variable") = e.variable();
  error.attr("file") = e.file().empty() ? py::object(py::none()) : py::object(py::str(e.file()));
  error.attr("trace") = trace;
  PyErr_SetObject(g_simulation_error, error.ptr());
}

void translate_errors(std::exception_ptr pending) {
  try {
    if (pending) std::rethrow_exception(pending);
  } catch (const InputError& e) {
    raise_input_error(e.what(), e.file(), e.line(), e.key());
  } catch (const InvalidParameterError& e) {
    raise_input_error(e.what(), "", 0, e.error().key);
  } catch (const SimulationError& e) {
    raise_simulation_error(e, py::none());
  } catch (const campaign::StoreError& e) {
    PyErr_SetString(g_store_error, e.what());
  } catch (const OutputError& e) {
    PyErr_SetString(PyExc_OSError, e.what());
  }
}

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = "auvsim." + std::string(name);
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.attr(name) = py::handle(type);
  return type;
}

// ---------------------------------------------------------------------------------------------
// Dicts to TOML: a scenario built from a dict is written as TOML text and read by the same
// strict loader as a file, so it gets the same checks and messages.

void put_value(toml::table& table, const std::string& key, py::handle value, const std::string& at);

toml::array to_array(py::handle list, const std::string& at) {
  toml::array out;
  for (py::handle item : list) {
    toml::table holder;
    put_value(holder, "x", item, at);
    out.push_back(*holder.get("x"));
  }
  return out;
}

toml::table to_table(py::handle dict, const std::string& at) {
  toml::table out;
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(dict)) {
    if (!py::isinstance<py::str>(key)) {
      throw InputError("<dict>", 0, at, "keys must be strings, got " + std::string(py::repr(key)));
    }
    const std::string name = key.cast<std::string>();
    put_value(out, name, value, at.empty() ? name : at + "." + name);
  }
  return out;
}

void put_value(toml::table& table, const std::string& key, py::handle value,
               const std::string& at) {
  if (py::isinstance<py::bool_>(value)) {
    table.insert_or_assign(key, value.cast<bool>());
  } else if (py::isinstance<py::int_>(value)) {
    table.insert_or_assign(key, value.cast<std::int64_t>());
  } else if (py::isinstance<py::float_>(value)) {
    table.insert_or_assign(key, value.cast<double>());
  } else if (py::isinstance<py::str>(value)) {
    table.insert_or_assign(key, value.cast<std::string>());
  } else if (py::isinstance<py::dict>(value)) {
    table.insert_or_assign(key, to_table(value, at));
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    table.insert_or_assign(key, to_array(value, at));
  } else if (py::hasattr(value, "__fspath__")) {  // pathlib.Path
    table.insert_or_assign(key, py::str(value.attr("__fspath__")()).cast<std::string>());
  } else if (py::hasattr(value, "tolist")) {  // numpy arrays and scalars
    put_value(table, key, value.attr("tolist")(), at);
  } else {
    throw InputError("<dict>", 0, at,
                     "a value must be a number, string, bool, list or dict, got " +
                         std::string(py::repr(value)));
  }
}

std::string toml_text(py::handle dict) {
  if (!py::isinstance<py::dict>(dict)) {
    throw InputError("<dict>", 0, "", "expected a dict, got " + std::string(py::repr(dict)));
  }
  std::ostringstream out;
  out << to_table(dict, "");
  return out.str();
}

// ---------------------------------------------------------------------------------------------
// Scenario parameters by name (sim/scenario_parameters.hpp), with choices as names.

py::object scenario_value(const Scenario& s, const std::string& name) {
  const double value = get_scenario_parameter(s, name);  // throws for an unknown name
  const ScenarioParameter* p = find_scenario_parameter(name);
  if (name == "seed") return py::int_(s.seed);
  if (name == "vehicle.model.include_net_buoyancy") return py::bool_(value != 0);
  if (p->is_choice()) {
    const auto index = static_cast<std::size_t>(value);
    return index < p->choices.size() ? py::object(py::str(p->choices[index]))
                                     : py::object(py::none());
  }
  return py::float_(value);
}

void set_scenario_value(Scenario& s, const std::string& name, py::handle value) {
  const ScenarioParameter* p = find_scenario_parameter(name);
  if (p == nullptr) (void)get_scenario_parameter(s, name);  // throws with a suggestion
  // A key the scenario's choices leave unread means nothing (the file loader's rule): choose the
  // model or controller that reads it first.
  if (auto unused = unused_parameter(s, name)) throw InvalidParameterError(*unused);
  if (name == "seed") {  // a 64-bit integer: not through a double
    if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value)) {
      throw InvalidParameterError(
          {name, "must be an integer ≥ 0, got " + std::string(py::repr(value))});
    }
    try {
      s.seed = value.cast<std::uint64_t>();
    } catch (const py::cast_error&) {
      throw InvalidParameterError(
          {name, "must be an integer in [0, 2^64), got " + std::string(py::repr(value))});
    }
    return;
  }
  if (name == "vehicle.model.include_net_buoyancy") {
    if (!py::isinstance<py::bool_>(value)) {
      throw InvalidParameterError(
          {name, "must be True or False, got " + std::string(py::repr(value))});
    }
    set_scenario_parameter(s, name, value.cast<bool>() ? 1.0 : 0.0);
    return;
  }
  set_scenario_parameter(
      s, name, p->is_choice() ? choice_from(value, p->choices, name) : number_from(value, name));
}

// ---------------------------------------------------------------------------------------------
// Traces as columns of numpy arrays (SI units, angles in rad, {I} NED, velocities in {B}).

// Every column once: name, unit, description, value of a LogRecord r.
#define AUVSIM_TRACE_COLUMNS(X)                                                         \
  X(time_s, "s", "time", r.time_s)                                                      \
  X(x_m, "m", "north position {I}", r.vehicle.x_m)                                      \
  X(y_m, "m", "east position {I}", r.vehicle.y_m)                                       \
  X(z_m, "m", "depth {I}, positive down", r.vehicle.z_m)                                \
  X(phi_rad, "rad", "roll (0 in 5-DOF)", r.vehicle.phi_rad)                             \
  X(theta_rad, "rad", "pitch, nose up positive", r.vehicle.theta_rad)                   \
  X(psi_rad, "rad", "heading, continuous (not wrapped)", r.vehicle.psi_rad)             \
  X(u_mps, "m/s", "surge over ground {B}", r.vehicle.u_mps)                             \
  X(v_mps, "m/s", "sway over ground {B}", r.vehicle.v_mps)                              \
  X(w_mps, "m/s", "heave over ground {B}", r.vehicle.w_mps)                             \
  X(u_r_mps, "m/s", "surge through the water {B}", r.vehicle.u_r_mps)                   \
  X(v_r_mps, "m/s", "sway through the water {B}", r.vehicle.v_r_mps)                    \
  X(w_r_mps, "m/s", "heave through the water {B}", r.vehicle.w_r_mps)                   \
  X(p_radps, "rad/s", "roll rate", r.vehicle.p_radps)                                   \
  X(q_radps, "rad/s", "pitch rate", r.vehicle.q_radps)                                  \
  X(r_radps, "rad/s", "yaw rate", r.vehicle.r_radps)                                    \
  X(psi_ref_rad, "rad", "heading reference as scheduled", r.psi_reference_rad)          \
  X(z_ref_m, "m", "depth reference as scheduled", r.z_reference_m)                      \
  X(theta_ref_rad, "rad", "pitch reference of the depth law (NaN without one)",         \
    r.theta_reference_rad)                                                              \
  X(rudder_cmd_rad, "rad", "rudder command (saturated)", r.rudder_command_rad)          \
  X(rudder_rad, "rad", "rudder angle reached by the servo", r.vehicle.rudder_rad)       \
  X(elevator_cmd_rad, "rad", "elevator command (saturated)", r.elevator_command_rad)    \
  X(elevator_rad, "rad", "elevator angle reached by the servo", r.vehicle.elevator_rad) \
  X(thrust_N, "N", "propeller thrust", r.thrust_N)                                      \
  X(current_north_mps, "m/s", "current {I}, north", r.current_I.x)                      \
  X(current_east_mps, "m/s", "current {I}, east", r.current_I.y)                        \
  X(current_down_mps, "m/s", "current {I}, down", r.current_I.z)                        \
  X(current_speed_mps, "m/s", "current speed", r.current_speed_mps)

#define AUVSIM_COLUMN_COUNT(name, unit, description, value) +1
constexpr std::size_t kTraceColumns = 0 AUVSIM_TRACE_COLUMNS(AUVSIM_COLUMN_COUNT);
#undef AUVSIM_COLUMN_COUNT

struct TraceColumn {
  const char* name;
  const char* unit;
  const char* description;
};

const std::vector<TraceColumn>& trace_columns() {
#define AUVSIM_COLUMN_ENTRY(name, unit, description, value) {#name, unit, description},
  static const std::vector<TraceColumn> columns{AUVSIM_TRACE_COLUMNS(AUVSIM_COLUMN_ENTRY)};
#undef AUVSIM_COLUMN_ENTRY
  return columns;
}

/// The columns of one record, in trace_columns() order.
void record_values(const LogRecord& r, double* out) {
  std::size_t c = 0;
#define AUVSIM_COLUMN_VALUE(name, unit, description, value) out[c++] = (value);
  AUVSIM_TRACE_COLUMNS(AUVSIM_COLUMN_VALUE)
#undef AUVSIM_COLUMN_VALUE
}

/// The trace as columns: TraceRecorder's records (every `stride`-th tick and the last), turned
/// into numpy arrays in one pass when taken.
class ColumnTraceSink final : public TickSink {
 public:
  static constexpr std::size_t kColumns = kTraceColumns;
  ColumnTraceSink(std::size_t stride, std::size_t expected_ticks)
      : recorder_(stride, expected_ticks) {}
  void on_start(const RunStart& run) override {
    guidance_fields_.assign(run.guidance_fields.begin(), run.guidance_fields.end());
  }
  void on_tick(const LogRecord& record) override { recorder_.on_tick(record); }
  void on_finish() override { recorder_.on_finish(); }
  /// {name: array}, the guidance law's own columns after the loop's; the records are released
  /// afterwards.
  py::dict take() {
    const std::vector<LogRecord> records = recorder_.take();
    const auto rows = static_cast<py::ssize_t>(records.size());
    py::array_t<std::int64_t> ticks(rows);
    std::int64_t* tick = ticks.mutable_data();
    std::array<py::array_t<double>, kColumns> arrays;
    std::array<double*, kColumns> columns;
    for (std::size_t c = 0; c < kColumns; ++c) {
      arrays[c] = py::array_t<double>(rows);
      columns[c] = arrays[c].mutable_data();
    }
    {
      py::gil_scoped_release release;
      std::array<double, kColumns> values;
      for (py::ssize_t i = 0; i < rows; ++i) {
        const LogRecord& r = records[static_cast<std::size_t>(i)];
        tick[i] = static_cast<std::int64_t>(r.tick);
        record_values(r, values.data());
        for (std::size_t c = 0; c < kColumns; ++c) columns[c][i] = values[c];
      }
    }
    py::dict out;
    out["tick"] = ticks;
    for (std::size_t c = 0; c < kColumns; ++c) out[trace_columns()[c].name] = arrays[c];
    for (std::size_t g = 0; g < guidance_fields_.size(); ++g) {
      py::array_t<double> column(rows);
      double* values = column.mutable_data();
      for (py::ssize_t i = 0; i < rows; ++i) {
        values[i] = records[static_cast<std::size_t>(i)].guidance_log.values[g];
      }
      out[py::str(guidance_fields_[g].name)] = column;
    }
    return out;
  }

 private:
  TraceRecorder recorder_;
  std::vector<GuidanceLogField> guidance_fields_;
};

py::dict record_dict(const LogRecord& record, std::span<const GuidanceLogField> guidance_fields) {
  py::dict out;
  out["tick"] = record.tick;
  std::array<double, ColumnTraceSink::kColumns> values;
  record_values(record, values.data());
  for (std::size_t c = 0; c < values.size(); ++c) out[trace_columns()[c].name] = values[c];
  for (std::size_t g = 0; g < guidance_fields.size(); ++g) {
    out[py::str(guidance_fields[g].name)] = record.guidance_log.values[g];
  }
  return out;
}

/// The metrics as summary.json's "metrics", with "path" where the run followed a path.
std::string metrics_json(const RunMetrics& metrics, const PathMetrics* path = nullptr) {
  nlohmann::json j = to_json(metrics);
  if (path != nullptr) j["path"] = to_json(*path);
  return j.dump();
}

/// Waypoints as Python lists [[x, y, z], …] and back.
py::list waypoint_list(const std::vector<Waypoint>& waypoints) {
  py::list out;
  for (const Waypoint& w : waypoints) out.append(py::make_tuple(w.x_m, w.y_m, w.z_m));
  return out;
}

std::vector<Waypoint> waypoints_from(const std::vector<std::array<double, 3>>& points) {
  std::vector<Waypoint> out;
  for (const auto& p : points) out.push_back({p[0], p[1], p[2]});
  return out;
}

// ---------------------------------------------------------------------------------------------
// Controllers written in Python: any object with update(measurement, reference, dt_s) → moment
// [N·m] and optionally reset(), called with the GIL held (the simulation itself runs without).

/// A Python object with update(...) and optionally reset(), held for a C++ law: its methods
/// are called with the GIL taken, and it lets go of them under the GIL.
class PythonObject {
 public:
  /// `what` names the law in messages; `signature` is the update method's, as the error shows.
  PythonObject(py::object object, const char* what, const char* signature)
      : object_(std::move(object)) {
    if (!py::hasattr(object_, "update")) {
      throw InputError("", 0, what,
                       std::string("a ") + what + " needs a method " + signature + "; got " +
                           std::string(py::repr(object_)));
    }
    update_ = object_.attr("update");
    if (py::hasattr(object_, "reset")) reset_ = object_.attr("reset");
  }
  PythonObject(const PythonObject&) = delete;
  PythonObject& operator=(const PythonObject&) = delete;
  ~PythonObject() {
    py::gil_scoped_acquire gil;
    update_ = py::object();
    reset_ = py::object();
    object_ = py::object();
  }
  void reset() {
    py::gil_scoped_acquire gil;
    if (reset_) reset_();
  }
  /// update(args...) with the GIL held (the caller takes it).
  template <class... Args>
  py::object call_update(Args&&... args) {
    if (!update_) throw std::runtime_error("a Python law released by the garbage collector ran");
    return update_(std::forward<Args>(args)...);
  }
  const py::object& object() const { return object_; }
  /// For the garbage collector: the Python objects held (a law may refer back to the
  /// Simulator or Autopilot that holds it, a cycle only the collector can free).
  int traverse(visitproc visit, void* arg) const {
    Py_VISIT(object_.ptr());
    Py_VISIT(update_.ptr());
    Py_VISIT(reset_.ptr());
    return 0;
  }
  void clear() {
    update_ = py::object();
    reset_ = py::object();
    object_ = py::object();
  }

 private:
  py::object object_, update_, reset_;
};

// Controllers written in Python: any object with update(measurement, reference, dt_s) → moment
// [N·m] and optionally reset(), called with the GIL held (the simulation itself runs without).
class PythonController : public PythonObject {
 public:
  explicit PythonController(py::object object)
      : PythonObject(std::move(object), "controller",
                     "update(measurement, reference, dt_s) returning the demanded moment [N·m]") {}
  double update(const Measurement& m, const ReferenceSample& reference, double dt_s) {
    py::gil_scoped_acquire gil;
    py::object moment = call_update(m, reference, dt_s);
    if (!py::isinstance<py::bool_>(moment) && !is_numpy_bool(moment)) {
      try {
        return moment.cast<double>();
      } catch (const py::cast_error&) {
      }
    }
    throw py::type_error(
        "a controller's update() must return the demanded moment as a number [N·m], got " +
        std::string(py::repr(moment)));
  }
};

/// A Python controller as the Autopilot's heading (Law = HeadingController) or depth
/// (DepthController) law; a depth law written in Python has no pitch reference (NaN).
template <class Law>
class PythonLaw final : public Law {
 public:
  explicit PythonLaw(py::object object) : controller_(std::move(object)) {}
  void reset() override { controller_.reset(); }
  double update(const Measurement& m, const ReferenceSample& ref, double dt_s) override {
    return controller_.update(m, ref, dt_s);
  }
  std::string_view name() const override { return "python"; }
  PythonController& controller() { return controller_; }
  const PythonController& controller() const { return controller_; }

 private:
  PythonController controller_;
};
using PythonHeadingController = PythonLaw<HeadingController>;
using PythonDepthController = PythonLaw<DepthController>;

/// Guidance written in Python: any object with update(measurement, dt_s) → GuidanceOutput, and
/// optionally reset() and `log_fields`, a list of names or (name, unit, description) tuples of
/// the values its outputs' `log` holds (trace columns: the unit in the name, "cross_track_m").
class PythonGuidance final : public Guidance {
 public:
  explicit PythonGuidance(py::object object)
      : law_(std::move(object), "guidance",
             "update(measurement, dt_s) returning a GuidanceOutput") {
    if (py::hasattr(law_.object(), "log_fields")) {
      for (py::handle entry : law_.object().attr("log_fields")) {
        if (py::isinstance<py::str>(entry)) {
          fields_.push_back({entry.cast<std::string>(), "-", ""});
          continue;
        }
        const py::tuple parts = py::reinterpret_borrow<py::object>(entry).cast<py::tuple>();
        if (parts.size() != 3) {
          throw InputError("", 0, "guidance.log_fields",
                           "each entry is a name or a (name, unit, description) tuple; got " +
                               std::string(py::repr(entry)));
        }
        fields_.push_back({parts[0].cast<std::string>(), parts[1].cast<std::string>(),
                           parts[2].cast<std::string>()});
      }
    }
    const std::string problem = guidance_log_fields_problem(fields_);
    if (!problem.empty()) throw InputError("", 0, "guidance.log_fields", problem);
    for (const GuidanceLogField& field : fields_) {
      for (const TraceColumn& column : trace_columns()) {
        if (field.name == column.name) {
          throw InputError("", 0, "guidance.log_fields",
                           "log field '" + field.name +
                               "' takes the name of a trace column of "
                               "the loop's own");
        }
      }
    }
  }
  void reset() override { law_.reset(); }
  GuidanceOutput update(const Measurement& m, double dt_s) override {
    py::gil_scoped_acquire gil;
    py::object out = law_.call_update(m, dt_s);
    if (!py::isinstance<GuidanceOutput>(out)) {
      throw py::type_error("a guidance law's update() must return an auvsim.GuidanceOutput, got " +
                           std::string(py::repr(out)));
    }
    const GuidanceOutput& result = out.cast<const GuidanceOutput&>();
    if (result.log.count != fields_.size()) {
      throw py::value_error("a guidance law's update() returned " +
                            std::to_string(result.log.count) + " log values for its " +
                            std::to_string(fields_.size()) + " log_fields");
    }
    return result;
  }
  std::span<const GuidanceLogField> log_fields() const override { return fields_; }
  /// From the law's optional reference_segments() → {"heading_starts_s": [...],
  /// "depth_starts_s": [...], "heading_steps": bool, "depth_steps": bool} (missing keys: no
  /// segments, steps).
  ReferenceSegments reference_segments() const override {
    py::gil_scoped_acquire gil;
    ReferenceSegments out;
    if (!py::hasattr(law_.object(), "reference_segments")) return out;
    const py::dict d = law_.object().attr("reference_segments")().cast<py::dict>();
    if (d.contains("heading_starts_s")) {
      out.heading_starts_s = d["heading_starts_s"].cast<std::vector<double>>();
    }
    if (d.contains("depth_starts_s")) {
      out.depth_starts_s = d["depth_starts_s"].cast<std::vector<double>>();
    }
    if (d.contains("heading_steps")) out.heading_steps = d["heading_steps"].cast<bool>();
    if (d.contains("depth_steps")) out.depth_steps = d["depth_steps"].cast<bool>();
    for (const auto* starts : {&out.heading_starts_s, &out.depth_starts_s}) {
      if (!std::is_sorted(starts->begin(), starts->end())) {
        throw InputError("", 0, "guidance.reference_segments",
                         "segment starts must be in increasing time order");
      }
    }
    return out;
  }
  std::string_view name() const override { return "python"; }
  PythonObject& law() { return law_; }

 private:
  PythonObject law_;
  std::vector<GuidanceLogField> fields_;
};

/// The Python laws of an autopilot (controllers and guidance), for the garbage collector.
std::vector<PythonObject*> python_laws(const Autopilot& autopilot) {
  std::vector<PythonObject*> out;
  if (auto* h = dynamic_cast<const PythonHeadingController*>(autopilot.heading_controller())) {
    out.push_back(&const_cast<PythonHeadingController*>(h)->controller());
  }
  if (auto* d = dynamic_cast<const PythonDepthController*>(autopilot.depth_controller())) {
    out.push_back(&const_cast<PythonDepthController*>(d)->controller());
  }
  if (auto* g = dynamic_cast<const PythonGuidance*>(&autopilot.guidance())) {
    out.push_back(&const_cast<PythonGuidance*>(g)->law());
  }
  return out;
}
int traverse_controllers(const Autopilot& autopilot, visitproc visit, void* arg) {
  for (const PythonObject* law : python_laws(autopilot)) {
    if (int r = law->traverse(visit, arg)) return r;
  }
  return 0;
}
void clear_controllers(const Autopilot& autopilot) {
  for (PythonObject* law : python_laws(autopilot)) law->clear();
}

/// A class whose objects hold Python controllers takes part in garbage collection.
template <class T, const Autopilot& (*AutopilotOf)(const T&)>
py::custom_type_setup collected() {
  return py::custom_type_setup([](PyHeapTypeObject* heap_type) {
    PyTypeObject* type = &heap_type->ht_type;
    type->tp_flags |= Py_TPFLAGS_HAVE_GC;
    type->tp_traverse = [](PyObject* self, visitproc visit, void* arg) {
#if PY_VERSION_HEX >= 0x03090000
      Py_VISIT(Py_TYPE(self));
#endif
      auto holder = reinterpret_cast<py::detail::instance*>(self)->get_value_and_holder();
      if (!holder.holder_constructed()) return 0;
      return traverse_controllers(AutopilotOf(py::cast<const T&>(py::handle(self))), visit, arg);
    };
    type->tp_clear = [](PyObject* self) {
      auto holder = reinterpret_cast<py::detail::instance*>(self)->get_value_and_holder();
      if (holder.holder_constructed()) {
        clear_controllers(AutopilotOf(py::cast<const T&>(py::handle(self))));
      }
      return 0;
    };
  });
}

/// Puts Python controllers and guidance (where given) into an autopilot.
void install_controllers(Autopilot& autopilot, const py::object& heading, const py::object& depth,
                         const py::object& guidance = py::none()) {
  if (!heading.is_none()) {
    autopilot.set_heading_controller(std::make_unique<PythonHeadingController>(heading));
  }
  if (!depth.is_none()) {
    autopilot.set_depth_controller(std::make_unique<PythonDepthController>(depth));
  }
  if (!guidance.is_none()) autopilot.set_guidance(std::make_unique<PythonGuidance>(guidance));
}

// ---------------------------------------------------------------------------------------------
// Runs.

/// A run of a scenario, steppable: the Simulator with the metrics and (optionally) a trace.
class PySimulator {
 public:
  PySimulator(const Scenario& scenario, bool keep_trace, const py::object& heading,
              const py::object& depth, bool track_last = true,
              const py::object& guidance = py::none())
      : scenario_(scenario),
        simulator_(with_laws(make_simulator(scenario_), heading, depth, guidance)),
        metrics_(metrics_accumulator(scenario_, simulator_->autopilot().guidance())),
        trace_(scenario_.timing.log_stride(), keep_trace ? simulator_->ticks() + 1 : 0),
        last_([this](const LogRecord& record) { last_record_ = record; }),
        keep_trace_(keep_trace) {
    simulator_->add_sink(metrics_);
    // The path metrics where the scenario's own law follows its path.
    if (guidance.is_none()) {
      path_ = path_metrics_accumulator(scenario_);
      if (path_) simulator_->add_sink(*path_);
    }
    if (keep_trace_) simulator_->add_sink(trace_);
    if (track_last) simulator_->add_sink(last_);
  }

  void step() {
    guarded([&] { simulator_->step(); });
  }
  void advance_to(double t_s) {
    guarded([&] { simulator_->advance_to(t_s); });
  }
  void run() {
    guarded([&] { simulator_->run(); });
  }

  const Simulator& simulator() const { return *simulator_; }
  const LogRecord& last_record() const { return last_record_; }
  bool stepped() const { return simulator_->tick() > 0 || simulator_->done(); }
  /// (trace columns or None, metrics JSON, the guidance law's log fields as (name, unit,
  /// description)) once the run is done.
  py::tuple result() {
    check_idle();
    if (!simulator_->done()) {
      throw std::logic_error("Simulator.result(): the run is not finished (call run() first)");
    }
    if (taken_) throw std::logic_error("Simulator.result(): already taken");
    taken_ = true;
    py::object columns = keep_trace_ ? py::object(trace_.take()) : py::none();
    py::list fields;
    for (const GuidanceLogField& f : simulator_->autopilot().guidance().log_fields()) {
      fields.append(py::make_tuple(f.name, f.unit, f.description));
    }
    const std::optional<PathMetrics> path =
        path_ ? std::optional<PathMetrics>(path_->result()) : std::nullopt;
    return py::make_tuple(columns, metrics_json(metrics_.result(), path ? &*path : nullptr),
                          fields);
  }

  /// The trace logged so far, taken (a run that failed keeps it for its error).
  py::dict partial_trace() { return trace_.take(); }

  /// Refuses a second thread while one is inside step/advance_to/run (the GIL is released
  /// there, and the run's state is not for two).
  void check_idle() const {
    if (busy_) throw std::runtime_error("Simulator: another thread is stepping this run");
  }

 private:
  /// The simulator with the Python laws given installed (before the metrics, which take the
  /// guidance law's reference segments).
  static std::unique_ptr<Simulator> with_laws(Simulator simulator, const py::object& heading,
                                              const py::object& depth, const py::object& guidance) {
    auto out = std::make_unique<Simulator>(std::move(simulator));
    install_controllers(out->autopilot(), heading, depth, guidance);
    return out;
  }

  template <class F>
  void guarded(F&& f) {
    if (busy_.exchange(true)) {
      throw std::runtime_error("Simulator: another thread is stepping this run");
    }
    struct Idle {
      std::atomic<bool>& busy;
      ~Idle() { busy = false; }
    } idle{busy_};
    try {
      py::gil_scoped_release release;
      f();
    } catch (const SimulationError& error) {
      throw error.in_file_if_unnamed(scenario_.file);
    }
  }

  Scenario scenario_;
  std::unique_ptr<Simulator> simulator_;
  MetricsAccumulator metrics_;
  std::optional<PathMetricsAccumulator> path_;
  ColumnTraceSink trace_;
  CallbackSink last_;
  LogRecord last_record_{};
  bool keep_trace_;
  bool taken_ = false;
  std::atomic<bool> busy_ = false;
};

const Autopilot& autopilot_of_simulator(const PySimulator& s) { return s.simulator().autopilot(); }
const Autopilot& autopilot_itself(const Autopilot& a) { return a; }

py::tuple simulate_scenario(const Scenario& scenario, bool keep_trace, const py::object& heading,
                            const py::object& depth, const py::object& guidance) {
  PySimulator simulator(scenario, keep_trace, heading, depth, /*track_last=*/false, guidance);
  try {
    simulator.run();
  } catch (const SimulationError& error) {  // with what was logged up to the failure
    raise_simulation_error(error, keep_trace ? py::object(simulator.partial_trace()) : py::none());
    throw py::error_already_set();
  }
  return simulator.result();
}

/// A run with a 6-DOF plant (simulate_six_dof): (trace columns or None, metrics JSON).
py::tuple simulate_six_dof_plant(const Scenario& scenario, const SixDofVehicle& plant,
                                 bool keep_trace) {
  ColumnTraceSink trace(scenario.timing.log_stride(),
                        keep_trace ? static_cast<std::size_t>(scenario.timing.duration_s /
                                                              scenario.timing.control_period_s) +
                                         2
                                   : 0);
  SimulationOptions options;
  options.keep_trace = false;  // the columns come from the sink
  std::vector<TickSink*> sinks;
  if (keep_trace) sinks.push_back(&trace);
  RunMetrics metrics;
  std::optional<PathMetrics> path;
  try {
    py::gil_scoped_release release;
    SimulationResult result = simulate_six_dof(scenario, plant, options, sinks);
    metrics = result.metrics;
    path = std::move(result.path);
  } catch (const SimulationError& error) {
    raise_simulation_error(error, keep_trace ? py::object(trace.take()) : py::none());
    throw py::error_already_set();
  }
  return py::make_tuple(keep_trace ? py::object(trace.take()) : py::none(),
                        metrics_json(metrics, path ? &*path : nullptr));
}

/// simulate() of the C++ library timed in C++: the reference the Python call is compared with
/// (bench/python_bench.py). Returns the best of `repeats` wall times [s].
double time_native_simulate(const Scenario& scenario, bool keep_trace, int repeats) {
  py::gil_scoped_release release;
  double best = 1e300;
  SimulationOptions options;
  options.keep_trace = keep_trace;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    SimulationResult result = simulate(scenario, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (seconds < best) best = seconds;
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Campaigns.

// Controller families and guidance laws registered from Python (auvsim.register_*): their
// parameters are plain numbers (a number block), their factories Python callables that return
// an object with update() — a controller or a guidance law as above. The registry keeps the
// callables for the life of the program; they are never released (the interpreter may be gone
// when the registry is), so each is held by a reference that is never dropped.

/// A callable kept for the life of the program, called with the GIL taken.
std::shared_ptr<py::object> keep_forever(py::object callable) {
  if (!PyCallable_Check(callable.ptr())) {
    throw py::type_error("a factory must be callable, got " + std::string(py::repr(callable)));
  }
  return std::shared_ptr<py::object>(new py::object(std::move(callable)), [](py::object*) {});
}

/// The specs of a number block from {name: default} or {name: {"default", "unit",
/// "description", "min", "max"}} (min and max closed bounds, both optional).
std::vector<NumberSpec> number_specs(const py::dict& parameters) {
  std::vector<NumberSpec> specs;
  for (const auto& [key, value] : parameters) {
    NumberSpec spec;
    spec.name = key.cast<std::string>();
    if (py::isinstance<py::dict>(value)) {
      const py::dict d = value.cast<py::dict>();
      for (const auto& [field, unused] : d) {
        const std::string f = field.cast<std::string>();
        if (f != "default" && f != "unit" && f != "description" && f != "min" && f != "max") {
          throw InputError(
              "", 0, spec.name,
              "unknown field '" + f + "'; a parameter takes default, unit, description, min, max");
        }
      }
      spec.default_value = d.contains("default") ? d["default"].cast<double>() : 0.0;
      spec.unit = d.contains("unit") ? d["unit"].cast<std::string>() : "-";
      spec.description = d.contains("description") ? d["description"].cast<std::string>() : "";
      const bool lo = d.contains("min"), hi = d.contains("max");
      spec.range = Range{lo ? d["min"].cast<double>() : -std::numeric_limits<double>::infinity(),
                         hi ? d["max"].cast<double>() : std::numeric_limits<double>::infinity(),
                         lo ? Range::Bound::closed : Range::Bound::none,
                         hi ? Range::Bound::closed : Range::Bound::none};
    } else {
      spec.default_value = value.cast<double>();
      spec.unit = "-";
    }
    specs.push_back(std::move(spec));
  }
  return specs;
}

/// The values of a number block as {name: value}, for a factory.
py::dict number_dict(const BlockKind& kind, const std::any& values) {
  py::dict out;
  for (const BlockParameter& p : kind.parameters) out[py::str(p.name)] = p.get(values);
  return out;
}

/// A Python law on one axis: gains from `gains`, built by factory(vehicle, gains_dict).
template <class Law>
LawRegistration<Law> python_law(const std::string& family, const char* axis, const py::dict& gains,
                                py::object factory) {
  LawRegistration<Law> law;
  law.title = family + " " + axis + " (Python)";
  law.gains = number_block_kind(number_specs(gains));
  law.make = [kind = law.gains, factory = keep_forever(std::move(factory))](
                 const Vehicle& vehicle, const std::any& values) -> std::unique_ptr<Law> {
    py::gil_scoped_acquire gil;
    py::object controller = (*factory)(vehicle, number_dict(kind, values));
    return std::make_unique<PythonLaw<Law>>(std::move(controller));
  };
  return law;
}

void register_python_family(const std::string& name, std::optional<py::dict> heading_gains,
                            py::object heading_factory, std::optional<py::dict> depth_gains,
                            py::object depth_factory) {
  ControllerFamily family;
  family.name = name;
  if (!heading_factory.is_none()) {
    family.heading = python_law<HeadingController>(
        name, "heading", heading_gains.value_or(py::dict()), std::move(heading_factory));
  }
  if (!depth_factory.is_none()) {
    family.depth = python_law<DepthController>(name, "depth", depth_gains.value_or(py::dict()),
                                               std::move(depth_factory));
  }
  try {
    register_controller_family(std::move(family));
  } catch (const std::invalid_argument& e) {
    throw InputError("", 0, name, e.what());
  }
}

void register_python_guidance(const std::string& name, const py::dict& parameters,
                              py::object factory, const std::string& description) {
  GuidanceLaw law;
  law.name = name;
  law.description = description;
  law.parameters = number_block_kind(number_specs(parameters));
  law.make = [kind = law.parameters, factory = keep_forever(std::move(factory))](
                 const ReferenceGuidance&, const std::any& values) -> std::unique_ptr<Guidance> {
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonGuidance>((*factory)(number_dict(kind, values)));
  };
  try {
    register_guidance_law(std::move(law));
  } catch (const std::invalid_argument& e) {
    throw InputError("", 0, name, e.what());
  }
}

/// How a campaign run from Python stops: a Ctrl-C seen between runs, or an exception raised
/// by the progress callback (a KeyboardInterrupt there too). Either is kept, with the error
/// indicator cleared, until the runs in flight are stored; then it is raised.
struct CampaignStop {
  std::atomic<bool> requested = false;
  std::optional<py::error_already_set> error;  // touched with the GIL held

  void keep(py::error_already_set&& e) {
    if (!error) error.emplace(std::move(e));
    requested = true;
  }
};

class PythonProgressSink final : public campaign::CampaignSink {
 public:
  PythonProgressSink(campaign::CampaignStore& store, std::size_t total, py::object progress,
                     CampaignStop& stop)
      : store_(store), total_(total), progress_(std::move(progress)), stop_(stop) {}
  void on_result(const campaign::SampleDraw& draw, const campaign::RunRecord& record) override {
    store_.on_result(draw, record);
    ++done_;
    if (progress_.is_none() || stop_.requested) return;
    py::gil_scoped_acquire gil;
    try {
      progress_(done_, total_);
    } catch (py::error_already_set& e) {
      stop_.keep(std::move(e));
    }
  }

 private:
  campaign::CampaignStore& store_;
  std::size_t total_;
  std::size_t done_ = 0;
  py::object progress_;
  CampaignStop& stop_;
};

py::dict run_campaign_into(const campaign::CampaignSpec& spec, const std::string& store_path,
                           unsigned threads, bool start_new, const py::object& progress) {
  campaign::CampaignStore store(store_path, spec, start_new, AUVSIM_VERSION);
  const std::vector<campaign::RunKey> todo = store.missing_runs();
  const std::size_t total = campaign::all_runs(spec).size();
  CampaignStop stop;
  PythonProgressSink sink(store, todo.size(), progress, stop);
  campaign::CampaignRunOptions options;
  options.threads = threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
  // Polled between runs on this thread, which is the one that sees a Ctrl-C.
  options.stop_requested = [&stop] {
    if (!stop.requested) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) stop.keep(py::error_already_set());
    }
    return stop.requested.load();
  };
  std::size_t ran = 0;
  {
    py::gil_scoped_release release;
    try {
      ran = campaign::run_campaign(spec, todo, options, sink);
    } catch (...) {  // a store that cannot be written: keep what can be kept
      store.commit();
      throw;
    }
    store.finish();
  }
  if (stop.error) throw std::move(*stop.error);  // after every finished run is stored
  py::dict out;
  out["runs"] = total;
  out["ran"] = ran;
  out["already_stored"] = total - todo.size();
  out["store"] = store_path;
  return out;
}

/// The store as columns: one row per (sample, arm), sample-major.
py::dict store_columns(const std::string& path) {
  const campaign::StoreContents store = campaign::read_store(path);
  const std::size_t rows = store.arms.size() * store.samples;
  py::dict out;
  py::array_t<std::int64_t> sample(static_cast<py::ssize_t>(rows));
  py::list arm, status;
  auto sample_view = sample.mutable_unchecked<1>();
  std::size_t row = 0;
  for (std::uint64_t s = 0; s < store.samples; ++s) {
    for (std::size_t a = 0; a < store.arms.size(); ++a, ++row) {
      sample_view(static_cast<py::ssize_t>(row)) = static_cast<std::int64_t>(s);
      arm.append(store.arms[a]);
      status.append(store.status[a][s]);
    }
  }
  py::module_ numpy = py::module_::import("numpy");
  out["sample"] = sample;
  out["arm"] = numpy.attr("array")(arm, "U");
  out["status"] = numpy.attr("array")(status, "U");
  // One float64 column per varied parameter and per metric, rows in the order above.
  const auto column = [&](const std::string& name, auto value_of) {
    py::array_t<double> values(static_cast<py::ssize_t>(rows));
    auto view = values.mutable_unchecked<1>();
    std::size_t r = 0;
    for (std::uint64_t s = 0; s < store.samples; ++s) {
      for (std::size_t a = 0; a < store.arms.size(); ++a, ++r) {
        view(static_cast<py::ssize_t>(r)) = value_of(s, a);
      }
    }
    out[py::str(name)] = values;
  };
  for (std::size_t p = 0; p < store.parameters.size(); ++p) {
    column(store.parameters[p], [&](std::uint64_t s, std::size_t) { return store.draws[s][p]; });
  }
  for (std::size_t k = 0; k < store.metrics.size(); ++k) {
    column(store.metrics[k], [&](std::uint64_t s, std::size_t a) { return store.values[a][s][k]; });
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

template <class T>
void def_fields(py::class_<T>& cls,
                std::initializer_list<std::pair<const char*, double T::*>> fields,
                const char* unit_note) {
  for (const auto& [name, member] : fields) {
    const auto m = member;
    cls.def_property(
        name, [m](const T& object) { return object.*m; },
        [m, name](T& object, py::handle value) { object.*m = number_from(value, name); },
        unit_note);
  }
}

}  // namespace
}  // namespace auvsim::python

PYBIND11_MODULE(_auvsim, m) {
  using namespace auvsim;
  using namespace auvsim::python;
  m.doc() = "auvsim's C++ core (use the package auvsim)";
  m.attr("__version__") = AUVSIM_VERSION;

  g_input_error = new_exception(
      m, "InputError", PyExc_ValueError,
      "Bad input: a file, dict or parameter auvsim cannot accept. Attributes: file (or None), "
      "line (1-based, or None), key (dotted, or None).");
  g_simulation_error = new_exception(
      m, "SimulationError", PyExc_RuntimeError,
      "A run that left the physical region. Attributes: time_s, variable, file (or None), "
      "trace (from simulate(): the columns logged up to the failure, or None).");
  g_store_error = new_exception(m, "StoreError", PyExc_RuntimeError,
                                "A campaign store that cannot be opened, read or written.");
  for (const char* attribute : {"file", "line", "key"}) {
    py::handle(g_input_error).attr(attribute) = py::none();
  }
  for (const char* attribute : {"time_s", "variable", "file", "trace"}) {
    py::handle(g_simulation_error).attr(attribute) = py::none();
  }
  py::register_exception_translator(&translate_errors);

  // Parameter structs, from their tables.
  bind_parameter_struct<RigidBody>(m, "RigidBody", "The rigid body and the water ([body]).");
  bind_parameter_struct<HydroCoefficients>(
      m, "HydroCoefficients", "Hydrodynamic derivatives of the 5-DOF model ([hydro]).");
  bind_parameter_struct<FinParams>(m, "FinParams", "A fin pair ([fins.rudder], [fins.elevator]).");
  bind_parameter_struct<ServoParams>(m, "ServoParams", "The fin servos ([servo]).");
  bind_parameter_struct<ThrusterParams>(m, "ThrusterParams", "The propeller ([thruster]).");
  // The gains of every registered family (control/families.hpp), and the sets that hold them.
  py::class_<HeadingGainSet> heading_set(m, "HeadingGainSet", "The gains of every heading family.");
  py::class_<DepthGainSet> depth_set(m, "DepthGainSet", "The gains of every depth family.");
  heading_set.def(py::init<>());
  depth_set.def(py::init<>());
  for_each_controller_family([&](auto family) {
    using F = decltype(family);
    bind_parameter_struct<typename F::HeadingGains>(
        m, (std::string(F::names.class_stem) + "HeadingGains").c_str(),
        (std::string("Gains of ") + F::names.heading_title + ".").c_str());
    bind_parameter_struct<typename F::DepthGains>(
        m, (std::string(F::names.class_stem) + "DepthGains").c_str(),
        (std::string("Gains of ") + F::names.depth_title + ".").c_str());
    using HG = typename F::HeadingGains;
    using DG = typename F::DepthGains;
    heading_set.def_property(
        F::names.name, [](HeadingGainSet& set) -> HG& { return set.of<HG>(); },
        [](HeadingGainSet& set, const HG& gains) { set.of<HG>() = gains; },
        py::return_value_policy::reference_internal);
    depth_set.def_property(
        F::names.name, [](DepthGainSet& set) -> DG& { return set.of<DG>(); },
        [](DepthGainSet& set, const DG& gains) { set.of<DG>() = gains; },
        py::return_value_policy::reference_internal);
  });

  py::class_<Vehicle>(m, "Vehicle", "A vehicle's parameters (a vehicle file).")
      .def(py::init<>())
      .def_readwrite("name", &Vehicle::name)
      .def_readonly("source_file", &Vehicle::source_file)
      .def_readwrite("body", &Vehicle::body)
      .def_readwrite("hydro", &Vehicle::hydro)
      .def_readwrite("rudder", &Vehicle::rudder)
      .def_readwrite("elevator", &Vehicle::elevator)
      .def_readwrite("servo", &Vehicle::servo)
      .def_readwrite("thruster", &Vehicle::thruster)
      .def_property_readonly("yaw_inertia", &Vehicle::yaw_inertia, "I_r = I_zz − N_rdot [kg·m²]")
      .def_property_readonly("pitch_inertia", &Vehicle::pitch_inertia,
                             "I_q = I_yy − M_qdot [kg·m²]")
      .def(
          "validate",
          [](const Vehicle& v) {
            if (auto error = v.validate()) {
              throw InputError(v.source_file, 0, error->key, error->message);
            }
          },
          "Raises InputError (with .key) for the first invalid parameter.")
      .def("__copy__", [](const Vehicle& v) { return Vehicle(v); })
      .def("__deepcopy__", [](const Vehicle& v, py::dict) { return Vehicle(v); })
      .def("__repr__", [](const Vehicle& v) {
        return "<auvsim.Vehicle '" + v.name + "' from '" + v.source_file + "'>";
      });
  m.def("load_vehicle", &load_vehicle, py::arg("path"),
        "Reads and validates a vehicle file (TOML). Raises InputError with file, line, key.");

  py::class_<SixDofVehicle>(m, "SixDofVehicle",
                            "A 6-DOF vehicle (a vehicle file with dynamics = \"prestero-6dof\", "
                            "e.g. REMUS-100): parameters by their dotted file keys.")
      .def_readwrite("name", &SixDofVehicle::name)
      .def_readonly("source_file", &SixDofVehicle::source_file)
      .def_readwrite("roll_locked", &SixDofVehicle::roll_locked)
      .def(
          "get",
          [](const SixDofVehicle& v, const std::string& key) {
            return get_six_dof_parameter(v, key);
          },
          py::arg("name"), "A parameter by its file key (\"hydro.Y_vv\"), in the file's units.")
      .def(
          "set",
          [](SixDofVehicle& v, const std::string& key, double value) {
            set_six_dof_parameter(v, key, value);
          },
          py::arg("name"), py::arg("value"),
          "Sets a parameter by its file key, in the file's units; validate() checks the whole.")
      .def("keys", [](const SixDofVehicle&) { return six_dof_parameter_names(); })
      .def(
          "validate",
          [](const SixDofVehicle& v) {
            if (auto error = v.validate()) {
              throw InputError(v.source_file, 0, error->key, error->message);
            }
          },
          "Raises InputError (with .key) for the first invalid parameter or a mass matrix that "
          "is not symmetric positive definite.")
      .def("__copy__", [](const SixDofVehicle& v) { return SixDofVehicle(v); })
      .def("__deepcopy__", [](const SixDofVehicle& v, py::dict) { return SixDofVehicle(v); })
      .def("__repr__", [](const SixDofVehicle& v) {
        return "<auvsim.SixDofVehicle '" + v.name + "' from '" + v.source_file + "'>";
      });
  m.def("load_six_dof_vehicle", &load_six_dof_vehicle, py::arg("path"),
        "Reads and validates a 6-DOF vehicle file. Raises InputError with file, line, key.");
  m.def("autopilot_view", &autopilot_view, py::arg("vehicle"), py::arg("propeller_rpm"),
        "The 5-DOF Vehicle the autopilot reads for a 6-DOF vehicle at this rpm.");

  py::class_<Measurement> measurement(
      m, "Measurement",
      "What the autopilot measures at a tick: position {I} NED [m], attitude [rad], absolute "
      "(over-ground) body velocity [m/s] and rates [rad/s]; never the current.");
  measurement.def(
      py::init([](const py::kwargs& kwargs) {
        Measurement out;
        py::object self = py::cast(out);
        for (const auto& [key, value] : kwargs) {
          const std::string name = key.cast<std::string>();
          if (!py::hasattr(self, name.c_str())) {
            throw InvalidParameterError(
                {name, "unknown field; " + suggestion(name,
                                                      {"time_s", "x_m", "y_m", "z_m", "phi_rad",
                                                       "theta_rad", "psi_rad", "u_mps", "v_mps",
                                                       "w_mps", "p_radps", "q_radps", "r_radps"},
                                                      true)});
          }
          self.attr(name.c_str()) = number_from(value, name);
        }
        return self.cast<Measurement>();
      }),
      "Zeros, with any field given by keyword.");
  def_fields(measurement,
             {{"time_s", &Measurement::time_s},
              {"x_m", &Measurement::x_m},
              {"y_m", &Measurement::y_m},
              {"z_m", &Measurement::z_m},
              {"phi_rad", &Measurement::phi_rad},
              {"theta_rad", &Measurement::theta_rad},
              {"psi_rad", &Measurement::psi_rad},
              {"u_mps", &Measurement::u_mps},
              {"v_mps", &Measurement::v_mps},
              {"w_mps", &Measurement::w_mps},
              {"p_radps", &Measurement::p_radps},
              {"q_radps", &Measurement::q_radps},
              {"r_radps", &Measurement::r_radps}},
             "SI units as the name says");
  measurement.def("__repr__", [](const Measurement& x) {
    std::ostringstream out;
    out << "Measurement(time_s=" << x.time_s << ", z_m=" << x.z_m << ", theta_rad=" << x.theta_rad
        << ", psi_rad=" << x.psi_rad << ", u_mps=" << x.u_mps << ", ...)";
    return out.str();
  });

  py::class_<ReferenceSample> reference(m, "ReferenceSample",
                                        "A reference and its first two derivatives (rad or m).");
  reference.def(py::init([](py::handle value, py::handle rate, py::handle accel) {
                  return ReferenceSample{number_from(value, "value"), number_from(rate, "rate"),
                                         number_from(accel, "accel")};
                }),
                py::arg("value") = 0.0, py::arg("rate") = 0.0, py::arg("accel") = 0.0);
  def_fields(reference,
             {{"value", &ReferenceSample::value},
              {"rate", &ReferenceSample::rate},
              {"accel", &ReferenceSample::accel}},
             "ψ_d [rad] or z_d [m] and derivatives");
  reference.def("__repr__", [](const ReferenceSample& r) {
    std::ostringstream out;
    out << "ReferenceSample(value=" << r.value << ", rate=" << r.rate << ", accel=" << r.accel
        << ")";
    return out.str();
  });

  py::class_<GuidanceOutput>(m, "GuidanceOutput",
                             "What a guidance law returns each tick: the references the "
                             "controllers track, those the run is measured against, its log.")
      .def(py::init([](py::handle heading, py::handle depth, py::handle log,
                       py::handle heading_reported, py::handle depth_reported) {
             const auto sample = [](py::handle value, const char* name) {
               if (py::isinstance<ReferenceSample>(value)) return value.cast<ReferenceSample>();
               return ReferenceSample{number_from(value, name), 0.0, 0.0};
             };
             GuidanceOutput out;
             out.heading_tracked = sample(heading, "heading");
             out.depth_tracked = sample(depth, "depth");
             out.heading_reported = heading_reported.is_none()
                                        ? out.heading_tracked
                                        : sample(heading_reported, "heading_reported");
             out.depth_reported = depth_reported.is_none()
                                      ? out.depth_tracked
                                      : sample(depth_reported, "depth_reported");
             for (py::handle value : log) {
               if (out.log.count == GuidanceLogValues::kMaxFields) {
                 throw py::value_error("a GuidanceOutput holds at most " +
                                       std::to_string(GuidanceLogValues::kMaxFields) +
                                       " log values");
               }
               out.log.values[out.log.count++] = number_from(value, "log");
             }
             return out;
           }),
           py::arg("heading"), py::arg("depth"), py::arg("log") = py::tuple(),
           py::arg("heading_reported") = py::none(), py::arg("depth_reported") = py::none(),
           "heading: ψ_d [rad], depth: z_d [m, NED] (numbers or ReferenceSamples with rates); "
           "the reported ones default to them; log: the values of the law's log_fields")
      .def_readonly("heading", &GuidanceOutput::heading_tracked, "ψ_d the controller tracks")
      .def_readonly("depth", &GuidanceOutput::depth_tracked, "z_d the controller tracks")
      .def_readonly("heading_reported", &GuidanceOutput::heading_reported,
                    "ψ_d the run is measured against (psi_ref)")
      .def_readonly("depth_reported", &GuidanceOutput::depth_reported,
                    "z_d the run is measured against (z_ref)")
      .def_property_readonly("log", [](const GuidanceOutput& o) {
        const std::span<const double> values = o.log.view();
        return std::vector<double>(values.begin(), values.end());
      });

  py::class_<control::YawModel>(m, "YawModel",
                                "The heading design model (paper eq. 8): I_r ṙ = f_N + τ_r.")
      .def_static("from_vehicle", &control::YawModel::from, py::arg("vehicle"))
      .def_readonly("inertia", &control::YawModel::inertia, "I_r [kg·m²]")
      .def("moment", &control::YawModel::moment, py::arg("u_mps"), py::arg("v_mps"),
           py::arg("r_radps"), "f_N(u, v, r) [N·m]");
  py::class_<control::PitchModel>(m, "PitchModel",
                                  "The depth design model (paper eq. 21): I_q q̇ = f_M + τ_q.")
      .def_static("from_vehicle", &control::PitchModel::from, py::arg("vehicle"))
      .def_readonly("inertia", &control::PitchModel::inertia, "I_q [kg·m²]")
      .def("moment", &control::PitchModel::moment, py::arg("u_mps"), py::arg("w_mps"),
           py::arg("q_radps"), py::arg("theta_rad"), "f_M(u, w, q, θ) [N·m]");
  m.def("wrap_angle", &wrap_angle, py::arg("rad"), "The angle wrapped to (−π, π] [rad].");

  // Scenarios.
  py::class_<Scenario>(m, "Scenario", "Everything one run needs (a scenario file).")
      .def(py::init<>())
      .def_readwrite("name", &Scenario::name)
      .def_readwrite("description", &Scenario::description)
      .def_readonly("file", &Scenario::file)
      .def_readwrite("vehicle", &Scenario::vehicle, "the plant")
      .def_property(
          "autopilot_vehicle",
          [](const Scenario& s) -> py::object {
            return s.autopilot_vehicle ? py::cast(*s.autopilot_vehicle) : py::none();
          },
          [](Scenario& s, const py::object& v) {
            if (v.is_none()) {
              s.autopilot_vehicle.reset();
            } else {
              s.autopilot_vehicle = v.cast<Vehicle>();
            }
          },
          "the vehicle the autopilot assumes (a copy; None: the plant's). Set it to the nominal "
          "vehicle and change `vehicle` to study a model error.")
      .def_property(
          "six_dof_plant",
          [](const Scenario& s) {
            return s.six_dof_plant ? py::cast(*s.six_dof_plant) : py::object(py::none());
          },
          [](Scenario& s, const py::object& v) {
            if (v.is_none()) {
              s.six_dof_plant.reset();
            } else {
              s = with_six_dof_plant(std::move(s), v.cast<SixDofVehicle>());
            }
          },
          "the 6-DOF plant (a copy), or None for the Sprite 200 model of `vehicle`; setting one "
          "also sets `vehicle` to its 5-DOF view (with_six_dof_plant)")
      .def_property(
          "heading_gains", [](Scenario& s) -> HeadingGainSet& { return s.heading.gains; },
          [](Scenario& s, const HeadingGainSet& g) { s.heading.gains = g; },
          py::return_value_policy::reference_internal)
      .def_property(
          "depth_gains", [](Scenario& s) -> DepthGainSet& { return s.depth.gains; },
          [](Scenario& s, const DepthGainSet& g) { s.depth.gains = g; },
          py::return_value_policy::reference_internal)
      .def("get", &scenario_value, py::arg("name"), "A parameter by dotted name, in file units.")
      .def("set", &set_scenario_value, py::arg("name"), py::arg("value"),
           "Sets a parameter by dotted name (a choice by its name). Raises InputError for an "
           "unknown name, and for one the scenario's choices leave unread (current.speed_std_mps "
           "on a constant current, heading.fixed_fin_deg unless heading.controller is "
           "'fixed'): set the choice first. Ranges are checked by validate() and before a run.")
      .def(
          "reference",
          [](const Scenario& s, const std::string& axis) {
            const ReferenceSchedule* schedule = axis == "heading" ? &s.guidance.heading
                                                : axis == "depth" ? &s.guidance.depth
                                                                  : nullptr;
            if (schedule == nullptr) {
              throw InvalidParameterError({axis, "the axis must be 'heading' or 'depth'"});
            }
            py::dict out;
            out["kind"] =
                schedule->kind() == ReferenceSchedule::Kind::steps ? "steps" : "breakpoints";
            out["times_s"] = schedule->times_s();
            out["values"] = schedule->values();
            return out;
          },
          py::arg("axis"), "The reference schedule of 'heading' (values in rad) or 'depth' (m).")
      .def(
          "set_reference",
          [](Scenario& s, const std::string& axis, std::vector<double> times_s,
             std::vector<double> values, const std::string& kind) {
            if (axis != "heading" && axis != "depth") {
              throw InvalidParameterError({axis, "the axis must be 'heading' or 'depth'"});
            }
            if (kind != "steps" && kind != "breakpoints") {
              throw InvalidParameterError({axis + ".reference.kind",
                                           "must be 'steps' or 'breakpoints', got '" + kind + "'"});
            }
            ReferenceSchedule schedule(kind == "steps" ? ReferenceSchedule::Kind::steps
                                                       : ReferenceSchedule::Kind::breakpoints,
                                       std::move(times_s), std::move(values));
            (axis == "heading" ? s.guidance.heading : s.guidance.depth) = std::move(schedule);
          },
          py::arg("axis"), py::arg("times_s"), py::arg("values"), py::arg("kind") = "steps",
          "Replaces a reference schedule: heading values in rad, depth in m (NED).")
      .def(
          "path",
          [](const Scenario& s) -> py::object {
            if (s.guidance.path.empty()) return py::none();
            const Path& p = s.guidance.path;
            py::dict out;
            out["waypoints_m"] = waypoint_list(p.waypoints);
            out["switching"] =
                p.following.switching == WaypointSwitching::circle ? "circle" : "along_track";
            out["acceptance_radius_m"] = p.following.acceptance_radius_m;
            return out;
          },
          "The path a path-following law follows ([guidance.path]) as {waypoints_m: [(x, y, z), "
          "…] NED [m], switching, acceptance_radius_m}, or None.")
      .def(
          "set_path",
          [](Scenario& s, const std::vector<std::array<double, 3>>& waypoints_m,
             const std::string& switching, double acceptance_radius_m) {
            Path path;
            path.waypoints = waypoints_from(waypoints_m);
            if (switching != "along_track" && switching != "circle") {
              throw InvalidParameterError(
                  {"guidance.path.switching",
                   "must be 'along_track' or 'circle', got '" + switching + "'"});
            }
            path.following.switching =
                switching == "circle" ? WaypointSwitching::circle : WaypointSwitching::along_track;
            path.following.acceptance_radius_m = acceptance_radius_m;
            if (!path.empty()) {
              throw_if_invalid(with_key_prefix(check_path(path), "guidance.path."));
            }
            s.guidance.path = std::move(path);
          },
          py::arg("waypoints_m"), py::arg("switching") = "along_track",
          py::arg("acceptance_radius_m") = 5.0,
          "Sets the path ([guidance.path]): waypoints [(x, y, z), …] in NED [m] (an empty list "
          "removes it), the switching rule ('along_track' or 'circle') and its radius R [m]. "
          "Raises InputError as a scenario file would (fewer than two waypoints, a vertical "
          "leg, R larger than half the shortest leg, …). Choose a path law with "
          "set('guidance.law', 'los' | 'ilos' | 'alos').")
      .def("validate", &validate_scenario,
           "Raises InputError (file, key) for the first problem a run would refuse.")
      .def("__copy__", [](const Scenario& s) { return Scenario(s); })
      .def("__deepcopy__", [](const Scenario& s, py::dict) { return Scenario(s); })
      .def("__repr__", [](const Scenario& s) {
        return "<auvsim.Scenario '" + s.name + "' from '" + s.file + "'>";
      });
  m.def("register_controller_family", &register_python_family, py::arg("name"), py::kw_only(),
        py::arg("heading_gains") = py::none(), py::arg("heading") = py::none(),
        py::arg("depth_gains") = py::none(), py::arg("depth") = py::none(),
        "Registers a controller family written in Python (see auvsim.register_controller_family).");
  m.def(
      "line_path",
      [](const std::array<double, 3>& start_m, double course_deg, double length_m) {
        if (!(length_m > 0)) throw InvalidParameterError({"length_m", "must be > 0 m"});
        return waypoint_list(straight_line_path({start_m[0], start_m[1], start_m[2]},
                                                deg_to_rad(course_deg), length_m)
                                 .waypoints);
      },
      py::arg("start_m"), py::arg("course_deg"), py::arg("length_m"),
      "The waypoints of a straight line from start (x, y, z) NED [m] along course_deg (from "
      "north) for length_m, for Scenario.set_path.");
  m.def(
      "lawnmower_path",
      [](const std::array<double, 3>& start_m, double first_course_deg, int legs,
         double leg_length_m, double spacing_m, const std::string& first_turn) {
        if (legs < 1) throw InvalidParameterError({"legs", "must be ≥ 1 survey lines"});
        if (!(leg_length_m > 0)) throw InvalidParameterError({"leg_length_m", "must be > 0 m"});
        if (!(spacing_m > 0)) throw InvalidParameterError({"spacing_m", "must be > 0 m"});
        if (first_turn != "starboard" && first_turn != "port") {
          throw InvalidParameterError(
              {"first_turn", "must be 'starboard' or 'port', got '" + first_turn + "'"});
        }
        return waypoint_list(
            lawnmower_path({start_m[0], start_m[1], start_m[2]}, deg_to_rad(first_course_deg), legs,
                           leg_length_m, spacing_m,
                           first_turn == "port" ? TurnDirection::port : TurnDirection::starboard)
                .waypoints);
      },
      py::arg("start_m"), py::arg("first_course_deg"), py::arg("legs"), py::arg("leg_length_m"),
      py::arg("spacing_m"), py::arg("first_turn") = "starboard",
      "The waypoints of a lawnmower survey (as [guidance.path.lawnmower]), for "
      "Scenario.set_path.");
  m.def("register_guidance_law", &register_python_guidance, py::arg("name"), py::arg("parameters"),
        py::arg("factory"), py::arg("description") = "",
        "Registers a guidance law written in Python (see auvsim.register_guidance_law).");
  m.def("controller_families", []() {
    py::list out;
    for (const ControllerFamily* f : controller_families()) {
      py::dict row;
      row["name"] = f->name;
      row["heading"] = f->heading ? py::object(py::str(f->heading->title)) : py::object(py::none());
      row["depth"] = f->depth ? py::object(py::str(f->depth->title)) : py::object(py::none());
      out.append(row);
    }
    return out;
  });
  m.def("guidance_laws", []() {
    py::list out;
    for (const GuidanceLaw* law : guidance_laws()) {
      py::dict row;
      row["name"] = law->name;
      row["description"] = law->description;
      row["parameters"] = law->parameters.names();
      out.append(row);
    }
    return out;
  });
  m.def("scenario_parameters", []() {
    py::list out;
    for (const ScenarioParameter& p : scenario_parameters()) {
      py::dict row;
      row["name"] = p.name;
      row["unit"] = p.unit;
      row["description"] = p.description;
      row["default"] = p.default_value;
      row["valid"] = p.is_choice() ? std::string("one of the choices") : p.range.describe();
      if (p.name == "vehicle.model.include_net_buoyancy") {  // a bool in Python
        row["choices"] = py::make_tuple(false, true);
      } else {
        row["choices"] = p.choices;
      }
      out.append(row);
    }
    return out;
  });
  m.def("load_scenario", &load_scenario, py::arg("path"),
        "Reads and validates a scenario file. Raises InputError with file, line, key.");
  m.def(
      "scenario_from_toml",
      [](const std::string& text, const std::string& path) {
        return load_scenario_from_text(text, path);
      },
      py::arg("text"), py::arg("path"));
  m.def(
      "vehicle_from_toml",
      [](const std::string& text, const std::string& path) {
        return load_vehicle_from_text(text, path);
      },
      py::arg("text"), py::arg("path"));
  m.def(
      "campaign_from_toml",
      [](const std::string& text, const std::string& path) {
        return campaign::load_campaign_from_text(text, path);
      },
      py::arg("text"), py::arg("path"));
  m.def("toml_text", &toml_text, py::arg("data"),
        "A dict as TOML text (for scenarios from dicts).");

  // Runs.
  m.def("trace_columns", []() {
    py::list out;
    for (const TraceColumn& c : trace_columns())
      out.append(py::make_tuple(c.name, c.unit, c.description));
    return out;
  });
  m.def("simulate", &simulate_scenario, py::arg("scenario"), py::arg("keep_trace") = true,
        py::arg("heading_controller") = py::none(), py::arg("depth_controller") = py::none(),
        py::arg("guidance") = py::none());
  m.def("simulate_six_dof", &simulate_six_dof_plant, py::arg("scenario"), py::arg("plant"),
        py::arg("keep_trace") = true);
  m.def(
      "manoeuvre_report",
      [](const SixDofVehicle& vehicle, const std::vector<double>& rudders,
         const std::vector<double>& zigzags, const std::vector<std::string>& conditions,
         double step_s, const py::object& depth_gains) {
        ManoeuvreReportOptions options;
        options.turning_rudders_deg = rudders;
        options.zigzag_angles_deg = zigzags;
        options.conditions = conditions;
        options.step_s = step_s;
        if (!depth_gains.is_none()) {
          options.depth_gains = depth_gains.cast<DepthGainSet>();
          options.depth_gains_file = "(given in Python)";
        }
        ManoeuvreReport report;
        {
          py::gil_scoped_release release;  // every manoeuvre: about a second
          report = run_manoeuvre_report(vehicle, options);
        }
        py::dict traces;
        for (const auto& [path, csv] : report.traces) traces[py::str(path)] = csv;
        return py::make_tuple(report.data.dump(), report.markdown, traces);
      },
      py::arg("vehicle"), py::arg("turning_rudders_deg"), py::arg("zigzag_angles_deg"),
      py::arg("conditions"), py::arg("step_s"), py::arg("depth_gains"));
  m.def("with_six_dof_plant", &with_six_dof_plant, py::arg("scenario"), py::arg("plant"));
  m.def(
      "load_scenario_with_plant",
      [](const std::string& path) {
        Scenario loaded = load_scenario_with_plant(path);
        return py::make_tuple(loaded, loaded.six_dof_plant ? py::cast(*loaded.six_dof_plant)
                                                           : py::object(py::none()));
      },
      py::arg("path"));
  m.def("time_native_simulate", &time_native_simulate, py::arg("scenario"),
        py::arg("keep_trace") = true, py::arg("repeats") = 5);

  py::class_<PySimulator>(m, "Simulator", collected<PySimulator, &autopilot_of_simulator>())
      .def(py::init<const Scenario&, bool, const py::object&, const py::object&, bool,
                    const py::object&>(),
           py::arg("scenario"), py::arg("keep_trace") = true,
           py::arg("heading_controller") = py::none(), py::arg("depth_controller") = py::none(),
           py::arg("track_last") = true, py::arg("guidance") = py::none())
      .def("step", &PySimulator::step)
      .def("advance_to", &PySimulator::advance_to, py::arg("t_s"))
      .def("run", &PySimulator::run)
      .def("result", &PySimulator::result)
      .def_property_readonly("time_s", [](const PySimulator& s) { return s.simulator().time_s(); })
      .def_property_readonly("tick", [](const PySimulator& s) { return s.simulator().tick(); })
      .def_property_readonly("ticks", [](const PySimulator& s) { return s.simulator().ticks(); })
      .def_property_readonly("done", [](const PySimulator& s) { return s.simulator().done(); })
      .def_property_readonly("state",
                             [](const PySimulator& s) {
                               s.check_idle();
                               const auto& state = s.simulator().state();
                               py::array_t<double> out(static_cast<py::ssize_t>(state.size()));
                               std::copy(state.begin(), state.end(), out.mutable_data());
                               return out;
                             })
      .def_property_readonly("last_record", [](const PySimulator& s) -> py::object {
        s.check_idle();
        if (!s.stepped()) return py::none();
        return record_dict(s.last_record(), s.simulator().autopilot().guidance().log_fields());
      });
  // The plant apart from its autopilot (sim/plant.hpp), for a driver of the user's own.
  using PlantState = Plant::State;
  const auto state_array = [](const PlantState& state) {
    py::array_t<double> out(static_cast<py::ssize_t>(state.size()));
    std::copy(state.begin(), state.end(), out.mutable_data());
    return out;
  };
  const auto state_from =
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& values) {
        PlantState state{};
        if (values.ndim() != 1 || static_cast<std::size_t>(values.size()) != state.size()) {
          throw InputError("", 0, "state",
                           "a state vector has " + std::to_string(state.size()) +
                               " entries (state_layout()); got " + std::to_string(values.size()) +
                               " in " + std::to_string(values.ndim()) + " dimension(s)");
        }
        std::copy(values.data(), values.data() + state.size(), state.begin());
        return state;
      };
  py::class_<Plant::Snapshot>(m, "PlantSnapshot",
                              "Everything that changes while a Plant runs: its state and tick.")
      .def_property_readonly(
          "state", [state_array](const Plant::Snapshot& s) { return state_array(s.state); })
      .def_readonly("tick", &Plant::Snapshot::tick);
  py::class_<Plant>(m, "Plant",
                    "A scenario's plant without its autopilot: measure(), sensed(), step(command) "
                    "one control period, state, snapshot()/restore(). For an autopilot of your "
                    "own driving the simulated vehicle.")
      .def(py::init([](const Scenario& s) { return make_plant(s); }), py::arg("scenario"))
      .def(
          "measure", [](Plant& p) { return p.measure(); },
          "The true Measurement at the current tick (over-ground velocities, no current).")
      .def("sensed", &Plant::sensed, py::arg("truth"),
           "The measurement as the scenario's sensors report it at the current tick.")
      .def(
          "step",
          [](Plant& p, const ActuatorCommand& command) {
            py::gil_scoped_release release;
            p.step(command);
          },
          py::arg("command"),
          "One control period with the command held; raises SimulationError when the state "
          "leaves the physical region, RuntimeError at the end of the run.")
      .def_property(
          "state", [state_array](const Plant& p) { return state_array(p.state()); },
          [state_from](
              Plant& p,
              const py::array_t<double, py::array::c_style | py::array::forcecast>& values) {
            p.set_state(state_from(values));
          },
          "The model's state vector (state_layout()).")
      .def("snapshot", &Plant::snapshot)
      .def("restore", &Plant::restore, py::arg("snapshot"),
           "Back to a snapshot: the same commands then give the same bits.")
      .def_property_readonly("time_s", &Plant::time_s)
      .def_property_readonly("tick", &Plant::tick)
      .def_property_readonly("ticks", &Plant::ticks)
      .def_property_readonly("done", &Plant::done);

  m.def("state_layout", []() {
    py::list out;
    for (const StateVariable& v : Sprite200Model::state_layout()) {
      out.append(py::make_tuple(std::string(v.name), std::string(v.unit), std::string(v.meaning)));
    }
    return out;
  });

  // The autopilot and the built-in controllers on their own.
  py::class_<ActuatorCommand>(m, "ActuatorCommand", "Fin commands [rad] and propeller [rpm].")
      .def(py::init([](py::handle rudder, py::handle elevator, py::handle rpm) {
             return ActuatorCommand{number_from(rudder, "rudder_rad"),
                                    number_from(elevator, "elevator_rad"),
                                    number_from(rpm, "propeller_rpm")};
           }),
           py::arg("rudder_rad") = 0.0, py::arg("elevator_rad") = 0.0,
           py::arg("propeller_rpm") = 0.0)
      .def_readonly("rudder_rad", &ActuatorCommand::rudder_rad, "rudder command, saturated [rad]")
      .def_readonly("elevator_rad", &ActuatorCommand::elevator_rad,
                    "elevator command, saturated [rad]")
      .def_readonly("propeller_rpm", &ActuatorCommand::propeller_rpm, "propeller speed [rpm]");
  py::class_<AutopilotOutput>(m, "AutopilotOutput", "What one autopilot tick decided, and why.")
      .def_readonly("command", &AutopilotOutput::command, "what goes to the actuators")
      .def_readonly("yaw_moment_Nm", &AutopilotOutput::yaw_moment_Nm,
                    "demanded yaw moment τ_r [N·m] (NaN without a heading law)")
      .def_readonly("pitch_moment_Nm", &AutopilotOutput::pitch_moment_Nm,
                    "demanded pitch moment τ_q [N·m] (NaN without a depth law)")
      .def_readonly("heading_reference", &AutopilotOutput::heading_reference,
                    "ψ_d as guidance reports it, before a prefilter [rad]")
      .def_readonly("depth_reference", &AutopilotOutput::depth_reference,
                    "z_d as guidance reports it, before a prefilter [m, NED]")
      .def_property_readonly(
          "guidance_log",
          [](const AutopilotOutput& o) {
            const std::span<const double> values = o.guidance_log.view();
            return std::vector<double>(values.begin(), values.end());
          },
          "the guidance law's own log values (in the order of its log_fields)")
      .def_readonly("theta_reference_rad", &AutopilotOutput::theta_reference_rad,
                    "θ_d of the depth law [rad] (NaN without one)");
  py::class_<Autopilot>(m, "Autopilot", collected<Autopilot, &autopilot_itself>(),
                        "The autopilot a vehicle runs: update(Measurement) each control period "
                        "→ AutopilotOutput (saturated fin commands [rad], propeller [rpm]).")
      .def(py::init([](const Scenario& s, const py::object& heading, const py::object& depth,
                       const py::object& guidance) {
             validate_scenario(s);
             auto autopilot = std::make_unique<Autopilot>(
                 s.autopilot_config(), s.autopilot_vehicle ? *s.autopilot_vehicle : s.vehicle);
             install_controllers(*autopilot, heading, depth, guidance);
             return autopilot;
           }),
           py::arg("scenario"), py::arg("heading_controller") = py::none(),
           py::arg("depth_controller") = py::none(), py::arg("guidance") = py::none())
      .def("update", &Autopilot::update, py::arg("measurement"),
           "One control tick at measurement.time_s: guidance, both laws, fin allocation.")
      .def("reset", &Autopilot::reset, "Back to the state before the first update.")
      .def_property_readonly("control_period_s",
                             [](const Autopilot& a) { return a.config().control_period_s; });
  py::class_<HeadingController>(m, "NativeHeadingController",
                                "A built-in heading law: update(m, ref, dt_s) → τ_r [N·m].")
      .def("reset", &HeadingController::reset)
      .def("update", &HeadingController::update, py::arg("measurement"), py::arg("reference"),
           py::arg("dt_s"))
      .def_property_readonly("name",
                             [](const HeadingController& c) { return std::string(c.name()); });
  py::class_<DepthController>(m, "NativeDepthController",
                              "A built-in depth law: update(m, ref, dt_s) → τ_q [N·m].")
      .def("reset", &DepthController::reset)
      .def("update", &DepthController::update, py::arg("measurement"), py::arg("reference"),
           py::arg("dt_s"))
      .def("pitch_reference_rad", &DepthController::pitch_reference_rad)
      .def_property_readonly("name",
                             [](const DepthController& c) { return std::string(c.name()); });
  m.def(
      "heading_controller",
      [](const Scenario& s) {
        validate_scenario(s);
        return make_heading_controller(s.heading,
                                       s.autopilot_vehicle ? *s.autopilot_vehicle : s.vehicle);
      },
      py::arg("scenario"),
      "The scenario's heading law on its own (None for 'none' and 'fixed'): update(m, ref, "
      "dt_s) → τ_r [N·m].");
  m.def(
      "depth_controller",
      [](const Scenario& s) {
        validate_scenario(s);
        return make_depth_controller(s.depth,
                                     s.autopilot_vehicle ? *s.autopilot_vehicle : s.vehicle);
      },
      py::arg("scenario"),
      "The scenario's depth law on its own (None for 'none' and 'fixed'): update(m, ref, dt_s) "
      "→ τ_q [N·m].");

  // Campaigns.
  py::class_<campaign::CampaignSpec>(m, "Campaign", "A campaign file, loaded and checked.")
      .def_readonly("name", &campaign::CampaignSpec::name, "the campaign's name")
      .def_readonly("description", &campaign::CampaignSpec::description)
      .def_readonly("file", &campaign::CampaignSpec::file, "where it was loaded from")
      .def_property(
          "samples", [](const campaign::CampaignSpec& c) { return c.samples; },
          [](campaign::CampaignSpec& c, const py::int_& value) {
            // Checked as a Python int first: 2**70 does not fit the count.
            const double approx = value.cast<double>();
            const double most = static_cast<double>(campaign::kMaxCampaignRuns / c.arms.size());
            if (!(approx >= 1) || approx > most) {
              throw InvalidParameterError(
                  {"samples", "must be an integer in [1, " + number_text(most) + "] with " +
                                  std::to_string(c.arms.size()) + " arms, got " +
                                  std::string(py::repr(value))});
            }
            c.samples = value.cast<std::uint64_t>();
          },
          "the number of samples; changing it grows or shrinks the campaign (a sample's draw "
          "depends only on its index), and a store keeps its runs")
      .def_readonly("seed", &campaign::CampaignSpec::seed,
                    "read-only: a store knows its campaign by its file text")
      .def_property_readonly(
          "base", [](const campaign::CampaignSpec& c) { return Scenario(c.base); },
          "a copy of the base scenario (a campaign's runs are its file's)")
      .def_property_readonly("arms",
                             [](const campaign::CampaignSpec& c) {
                               std::vector<std::string> names;
                               for (const auto& arm : c.arms) names.push_back(arm.name);
                               return names;
                             })
      .def_property_readonly("parameters",
                             [](const campaign::CampaignSpec& c) {
                               std::vector<std::string> names;
                               for (const auto& v : c.variations) names.push_back(v.parameter);
                               return names;
                             })
      .def_readonly("metrics", &campaign::CampaignSpec::metrics)
      .def("validate", [](const campaign::CampaignSpec& c) {
        if (auto error = c.validate()) throw InputError(c.file, 0, error->key, error->message);
      });
  m.def("load_campaign", &campaign::load_campaign, py::arg("path"));
  m.def("run_campaign", &run_campaign_into, py::arg("campaign"), py::arg("store"),
        py::arg("threads") = 0, py::arg("new") = false, py::arg("progress") = py::none());
  m.def(
      "campaign_report_json",
      [](const std::string& path) {
        py::gil_scoped_release release;  // the bootstrap takes a while on a large store
        return campaign::report_json(campaign::analyse(campaign::read_store(path)), path);
      },
      py::arg("store"));
  m.def("store_columns", &store_columns, py::arg("path"));
  m.def("campaign_metric_names", &campaign::metric_names);
  add_tuning_bindings(m);
}
