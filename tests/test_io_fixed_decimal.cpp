// appendFixed against std::to_chars(fixed): the same characters for every double tried, at the precisions the
// CSV uses and at the others, over magnitudes from subnormal to beyond the fast path, and at exact ties.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "../src/io/fixed_decimal.h"

namespace {

using puma_blocks::detail::appendFixed;

std::string reference(double v, int precision) {
  char text[400];
  const auto written = std::to_chars(text, text + sizeof text, v, std::chars_format::fixed, precision);
  return std::string(text, written.ptr);
}

std::string ours(double v, int precision) {
  std::string out = "x";  // appends: what is there stays
  appendFixed(out, v, precision);
  return out.substr(1);
}

TEST(FixedDecimal, WritesWhatToCharsWritesForRandomDoublesOfEveryMagnitude) {
  std::mt19937_64 rng(20261222);
  std::uniform_int_distribution<int> exponent(-60, 30);
  std::uniform_real_distribution<double> unit(1.0, 2.0);
  int mismatches = 0;
  for (int i = 0; i < 400000 && mismatches < 5; ++i) {
    const double v = std::ldexp(unit(rng), exponent(rng)) * ((rng() & 1) ? -1.0 : 1.0);
    for (const int precision : {6, 12, (int)(rng() % 18)}) {
      const std::string want = reference(v, precision), got = ours(v, precision);
      if (want != got) {
        ++mismatches;
        ADD_FAILURE() << "v = " << reference(v, 30) << ", precision " << precision << ": to_chars " << want
                      << ", appendFixed " << got;
      }
    }
  }
}

TEST(FixedDecimal, RoundsExactTiesToEvenAsToCharsDoes) {
  // k / 2^n has n decimals: at precision n - 1 it lies exactly halfway between two decimals.
  for (int n = 1; n <= 18; ++n)
    for (std::int64_t k = 1; k < 200; k += 2) {
      const double v = std::ldexp(static_cast<double>(k), -n);
      EXPECT_EQ(ours(v, n - 1), reference(v, n - 1)) << k << " / 2^" << n;
      EXPECT_EQ(ours(-v, n - 1), reference(-v, n - 1)) << -k << " / 2^" << n;
    }
  for (const double v : {0.5, 1.5, 2.5, 0.125, 0.375, 1e6 + 0.5, 2.0000005, 0.0000005})
    for (int precision = 0; precision <= 17; ++precision)
      EXPECT_EQ(ours(v, precision), reference(v, precision)) << v << " at " << precision;
}

TEST(FixedDecimal, SignsZerosEdgesAndTheFallback) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double values[] = {0.0, -0.0, tiny, -tiny, 1e-300, -4e-13, 9.9999999999995e-7, 0.9999999999995,
                           999999.9999995, 9.2e6, 9.3e6, -1e7, 4503599627370496.0, 1e300, -1e308,
                           std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()};
  for (const double v : values)
    for (int precision = 0; precision <= 17; ++precision)
      EXPECT_EQ(ours(v, precision), reference(v, precision)) << reference(v, 20) << " at " << precision;
  // The fast path's widest: 19 digits before the point at precision 0, 2^63 - 1024 the largest double there.
  for (const double v : {9223372036854774784.0, 1e18, 999999999999999872.0, 9.2233720368547758e18})
    for (int precision = 0; precision <= 2; ++precision)
      EXPECT_EQ(ours(v, precision), reference(v, precision)) << reference(v, 0) << " at " << precision;
  EXPECT_EQ(ours(-0.0, 3), "-0.000");
  EXPECT_EQ(ours(1.25, 0), "1");
  EXPECT_EQ(ours(-2.5, 0), "-2");
  EXPECT_EQ(ours(3.14159, 12), "3.141590000000");
}

}  // namespace
