#include "auvsim/io/decimal_text.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace auvsim {
namespace {

// 10^0 … 10^22: every one exactly representable in a double.
constexpr std::array<double, 23> kExactPowersOfTen{1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The fast path keeps the scaled value below 1e9, where one rounding error (≤ 0.5 ulp ≤ 6e-8)
// is far inside this distance from a tie.
constexpr double kTieMargin = 1e-6;
constexpr int kMaxFastDigits = 9;

/// a · 10^k with one rounding (|k| ≤ 22: the power is exact, so the product or quotient is the
/// correctly rounded value of the exact one).
double scale_by_power_of_ten(double a, int k) {
  return k >= 0 ? a * kExactPowersOfTen[static_cast<std::size_t>(k)]
                : a / kExactPowersOfTen[static_cast<std::size_t>(-k)];
}

/// round(m) when m is not within kTieMargin of a tie (m ≥ 0): then the rounding of the computed
/// m is that of the exact value.
bool round_clear_of_tie(double m, std::uint64_t& rounded) {
  const auto whole = static_cast<std::uint64_t>(m);  // floor, m ≥ 0 (no libm call)
  const double fraction = m - static_cast<double>(whole);
  if (std::abs(fraction - 0.5) < kTieMargin) return false;
  rounded = whole + (fraction > 0.5 ? 1 : 0);
  return true;
}

/// Writes the `count` decimal digits of n (zero-padded) and returns the end.
char* write_digits(char* out, std::uint64_t n, int count) {
  for (int i = count - 1; i >= 0; --i) {
    out[i] = static_cast<char>('0' + n % 10);
    n /= 10;
  }
  return out + count;
}

}  // namespace

char* write_general(char* first, char* last, double value, int significant_digits) {
  const int p = significant_digits;
  const auto fallback = [&] {
    return std::to_chars(first, last, value, std::chars_format::general, p).ptr;
  };
  if (!std::isfinite(value) || p < 1 || p > kMaxFastDigits) return fallback();
  char* out = first;
  if (std::signbit(value)) *out++ = '-';
  if (value == 0) {
    *out++ = '0';
    return out;
  }
  const double a = std::abs(value);
  // Decimal exponent X of a (a = d.ddd… · 10^X), estimated from the binary exponent E
  // (a in [2^E, 2^(E+1))) as floor(E · log10 2), with log10 2 ≈ 78913 / 2^18, then corrected.
  const auto biased_exponent = static_cast<int>((std::bit_cast<std::uint64_t>(a) >> 52) & 0x7ff);
  if (biased_exponent == 0) return fallback();  // subnormal
  int x = ((biased_exponent - 1023) * 78913) >> 18;
  const double lowest = kExactPowersOfTen[static_cast<std::size_t>(p - 1)];
  const double highest = kExactPowersOfTen[static_cast<std::size_t>(p)];
  double m = 0;
  for (int attempt = 0;; ++attempt) {
    const int k = p - 1 - x;
    if (k < -22 || k > 22 || attempt == 3) return fallback();
    m = scale_by_power_of_ten(a, k);  // the p wanted digits are m's integer part
    if (m >= highest) {
      ++x;
    } else if (m < lowest) {
      --x;
    } else {
      break;
    }
  }
  std::uint64_t digits = 0;
  if (!round_clear_of_tie(m, digits)) return fallback();
  if (static_cast<double>(digits) >= highest) {  // 9.999996 → 10.0000: one more digit before
    digits /= 10;
    ++x;
  }
  char text[kMaxFastDigits];
  write_digits(text, digits, p);
  int kept = p;  // %g drops the fraction's trailing zeros
  while (kept > 1 && text[kept - 1] == '0') --kept;

  if (x >= -4 && x < p) {  // style f with p − 1 − x decimals
    if (x >= 0) {
      for (int i = 0; i <= x; ++i) *out++ = text[i];
      if (kept > x + 1) {
        *out++ = '.';
        for (int i = x + 1; i < kept; ++i) *out++ = text[i];
      }
    } else {
      *out++ = '0';
      *out++ = '.';
      for (int i = 0; i < -x - 1; ++i) *out++ = '0';
      for (int i = 0; i < kept; ++i) *out++ = text[i];
    }
    return out;
  }
  // style e with p − 1 decimals: d.ddde±XX
  *out++ = text[0];
  if (kept > 1) {
    *out++ = '.';
    for (int i = 1; i < kept; ++i) *out++ = text[i];
  }
  *out++ = 'e';
  *out++ = x < 0 ? '-' : '+';
  const int magnitude = std::abs(x);
  return write_digits(out, static_cast<std::uint64_t>(magnitude), magnitude >= 100 ? 3 : 2);
}

char* write_fixed(char* first, char* last, double value, int decimals) {
  const auto fallback = [&] {
    return std::to_chars(first, last, value, std::chars_format::fixed, decimals).ptr;
  };
  if (!std::isfinite(value) || decimals < 0 || decimals > kMaxFastDigits) return fallback();
  const double a = std::abs(value);
  const double m = a * kExactPowersOfTen[static_cast<std::size_t>(decimals)];
  std::uint64_t scaled = 0;
  if (!(m < 1e9) || !round_clear_of_tie(m, scaled)) return fallback();
  char* out = first;
  if (std::signbit(value)) *out++ = '-';  // printf keeps the sign of −0.0 and of −0.00001
  const auto unit =
      static_cast<std::uint64_t>(kExactPowersOfTen[static_cast<std::size_t>(decimals)]);
  const std::uint64_t whole = scaled / unit;
  int whole_digits = 1;
  for (std::uint64_t w = whole; w >= 10; w /= 10) ++whole_digits;
  out = write_digits(out, whole, whole_digits);
  if (decimals > 0) {
    *out++ = '.';
    out = write_digits(out, scaled % unit, decimals);
  }
  return out;
}

}  // namespace auvsim
