// Tuning from Python (docs/python.md, "Tuning"): a tuning file loaded and checked, run into its
// store with progress and, optionally, an objective written in Python over the runs of each
// evaluation; a store read back as dicts; its report.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <thread>

#include "auvsim/campaign/tuning.hpp"
#include "bindings.hpp"

namespace auvsim::python {

namespace {

/// An evaluation's runs as Python sees a campaign's: sample, status, one float64 array per
/// metric (NaN where the run did not finish).
py::dict runs_columns(const std::vector<campaign::RunRecord>& runs) {
  const auto n = static_cast<py::ssize_t>(runs.size());
  py::dict out;
  py::array_t<std::int64_t> sample(n);
  py::list status;
  for (py::ssize_t i = 0; i < n; ++i) {
    sample.mutable_at(i) = static_cast<std::int64_t>(runs[static_cast<std::size_t>(i)].sample);
    status.append(campaign::to_string(runs[static_cast<std::size_t>(i)].status));
  }
  out["sample"] = sample;
  out["status"] = py::module_::import("numpy").attr("array")(status, "U");
  const auto& names = campaign::metric_names();
  std::vector<std::vector<double>> values(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i)
    values[i] = campaign::metric_values(runs[i].metrics);
  for (std::size_t m = 0; m < names.size(); ++m) {
    py::array_t<double> column(n);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      column.mutable_at(static_cast<py::ssize_t>(i)) =
          runs[i].status == campaign::RunStatus::ok ? values[i][m] : std::nan("");
    }
    out[py::str(names[m])] = column;
  }
  return out;
}

py::dict evaluation_dict(const campaign::TuningEvaluation& e, const std::vector<std::string>& keys,
                         const std::vector<std::string>& statistics) {
  py::dict out, x, s;
  out["evaluation"] = e.index;
  out["phase"] = campaign::to_string(e.phase);
  out["objective"] = e.objective;
  for (std::size_t k = 0; k < keys.size() && k < e.x.size(); ++k) x[py::str(keys[k])] = e.x[k];
  for (std::size_t k = 0; k < statistics.size() && k < e.statistics.size(); ++k) {
    s[py::str(statistics[k])] = e.statistics[k];
  }
  out["x"] = x;
  out["statistics"] = s;
  out["diverged"] = e.diverged;
  out["wall_s"] = e.wall_s;
  out["same_as"] = e.same_as ? py::cast(*e.same_as) : py::none();
  return out;
}

std::vector<std::string> keys_of(const campaign::TuningSpec& spec) {
  std::vector<std::string> keys;
  for (const campaign::TuningVariable& v : spec.variables) keys.push_back(v.key);
  return keys;
}

py::dict tune_into(const campaign::TuningSpec& spec, const std::string& store, unsigned threads,
                   bool start_new, const py::object& progress, const py::object& objective) {
  campaign::TuningSpec with = spec;
  campaign::TuneOptions options;
  options.threads = threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
  options.start_new = start_new;
  options.version = AUVSIM_VERSION;
  if (!objective.is_none()) {
    // The store knows the objective by its name and, where Python has it, its source.
    std::string text = py::str(objective.attr("__qualname__"));
    try {
      text +=
          "\n" +
          py::str(py::module_::import("inspect").attr("getsource")(objective)).cast<std::string>();
    } catch (const py::error_already_set&) {
      // A builtin or a lambda typed at the prompt: its name only.
    }
    with.fingerprint_parts.emplace_back("Python objective", text);
    options.objective = [&objective](const std::vector<campaign::RunRecord>& runs) {
      return number_from(objective(runs_columns(runs)), "objective");
    };
  }
  if (!progress.is_none()) {
    options.progress = [&progress](const campaign::TuningProgress& p) {
      progress(p.evaluation + 1, p.budget, p.objective, p.best_objective);
    };
  }
  // A Ctrl-C between evaluations stops the tuning there; the same call resumes it.
  bool interrupted = false;
  options.stop_requested = [&interrupted] {
    if (PyErr_CheckSignals() != 0) interrupted = true;
    return interrupted;
  };
  const campaign::TuningResult result = campaign::tune(with, store, options);
  if (interrupted) throw py::error_already_set();
  const std::vector<std::string> keys = keys_of(spec);
  const std::vector<std::string> labels = campaign::statistic_labels(spec.objective);
  py::dict out;
  py::list evaluations;
  for (const campaign::TuningEvaluation& e : result.evaluations) {
    evaluations.append(evaluation_dict(e, keys, labels));
  }
  out["finished"] = result.finished;
  out["stop_reason"] = result.stop_reason;
  out["replayed"] = result.replayed;
  out["evaluations"] = evaluations;
  out["best"] = evaluations[result.best];
  out["start_train"] = evaluations[result.start_train];
  out["start_test"] = result.start_test ? py::object(evaluations[*result.start_test]) : py::none();
  out["best_test"] = result.best_test ? py::object(evaluations[*result.best_test]) : py::none();
  out["best_gains_toml"] = campaign::best_gains_toml(spec, result.evaluations[result.best].x);
  out["store"] = store;
  return out;
}

py::dict store_dict(const std::string& path) {
  const campaign::TuningStoreContents store = campaign::read_tuning_store(path);
  const campaign::TuningOutcome outcome = campaign::outcome_of(store);
  py::dict out;
  out["name"] = store.name;
  out["file"] = store.file;
  out["algorithm"] = store.algorithm;
  out["variables"] = store.variables;
  out["statistics"] = store.statistics;
  out["finished"] = !store.finished_utc.empty();
  py::list evaluations;
  for (const campaign::TuningEvaluation& e : store.evaluations) {
    py::dict d = evaluation_dict(e, store.variables, store.statistics);
    d["runs"] = runs_columns(campaign::runs_of(store, e));
    evaluations.append(d);
  }
  out["evaluations"] = evaluations;
  const auto index = [](const std::optional<std::uint64_t>& i) {
    return i ? py::cast(*i) : py::none();
  };
  out["start_train"] = index(outcome.start_train);
  out["best_train"] = index(outcome.best_train);
  out["start_test"] = index(outcome.start_test);
  out["best_test"] = index(outcome.best_test);
  return out;
}

}  // namespace

