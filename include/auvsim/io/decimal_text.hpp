// Decimal text of doubles at a fixed precision, as printf("%.*g") and printf("%.*f") write it,
// for the trace writers: a 20 001-row trace has half a million numbers, and the standard
// library's fixed-precision std::to_chars (exact, but a multi-precision algorithm) took three
// quarters of a whole `auvsim run` (docs/performance.md).
//
// Method: scale |x| by an exactly representable power of ten (10^0 … 10^22) so that the digits
// wanted are the integer part, with one rounding; when that product is not within 1e-7 of a
// rounding tie, its rounding is the exact decimal rounding, and the digits are written from
// the integer. Otherwise (near a tie, very large or small magnitudes, NaN, infinities) the
// functions call std::to_chars, so the text is always exactly std::to_chars's (which the C++
// standard defines as printf's in the "C" locale). Tested against std::to_chars on millions of
// values, ties and boundaries included (tests/decimal_text_test.cpp).
#pragma once

namespace auvsim {

/// Writes `value` as printf("%.*g", significant_digits, value) would, into [first, last)
/// (which must hold 32 characters); returns the end of the text. 1 ≤ significant_digits ≤ 15.
char* write_general(char* first, char* last, double value, int significant_digits);

/// Writes `value` as printf("%.*f", decimals, value) would, into [first, last) (which must
/// hold 32 characters, or more for |value| ≥ 1e15: that case goes through std::to_chars);
/// returns the end of the text. 0 ≤ decimals ≤ 15.
char* write_fixed(char* first, char* last, double value, int decimals);

}  // namespace auvsim
