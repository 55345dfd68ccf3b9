// The inline sin/cos and atan2 of the kinematics hot paths against the C library, computed in long double.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "../src/model/fast_math.h"

namespace puma_blocks::detail {
namespace {

TEST(FastSinCos, WithinTwoUlpOfLongDoubleOverManyTurns) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> wide(-100.0, 100.0), joint(-5.0, 5.0);
  long double worst = 0;
  for (int i = 0; i < 500000; ++i) {
    const double x = (i % 2) ? wide(rng) : joint(rng);
    double s, c;
    fastSinCos(x, s, c);
    worst = std::max({worst, std::fabs(s - std::sin(static_cast<long double>(x))),
                      std::fabs(c - std::cos(static_cast<long double>(x)))});
  }
  EXPECT_LT(static_cast<double>(worst), 2.3e-16);
}

TEST(FastSinCos, ExactAtQuadrantPointsAndFallsBackOutsideItsRange) {
  double s, c;
  fastSinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  const double kHalfPi = 1.5707963267948966;
  for (int k = -8; k <= 8; ++k) {
    fastSinCos(k * kHalfPi, s, c);
    EXPECT_NEAR(s, std::sin(k * kHalfPi), 1e-15) << k;
    EXPECT_NEAR(c, std::cos(k * kHalfPi), 1e-15) << k;
  }
  for (double x : {1e5, -3e7, 1e300}) {
    fastSinCos(x, s, c);
    EXPECT_EQ(s, std::sin(x));
    EXPECT_EQ(c, std::cos(x));
  }
  fastSinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

TEST(FastSinCosN, EqualsTheScalarVersionAndFallsBackForLargeOrNanArguments) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> wide(-50.0, 50.0);
  for (int i = 0; i < 100000; ++i) {
    double x[6], s[6], c[6];
    for (double& v : x) v = wide(rng);
    fastSinCosN<6>(x, s, c);
    for (int j = 0; j < 6; ++j) {
      double s1, c1;
      fastSinCos(x[j], s1, c1);
      ASSERT_EQ(s[j], s1) << x[j];
      ASSERT_EQ(c[j], c1) << x[j];
    }
  }
  double x[3] = {0.5, 2e5, -1.0}, s[3], c[3];
  fastSinCosN<3>(x, s, c);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(s[j], std::sin(x[j]));
    EXPECT_EQ(c[j], std::cos(x[j]));
  }
  x[1] = std::nan("");
  fastSinCosN<3>(x, s, c);
  EXPECT_TRUE(std::isnan(s[1]) && std::isnan(c[1]));
  EXPECT_EQ(s[0], std::sin(0.5));
}

TEST(FastAtan2, WithinFourUlpOfPiAgainstLongDoubleOnAllQuadrantsAndScales) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-12.0, 12.0);
  long double worst = 0;
  for (int i = 0; i < 500000; ++i) {
    double y = unit(rng) * std::pow(10.0, exponent(rng));
    const double x = unit(rng) * std::pow(10.0, exponent(rng));
    if (i % 5 == 0) y = x * (1.0 + 1e-3 * unit(rng));  // near the diagonal, where the reduction switches
    const double a = fastAtan2(y, x);
    worst = std::max(worst, std::fabs(a - std::atan2(static_cast<long double>(y), static_cast<long double>(x))));
  }
  EXPECT_LT(static_cast<double>(worst), 6e-16);
}

TEST(FastAtan2, AgreesWithStdOnZerosSignsAndSpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  const double values[] = {0.0, -0.0, 1.0, -1.0, 2.5, -1e-300, inf, -inf};
  for (double y : values) {
    for (double x : values) {
      const double a = fastAtan2(y, x), b = std::atan2(y, x);
      EXPECT_NEAR(a, b, 4.5e-16) << "atan2(" << y << ", " << x << ")";
      EXPECT_EQ(std::signbit(a), std::signbit(b)) << "atan2(" << y << ", " << x << ")";
    }
  }
  EXPECT_TRUE(std::isnan(fastAtan2(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(fastAtan2(1.0, std::nan(""))));
}

TEST(NextFloatUp, IsStdNextafterTowardsInfinityForEveryNonNegativeFloat) {
  const float inf = std::numeric_limits<float>::infinity();
  for (const float x : {0.0f, -0.0f, std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min(),
                        1.0f, 0.1f, 3.4e38f, std::numeric_limits<float>::max()})
    EXPECT_EQ(detail::nextFloatUp(x), std::nextafter(x, inf)) << x;
  EXPECT_EQ(detail::nextFloatUp(inf), inf);
  EXPECT_TRUE(std::isnan(detail::nextFloatUp(std::numeric_limits<float>::quiet_NaN())));
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::uint32_t> bits(0, 0x7f7fffffu);  // every finite non-negative float
  for (int k = 0; k < 100'000; ++k) {
    const std::uint32_t b = bits(rng);
    float x = 0.0f;
    std::memcpy(&x, &b, sizeof x);
    ASSERT_EQ(detail::nextFloatUp(x), std::nextafter(x, inf)) << x;
  }
}

}  // namespace
}  // namespace puma_blocks::detail
