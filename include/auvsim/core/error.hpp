// Errors raised by the library. Nothing in the library prints or exits: every failure is an
// exception whose message a user can act on (what was wrong, where, what would be valid).
#pragma once

#include <stdexcept>
#include <string>
#include <system_error>

#include "auvsim/core/text.hpp"

namespace auvsim {

/// Bad user input: a file that cannot be read or parsed, an unknown or missing key, a value of
/// the wrong type or out of range. Carries the location so the command line can point at it.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& what)
      : std::runtime_error(compose(file, line, key, what)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based; 0 when unknown
  const std::string& key() const { return key_; }

 private:
  static std::string compose(const std::string& file, int line, const std::string& key,
                             const std::string& what) {
    // Built by append: GCC 12 warns falsely (-Wrestrict) on `":" + std::to_string(...)`.
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) out.append(":").append(std::to_string(line));
    if (!key.empty()) out.append(": key '").append(key).append("'");
    out.append(": ").append(what);
    return out;
  }
  std::string file_;
  int line_;
  std::string key_;
};

/// A run that left the physically meaningful region (non-finite state, runaway speed, pitch
/// near ±90° where the 5-DOF kinematics are singular). Names the time and the variable, and
/// the scenario file once the caller that knows it has added it (`in_file`).
class SimulationError : public std::runtime_error {
 public:
  SimulationError(double time_s, std::string variable, const std::string& what,
                  std::string file = "")
      : std::runtime_error(compose(file, time_s, variable, what)),
        time_s_(time_s),
        variable_(std::move(variable)),
        detail_(what),
        file_(std::move(file)) {}
  double time_s() const { return time_s_; }
  const std::string& variable() const { return variable_; }
  /// The scenario file of the run; "" where the thrower did not know it.
  const std::string& file() const { return file_; }
  /// The message without the file: "at t = 12.3 s, theta: pitch reached ...".
  std::string situation() const { return compose("", time_s_, variable_, detail_); }
  /// The same error, naming the scenario file the run came from.
  SimulationError in_file(std::string file) const {
    return SimulationError(time_s_, variable_, detail_, std::move(file));
  }
  /// in_file(file) where this error names no file yet and `file` is known; else this error.
  SimulationError in_file_if_unnamed(const std::string& file) const {
    return file_.empty() && !file.empty() ? in_file(file) : *this;
  }

 private:
  static std::string compose(const std::string& file, double time_s, const std::string& variable,
                             const std::string& what) {
    std::string out = file.empty() ? std::string() : file + ": ";
    return out.append("at t = ")
        .append(number_text(time_s))
        .append(" s, ")
        .append(variable)
        .append(": ")
        .append(what);
  }
  double time_s_;
  std::string variable_;
  std::string detail_;
  std::string file_;
};

/// An output file that could not be written (a full disk, a folder that cannot be made, a
/// rename that failed): names the file and says why in the system's words.
class OutputError : public std::runtime_error {
 public:
  OutputError(std::string path, std::error_code reason, const std::string& what)
      : std::runtime_error(what), path_(std::move(path)), reason_(reason) {}
  const std::string& path() const { return path_; }
  std::error_code reason() const { return reason_; }

 private:
  std::string path_;
  std::error_code reason_;
};

}  // namespace auvsim
