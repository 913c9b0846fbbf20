// The accuracy table of auvsim's sine and cosine (docs/performance.md, "Sine and cosine"):
// the largest and the mean error in units in the last place against long double (x87, 64-bit
// significand: sinl, cosl), for auvsim's sincos_of and for the C library's sin and cos, over
// seeded uniform draws in growing ranges and over the neighbours of multiples of π/2 and of odd
// multiples of π/4. Prints Markdown. Usage: auvsim_trig_accuracy [DRAWS_PER_ROW]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "auvsim/core/sincos.hpp"
#include "auvsim/core/ulp.hpp"

namespace {

using auvsim::ulp_error;

struct Errors {
  double max = 0;
  double sum = 0;
  std::size_t count = 0;
  void add(double e) {
    max = std::max(max, e);
    sum += e;
    ++count;
  }
  std::string text() const {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3f / %.3f", max, count ? sum / count : 0.0);
    return buffer;
  }
};

void row(const std::string& name, const std::vector<double>& x) {
  Errors own_sin, own_cos, libm_sin, libm_cos;
  for (double v : x) {
    const long double exact_sin = sinl(static_cast<long double>(v));
    const long double exact_cos = cosl(static_cast<long double>(v));
    const auvsim::SinCos own = auvsim::trig::sincos_of(v);
    own_sin.add(ulp_error(own.sin, exact_sin));
    own_cos.add(ulp_error(own.cos, exact_cos));
    libm_sin.add(ulp_error(std::sin(v), exact_sin));
    libm_cos.add(ulp_error(std::cos(v), exact_cos));
  }
  std::printf("| %s | %zu | %s | %s | %s | %s |\n", name.c_str(), x.size(), own_sin.text().c_str(),
              own_cos.text().c_str(), libm_sin.text().c_str(), libm_cos.text().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (std::numeric_limits<long double>::digits < 64) {
    std::fprintf(stderr, "auvsim_trig_accuracy: needs an extended long double (x87)\n");
    return 1;
  }
  const long draws = argc > 1 ? std::atol(argv[1]) : 1000000;
  if (draws <= 0) {
    std::fprintf(stderr, "usage: auvsim_trig_accuracy [DRAWS_PER_ROW > 0]\n");
    return 2;
  }
  std::printf(
      "| arguments | count | auvsim sin: max / mean ulp | auvsim cos | C library sin | C library "
      "cos |\n|---|---|---|---|---|---|\n");
  std::mt19937_64 random(20261224);
  for (double limit : {std::numbers::pi / 4, 2 * std::numbers::pi, 100.0, 1e4, 0x1p20}) {
    std::uniform_real_distribution<double> draw(-limit, limit);
    std::vector<double> x(static_cast<std::size_t>(draws));
    for (double& v : x) v = draw(random);
    char name[64];
    std::snprintf(name, sizeof name, "uniform in ±%.6g", limit);
    row(name, x);
  }
  const long double half_pi = std::numbers::pi_v<long double> / 2;
  for (const auto& [name, offset] :
       {std::pair<const char*, long double>{"±4 ulp around k·π/2, k ≤ 10⁵", 0},
        std::pair<const char*, long double>{"±4 ulp around (k − ½)·π/2, k ≤ 10⁵", half_pi / 2}}) {
    std::vector<double> x;
    for (long k = 1; k <= 100000; ++k) {
      double v = static_cast<double>(k * half_pi - offset);
      for (int i = 0; i < 4; ++i) v = std::nextafter(v, 0.0);
      for (int i = 0; i < 9; ++i, v = std::nextafter(v, 1e300)) x.push_back(v);
    }
    row(name, x);
  }
  std::vector<double> tiny;
  for (int e = -1074; e <= -1; ++e) {
    for (double m : {1.0, 1.25, 1.5, 1.75}) tiny.push_back(std::ldexp(m, e));
  }
  row("m·2^e, e from −1074 to −1", tiny);
  return 0;
}
