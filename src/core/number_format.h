#pragma once
// printf's "%.Nf" and "%.Ng" for doubles, byte for byte, at a fraction of std::to_chars's cost
// (timeseries.csv prints ~100 values a row; to_chars with a precision took ~558 instructions a
// value, most of a row's cost). The fast path scales by an exact power of ten and rounds; where
// that product lies too close to a half for its one rounding to be sure of printf's digits, or
// the value is out of the fast path's range (huge, tiny, NaN, inf), it falls back to
// std::to_chars, which prints exactly what printf would (C locale).
namespace gs {

struct NumberFormat {
  int precision = 6;     // N: decimals ("f") or significant digits ("g")
  bool general = true;   // "%.Ng" (true) or "%.Nf"
};

// "%.Ng" / "%.Nf" with N one digit; anything else is a programming error (std::logic_error).
NumberFormat parseNumberFormat(const char* fmt);

// Writes v into [p, end) as printf(fmt, v) would; returns the end of what it wrote. end - p of
// 32 bytes always suffices for these formats' fast path (the fallback uses the space it is
// given: up to 330 bytes for "%.6f" of 1e300).
char* formatNumber(char* p, char* end, double v, NumberFormat f);

}  // namespace gs
