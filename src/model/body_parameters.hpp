// The rigid-body rows both vehicle kinds share (model/vehicle.hpp's RigidBody and
// model/prestero6dof.hpp's SixDofBody), each named, given its unit and described once.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "auvsim/core/parameters.hpp"

namespace auvsim::body_rows {

/// The rows every rigid body has, in this order: "mass_kg" [kg] (m), "length_m" [m],
/// "weight_N" [N] (W), "buoyancy_N" [N] (B), then "Ixx_kg_m2", "Iyy_kg_m2" and "Izz_kg_m2"
/// [kg·m²], described by `inertia_meaning`; every one takes a value > 0.
template <class Body>
constexpr std::array<Parameter<Body>, 7> shared(
    const std::array<std::string_view, 3>& inertia_meaning) {
  const Range positive = Range::positive();
  return {
      real_parameter<&Body::mass_kg>("mass_kg", "kg", positive, "m"),
      real_parameter<&Body::length_m>("length_m", "m", positive, "overall length"),
      real_parameter<&Body::weight_N>("weight_N", "N", positive, "W"),
      real_parameter<&Body::buoyancy_N>("buoyancy_N", "N", positive, "B"),
      real_parameter<&Body::Ixx_kg_m2>("Ixx_kg_m2", "kg·m²", positive, inertia_meaning[0]),
      real_parameter<&Body::Iyy_kg_m2>("Iyy_kg_m2", "kg·m²", positive, inertia_meaning[1]),
      real_parameter<&Body::Izz_kg_m2>("Izz_kg_m2", "kg·m²", positive, inertia_meaning[2]),
  };
}

/// The tables one after the other, as one table.
template <class T, std::size_t... N>
constexpr auto joined(const std::array<T, N>&... tables) {
  std::array<T, (N + ...)> out{};
  std::size_t next = 0;
  (
      (void)[&] {
        for (const T& row : tables) out[next++] = row;
      }(),
      ...);
  return out;
}

}  // namespace auvsim::body_rows
