// core/number_format.h against its references: the bytes of snprintf (what the formats mean) and
// of std::to_chars (what timeseries.csv printed before, and the fallback), for every format the
// columns use and a few more, over edge values and a deterministic random spread of magnitudes,
// digit patterns and near-halves (where a fast path that rounds twice would differ).
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/number_format.h"

namespace gs {
namespace {

const char* const kFormats[] = {"%.0f", "%.1f", "%.4f", "%.6f", "%.9f", "%.1g", "%.4g", "%.5g", "%.6g", "%.9g"};

std::string ours(const char* fmt, double v) {
  char buf[512];
  char* e = formatNumber(buf, buf + sizeof buf, v, parseNumberFormat(fmt));
  return std::string(buf, e);
}

std::string printfOf(const char* fmt, double v) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, fmt, v);
  return std::string(buf, static_cast<std::size_t>(n));
}

std::string toCharsOf(const char* fmt, double v) {
  const NumberFormat f = parseNumberFormat(fmt);
  char buf[512];
  auto r = std::to_chars(buf, buf + sizeof buf, v, f.general ? std::chars_format::general : std::chars_format::fixed,
                         f.precision);
  return std::string(buf, r.ptr);
}

void expectSame(double v) {
  for (const char* fmt : kFormats) {
    const std::string got = ours(fmt, v);
    ASSERT_EQ(got, toCharsOf(fmt, v)) << fmt << " of " << std::hexfloat << v;
    // printf spells NaN's sign the same way on glibc; the file never held another libc's bytes.
    if (!std::isnan(v)) ASSERT_EQ(got, printfOf(fmt, v)) << fmt << " of " << std::hexfloat << v;
  }
}

TEST(NumberFormat, EdgeValues) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> edges = {0.0, -0.0, 1.0, -1.0, 0.5, 1.5, 2.5, -0.5, 0.05, 0.15, 0.25, 0.35,
                                     9.5, 99.5, 999.95, 9.99995, 99999.5, 999999.5, 9999995, 0.00001,
                                     0.0001, 0.00009999995, 1e-5, 1e-4, 1.00005e-4, 123456.5, 1234567,
                                     1e15, 9e15, 1e16, 1e22, 1e23, 1e100, 1e300, -1e300, 1e-300, 1e-17,
                                     1e-22, 1e-23, 5e-324, -5e-324, 2.2250738585072014e-308,
                                     std::numeric_limits<double>::denorm_min() * 12345,
                                     std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                                     inf, -inf, std::nan(""), -std::nan(""), -0.00001, -0.4, -0.6};
  for (double v : edges) expectSame(v);
}

// Near-halves: k + 0.5 at each format's last digit, and its neighbours a few ulps away.
TEST(NumberFormat, NearHalves) {
  for (int scale = 0; scale <= 9; ++scale)
    for (double k : {0.0, 1.0, 2.0, 7.0, 12.0, 99.0, 12345.0, 999999.0}) {
      const double h = (k + 0.5) / std::pow(10.0, scale);
      double v = h;
      for (int i = 0; i < 4; ++i) v = std::nextafter(v, 0.0);
      for (int i = 0; i < 9; ++i, v = std::nextafter(v, 1e300)) {
        expectSame(v);
        expectSame(-v);
      }
    }
}

TEST(NumberFormat, RandomMagnitudesAndBitPatterns) {
  std::mt19937_64 rng(27);  // fixed seed: the same values every run
  std::uniform_real_distribution<double> mant(1.0, 10.0);
  std::uniform_int_distribution<int> expo(-30, 30);
  for (int i = 0; i < 200000; ++i) {
    const double v = (i % 2 ? -1 : 1) * mant(rng) * std::pow(10.0, expo(rng));
    expectSame(v);
  }
  for (int i = 0; i < 50000; ++i) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    expectSame(v);
  }
  // Values as the columns hold them: a few digits, then an accumulated sum's binary tail.
  std::uniform_int_distribution<int> small(-20000000, 20000000);
  for (int i = 0; i < 100000; ++i) expectSame(small(rng) * 1e-4 + 1e-12 * (i % 7));
}

TEST(NumberFormat, RejectsOtherFormats) {
  for (const char* bad : {"%g", "%.10g", "%.4e", "%6.2f", "%.4G", ""}) EXPECT_THROW(parseNumberFormat(bad), std::logic_error) << bad;
}

}  // namespace
}  // namespace gs
