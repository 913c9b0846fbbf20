// The classical fourth-order Runge–Kutta combination, written once for every integrator of
// the project (the plant's step, sim/plant.hpp; the 6-DOF manoeuvres, sim/manoeuvre.cpp):
//   k1 = f(s, 0),  k2 = f(s + h/2 k1, 1),  k3 = f(s + h/2 k2, 2),  k4 = f(s + h k3, 3)
//   s⁺ = s + h/6 (k1 + 2 k2 + 2 k3 + k4)
// `derive(state, stage)` gives the derivative at a stage (0: the step's start, 1 and 2: its
// middle, 3: its end), so a caller evaluates its time-dependent inputs (the current) where it
// likes. The operations and their order are fixed here: two integrators built on it give the
// same bits for the same derivative. (The lockstep lanes, model/sprite200_lanes.cpp, evaluate
// the same combination over a structure of arrays; their test checks the bits against this.)
#pragma once

#include <cstddef>

namespace auvsim {

template <class State, class Derive>
State rk4_combination(const State& s, double h, const Derive& derive) {
  const auto add_scaled = [](const State& a, const State& b, double scale) {
    State out;
    for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] + scale * b[i];
    return out;
  };
  const State k1 = derive(s, 0);
  const State k2 = derive(add_scaled(s, k1, 0.5 * h), 1);
  const State k3 = derive(add_scaled(s, k2, 0.5 * h), 2);
  const State k4 = derive(add_scaled(s, k3, h), 3);
  State out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    out[i] = s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return out;
}

}  // namespace auvsim
