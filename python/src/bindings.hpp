// Shared pieces of the Python module _auvsim (python/src): how C++ errors become Python
// exceptions and how a parameter struct's table becomes a Python class with keyword arguments.
#pragma once

#include <pybind11/pybind11.h>

#include <deque>
#include <string>

#include "auvsim/core/parameters.hpp"
#include "auvsim/core/text.hpp"

namespace auvsim::python {

namespace py = pybind11;

/// Keeps strings handed to pybind11 as `const char*` (names, docstrings) for the module's life.
inline const char* keep(std::string text) {
  static std::deque<std::string> kept;
  kept.push_back(std::move(text));
  return kept.back().c_str();
}

/// True for numpy.bool_ (not a subclass of bool, and convertible to a number).
inline bool is_numpy_bool(py::handle value) {
  const py::handle type(reinterpret_cast<PyObject*>(Py_TYPE(value.ptr())));
  return std::string(py::str(type.attr("__name__"))) == "bool_" &&
         std::string(py::str(type.attr("__module__"))) == "numpy";
}

/// A real number from Python (float, int, numpy scalar; not bool), or InvalidParameterError
/// naming `key`.
inline double number_from(py::handle value, const std::string& key) {
  if (py::isinstance<py::bool_>(value) || is_numpy_bool(value) || py::isinstance<py::str>(value)) {
    throw InvalidParameterError({key, "must be a number, got " + std::string(py::repr(value))});
  }
  try {
    return value.cast<double>();
  } catch (const py::cast_error&) {
    throw InvalidParameterError({key, "must be a number, got " + std::string(py::repr(value))});
  }
}

/// The index of the name `value` among `choices`, or InvalidParameterError naming `key`.
inline double choice_from(py::handle value, const std::vector<std::string>& choices,
                          const std::string& key) {
  if (!py::isinstance<py::str>(value)) {
    throw InvalidParameterError({key, "must be one of " + join(choices) + " (a string), got " +
                                          std::string(py::repr(value))});
  }
  const std::string name = value.cast<std::string>();
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i] == name) return static_cast<double>(i);
  }
  throw InvalidParameterError({key, "must be one of " + join(choices) + ", got '" + name + "'; " +
                                        suggestion(name, choices)});
}

template <class P>
std::vector<std::string> choices_of(const Parameter<P>& p) {
  return {p.choices.begin(), p.choices.end()};
}

/// The value of a table entry as Python sees it: a float in the written unit, or a choice's name.
template <class P>
py::object parameter_value(const Parameter<P>& p, const P& object) {
  const double value = p.get(object);
  if (p.is_choice()) {
    const auto index = static_cast<std::size_t>(value);
    return index < p.choices.size() ? py::object(py::str(std::string(p.choices[index])))
                                    : py::object(py::none());
  }
  return py::float_(value);
}

template <class P>
void assign_parameter(const Parameter<P>& p, P& object, py::handle value, const std::string& key) {
  p.set(object, p.is_choice() ? choice_from(value, choices_of(p), key) : number_from(value, key));
}

/// The struct P as a Python class whose attributes and keyword arguments are the rows of its
/// parameters() table, with the unit and description as each attribute's docstring.
template <class P>
py::class_<P> bind_parameter_struct(py::module_& m, const char* name, const std::string& doc) {
  std::string full_doc = doc + "\n\nKeyword arguments and attributes (file units):\n";
  for (const Parameter<P>& p : P::parameters()) {
    full_doc += "  " + std::string(p.name) + " [" + std::string(p.unit) +
                "]: " + std::string(p.description) + "\n";
  }
  py::class_<P> cls(m, name, keep(full_doc));
  cls.def(py::init([](const py::kwargs& kwargs) {
            P object;
            for (const auto& [key_handle, value] : kwargs) {
              const std::string key = py::str(key_handle);
              const Parameter<P>* p = find_parameter<P>(key);
              if (p == nullptr) {
                throw InvalidParameterError(
                    {key, "unknown parameter; " + suggestion(key, parameter_names<P>())});
              }
              assign_parameter(*p, object, value, key);
            }
            return object;
          }),
          "Defaults, with any parameter given by keyword.");
  for (const Parameter<P>& p : P::parameters()) {
    const Parameter<P>* entry = &p;  // the tables are static arrays
    std::string attribute_doc = std::string(p.description);
    if (p.is_choice()) {
      attribute_doc += " (one of " + join(choices_of(p)) + ")";
    } else {
      attribute_doc += " [" + std::string(p.unit) + "]";
    }
    cls.def_property(
        keep(std::string(p.name)),
        [entry](const P& object) { return parameter_value(*entry, object); },
        [entry](P& object, py::handle value) {
          assign_parameter(*entry, object, value, std::string(entry->name));
        },
        keep(attribute_doc));
  }
  cls.def(
      "validate", [](const P& object) { throw_if_invalid(object.validate()); },
      "Raises InputError (with .key) for the first parameter out of its range.");
  cls.def(
      "to_dict",
      [](const P& object) {
        py::dict out;
        for (const Parameter<P>& p : P::parameters()) {
          out[py::str(std::string(p.name))] = parameter_value(p, object);
        }
        return out;
      },
      "Every parameter by name, in file units.");
  cls.def_static(
      "parameters",
      []() {
        py::list out;
        for (const Parameter<P>& p : P::parameters()) {
          py::dict row;
          row["name"] = std::string(p.name);
          row["unit"] = std::string(p.unit);
          row["description"] = std::string(p.description);
          row["choices"] = py::cast(choices_of(p));
          out.append(row);
        }
        return out;
      },
      "The parameter table: name, unit, description, choices.");
  cls.def("__copy__", [](const P& object) { return P(object); });
  cls.def("__deepcopy__", [](const P& object, py::dict) { return P(object); });
  cls.def("__eq__", [](const P& a, const P& b) {
    for (const Parameter<P>& p : P::parameters()) {
      const double x = p.get(a), y = p.get(b);
      if (!(x == y || (x != x && y != y))) return false;
    }
    return true;
  });
  cls.def("__repr__", [name](const P& object) {
    std::string out = std::string(name) + "(";
    bool first = true;
    for (const Parameter<P>& p : P::parameters()) {
      if (!first) out += ", ";
      first = false;
      out += std::string(p.name) + "=" + std::string(py::repr(parameter_value(p, object)));
    }
    return out + ")";
  });
  return cls;
}

/// The tuning functions and class (tuning_bindings.cpp).
void add_tuning_bindings(py::module_& m);

}  // namespace auvsim::python