void add_tuning_bindings(py::module_& m) {
  py::class_<campaign::TuningSpec>(m, "Tuning", "A tuning file, loaded and checked.")
      .def_readonly("name", &campaign::TuningSpec::name)
      .def_readonly("description", &campaign::TuningSpec::description)
      .def_readonly("file", &campaign::TuningSpec::file)
      .def_property_readonly("variables",
                             [](const campaign::TuningSpec& t) {
                               py::list out;
                               for (const campaign::TuningVariable& v : t.variables) {
                                 py::dict d;
                                 d["key"] = v.key;
                                 d["min"] = v.min;
                                 d["max"] = v.max;
                                 d["scale"] =
                                     v.scale == campaign::VariableScale::log ? "log" : "linear";
                                 d["start"] = v.start;
                                 out.append(d);
                               }
                               return out;
                             })
      .def_property_readonly(
          "training",
          [](const campaign::TuningSpec& t) { return campaign::CampaignSpec(t.training); },
          "the training conditions as a Campaign (one arm, the tuned one)")
      .def_property_readonly(
          "test", [](const campaign::TuningSpec& t) { return campaign::CampaignSpec(t.test); },
          "the test conditions as a Campaign")
      .def_property_readonly("algorithm",
                             [](const campaign::TuningSpec& t) { return t.optimiser.algorithm; })
      .def_property_readonly("statistics", [](const campaign::TuningSpec& t) {
        return campaign::statistic_labels(t.objective);
      });
  m.def("load_tuning", &campaign::load_tuning, py::arg("path"));
  m.def(
      "tuning_from_toml",
      [](const std::string& text, const std::string& path) {
        return campaign::load_tuning_from_text(text, path);
      },
      py::arg("text"), py::arg("path"));
  m.def("tune", &tune_into, py::arg("tuning"), py::arg("store"), py::arg("threads") = 0,
        py::arg("new") = false, py::arg("progress") = py::none(),
        py::arg("objective") = py::none());
  m.def("tuning_store", &store_dict, py::arg("path"));
  m.def(
      "tuning_report",
      [](const std::string& path) {
        return campaign::tuning_report_markdown(campaign::read_tuning_store(path), path,
                                                "auvsim.tuning_report(" + path + ")");
      },
      py::arg("store"));
}

}  // namespace auvsim::python
