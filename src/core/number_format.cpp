#include "core/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gs {

namespace {

// Powers of ten that are exact doubles (10^22 is the last: 5^22 < 2^53).
constexpr int kMaxExactPow10 = 22;
constexpr double kPow10[kMaxExactPow10 + 1] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kPow10Int[16] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull,
                                         1000000ull, 10000000ull, 100000000ull, 1000000000ull,
                                         10000000000ull, 100000000000ull, 1000000000000ull,
                                         10000000000000ull, 100000000000000ull, 1000000000000000ull};
// Scaled values below this are whole numbers exactly representable (2^53 ~ 9.007e15).
constexpr double kMaxScaled = 9e15;
// The scaled product carries one rounding, at most half an ulp = 2^-53 of its value; a fraction
// this many times further from a half than that cannot be on the other side of it.
constexpr double kHalfMargin = 0x1p-50;
// Fast-path precisions: 10^N must stay below kMaxScaled with room for the integer part.
constexpr int kMaxFastPrecision = 15;

// a >= 0 times 10^k (|k| <= 22: one correctly rounded multiply or divide by an exact power),
// rounded to a whole number as printf rounds the exact decimal expansion; false where the one
// rounding of the product could have moved it across a half, or out of exact range.
bool scaledRound(double a, int k, std::uint64_t& m) {
  const double x = k >= 0 ? a * kPow10[k] : a / kPow10[-k];
  if (!(x < kMaxScaled)) return false;
  const std::uint64_t whole = static_cast<std::uint64_t>(x);  // x >= 0: truncation = floor
  const double frac = x - static_cast<double>(whole);           // exact: both are multiples of x's ulp
  if (std::fabs(frac - 0.5) <= x * kHalfMargin) return false;
  m = whole + (frac > 0.5 ? 1 : 0);
  return true;
}

// "00" .. "99": two digits per division.
struct DigitPairs {
  char c[200];
  constexpr DigitPairs() : c() {
    for (int i = 0; i < 100; ++i) {
      c[2 * i] = static_cast<char>('0' + i / 10);
      c[2 * i + 1] = static_cast<char>('0' + i % 10);
    }
  }
};
constexpr DigitPairs kDigitPairs;

// The n decimal digits of m (m < 10^n), zero-padded, into p.
char* digits(char* p, std::uint64_t m, int n) {
  int i = n;
  while (i >= 2) {
    const std::uint64_t q = m / 100;
    const unsigned r = static_cast<unsigned>(m - q * 100);
    i -= 2;
    p[i] = kDigitPairs.c[2 * r];
    p[i + 1] = kDigitPairs.c[2 * r + 1];
    m = q;
  }
  if (i == 1) p[0] = static_cast<char>('0' + m);
  return p + n;
}

int digitCount(std::uint64_t m) {
  int n = 1;
  while (n < 16 && m >= kPow10Int[n]) ++n;
  return n;
}

char* fallback(char* p, char* end, double v, NumberFormat f) {
  const std::chars_format cf = f.general ? std::chars_format::general : std::chars_format::fixed;
  return std::to_chars(p, end, v, cf, f.precision).ptr;
}

char* fixed(char* p, char* end, double v, int prec) {
  std::uint64_t m;
  if (prec > kMaxFastPrecision || !scaledRound(std::fabs(v), prec, m)) return fallback(p, end, v, {prec, false});
  if (std::signbit(v)) *p++ = '-';  // printf keeps the sign of a negative that rounds to 0
  const std::uint64_t intPart = m / kPow10Int[prec];
  p = digits(p, intPart, digitCount(intPart));
  if (prec == 0) return p;
  *p++ = '.';
  return digits(p, m - intPart * kPow10Int[prec], prec);
}

// Drops trailing zeros after a decimal point, and the point if nothing follows it (%g without #).
char* stripZeros(char* start, char* p) {
  while (p > start && p[-1] == '0') --p;
  if (p > start && p[-1] == '.') --p;
  return p;
}

char* general(char* p, char* end, double v, int prec) {
  if (prec == 0) prec = 1;  // C: a precision of 0 is taken as 1
  const double a = std::fabs(v);
  if (prec > kMaxFastPrecision || !std::isfinite(v)) return fallback(p, end, v, {prec, true});
  if (a == 0) {
    if (std::signbit(v)) *p++ = '-';
    *p++ = '0';
    return p;
  }
  // X: the exponent of a rounded to prec significant digits. A guess from the binary exponent,
  // floor(e2 log10 2) (one low at most), then corrected on the rounded digits, which decide it
  // exactly. 78913 / 2^18 is log10(2) to 6 digits, exact in the floor for |e2| < 1650; an
  // arithmetic shift floors negatives too.
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>(bits >> 52) - 1023;  // subnormals: -1023, the guess then fails over
  int X = (e2 * 78913) >> 18;
  std::uint64_t m = 0;
  bool ok = false;
  for (int tries = 0; tries < 3; ++tries) {
    const int k = prec - 1 - X;
    if (k > kMaxExactPow10 || k < -kMaxExactPow10 || !scaledRound(a, k, m)) break;
    if (m >= kPow10Int[prec]) ++X;
    else if (m < kPow10Int[prec - 1]) --X;
    else {
      ok = true;
      break;
    }
  }
  if (!ok) return fallback(p, end, v, {prec, true});
  if (v < 0) *p++ = '-';
  char d[16];
  digits(d, m, prec);
  if (X >= -4 && X < prec) {  // style f, prec - 1 - X decimals
    char* const start = p;
    if (X >= 0) {
      for (int i = 0; i <= X; ++i) *p++ = d[i];
      *p++ = '.';
      for (int i = X + 1; i < prec; ++i) *p++ = d[i];
    } else {
      *p++ = '0';
      *p++ = '.';
      for (int i = 0; i < -X - 1; ++i) *p++ = '0';
      for (int i = 0; i < prec; ++i) *p++ = d[i];
    }
    return stripZeros(start, p);
  }
  // Style e: d.ddd, then e, the exponent's sign and at least two digits.
  char* const start = p;
  *p++ = d[0];
  *p++ = '.';
  for (int i = 1; i < prec; ++i) *p++ = d[i];
  p = stripZeros(start, p);
  *p++ = 'e';
  *p++ = X < 0 ? '-' : '+';
  const int ax = X < 0 ? -X : X;
  return digits(p, static_cast<std::uint64_t>(ax), ax >= 100 ? 3 : 2);
}

}  // namespace

NumberFormat parseNumberFormat(const char* fmt) {
  const std::string s = fmt;
  if (s.size() != 4 || s[0] != '%' || s[1] != '.' || s[2] < '0' || s[2] > '9' || (s[3] != 'g' && s[3] != 'f'))
    throw std::logic_error("number format must be %.Ng or %.Nf (got \"" + s + "\")");
  return {s[2] - '0', s[3] == 'g'};
}

char* formatNumber(char* p, char* end, double v, NumberFormat f) {
  return f.general ? general(p, end, v, f.precision) : fixed(p, end, v, f.precision);
}

}  // namespace gs
