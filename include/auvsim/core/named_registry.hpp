// Entries registered by name at run time (the controller families, the guidance laws): kept in
// registration order, never moved (a deque), safe to use from any thread.
#pragma once

#include <deque>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "auvsim/core/parameter_block.hpp"

namespace auvsim {

/// Whether `name` can name a registered entry in files and keys: [a-z][a-z0-9_]*.
inline bool is_registry_name(std::string_view name) {
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  for (const char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

/// T has a std::string `name`. `what` names an entry in messages ("guidance law").
template <class T>
class NamedRegistry {
 public:
  explicit NamedRegistry(const char* what) : what_(what) {}

  /// Adds an entry; throws std::invalid_argument for a name that is not a registry name or is
  /// taken. The entry lives as long as the registry.
  const T& add(T entry) {
    if (!is_registry_name(entry.name)) {
      throw std::invalid_argument(std::string("a ") + what_ +
                                  "'s name must be a lower-case identifier ([a-z][a-z0-9_]*); "
                                  "got '" +
                                  entry.name + "'");
    }
    std::lock_guard lock(mutex_);
    for (const T& e : entries_) {
      if (e.name == entry.name) {
        throw std::invalid_argument(std::string(what_) + " '" + entry.name +
                                    "' is registered already");
      }
    }
    entries_.push_back(std::move(entry));
    note_registration();
    return entries_.back();
  }
  /// The entry called `name`, or nullptr.
  const T* find(std::string_view name) const {
    std::lock_guard lock(mutex_);
    return find_by_name(entries_, name);
  }
  /// Every entry, in registration order.
  std::vector<const T*> all() const {
    std::lock_guard lock(mutex_);
    std::vector<const T*> out;
    for (const T& e : entries_) out.push_back(&e);
    return out;
  }

 private:
  const char* what_;
  mutable std::mutex mutex_;
  std::deque<T> entries_;
};

}  // namespace auvsim
