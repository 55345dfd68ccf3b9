#pragma once
// Inline sin/cos and atan2 for the kinematics hot paths, and a float's next value up for the sphere checker's
// rounding (internal to the core library).
//
// glibc's sincos and atan2 are out-of-line calls that made up most of the time of the DH product and of the
// closed-form inverse kinematics (benchmarks/README.md, tuning history). These versions are plain arithmetic the compiler
// can inline and overlap. Accuracy (checked in tests/test_fast_math.cpp against std::): a few 1e-16
// absolute, i.e. one or two ulp, for the arguments used here; out-of-range arguments fall back to std::.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace puma_blocks::detail {

/// \brief sin(x) and cos(x); |error| <= ~2.3e-16 for |x| < 1e5, std::sin/std::cos beyond (and for NaN/inf).
inline void fastSinCos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 0.63661977236758134308;
  // pi/2 = kP1 + kP2 + kP3 (Cody-Waite): kP1 and kP2 have 33 significant bits, so k * kP1 and k * kP2 are
  // exact for |k| < 2^20 and the reduced argument keeps full precision.
  constexpr double kP1 = 0x1.921fb54400000p+0, kP2 = 0x1.0b4611a600000p-34, kP3 = 0x1.3198a2e037073p-69;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding and subtracting it rounds to an integer
  // Taylor coefficients: sin r = r + r^3 (kSin[0] + kSin[1] r^2 + ...), cos r = 1 + r^2 (kCos[0] + ...);
  // on |r| <= pi/4 the first omitted terms are below 1e-18.
  constexpr double kSin[8] = {-1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880, -1.0 / 39916800, 1.0 / 6227020800,
                              -1.0 / 1307674368000, 1.0 / 355687428096000};
  constexpr double kCos[8] = {-1.0 / 2, 1.0 / 24, -1.0 / 720, 1.0 / 40320, -1.0 / 3628800, 1.0 / 479001600,
                              -1.0 / 87178291200, 1.0 / 20922789888000};
  const double k = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - k * kP1) - k * kP2) - k * kP3;
  const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  // Estrin's scheme (pairs, then pairs of pairs) keeps the dependency chains short.
  const double ps = r + r * r2 *
      ((kSin[0] + kSin[1] * r2) + r4 * (kSin[2] + kSin[3] * r2) + r8 * ((kSin[4] + kSin[5] * r2) + r4 * (kSin[6] + kSin[7] * r2)));
  const double pc = 1.0 + r2 *
      ((kCos[0] + kCos[1] * r2) + r4 * (kCos[2] + kCos[3] * r2) + r8 * ((kCos[4] + kCos[5] * r2) + r4 * (kCos[6] + kCos[7] * r2)));
  // Quadrant n: sin x = (sin r, cos r, -sin r, -cos r)[n mod 4], cos x = (cos r, -sin r, -cos r, sin r)[n mod 4].
  const int n = static_cast<int>(k);
  const double sr = (n & 1) ? pc : ps;
  const double cr = (n & 1) ? ps : pc;
  s = (n & 2) ? -sr : sr;
  c = ((n + 1) & 2) ? -cr : cr;
}

/// \brief sin and cos of n angles at once: the same arithmetic as fastSinCos, written without branches
/// (the quadrant is taken from the low bits of the rounded k, and selected with bit masks) so the compiler
/// vectorises the loop. Falls back to std:: if any |x[i]| >= 1e5 or is NaN.
template <std::size_t n>
inline void fastSinCosN(const double* x, double* s, double* c) {
  bool in_range = true;
  for (std::size_t i = 0; i < n; ++i) in_range &= std::abs(x[i]) < 1e5;
  if (!in_range) {
    for (std::size_t i = 0; i < n; ++i) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
    return;
  }
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kP1 = 0x1.921fb54400000p+0, kP2 = 0x1.0b4611a600000p-34, kP3 = 0x1.3198a2e037073p-69;
  constexpr double kRound = 6755399441055744.0;
  constexpr double kSin[8] = {-1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880, -1.0 / 39916800, 1.0 / 6227020800,
                              -1.0 / 1307674368000, 1.0 / 355687428096000};
  constexpr double kCos[8] = {-1.0 / 2, 1.0 / 24, -1.0 / 720, 1.0 / 40320, -1.0 / 3628800, 1.0 / 479001600,
                              -1.0 / 87178291200, 1.0 / 20922789888000};
  for (std::size_t i = 0; i < n; ++i) {
    const double shifted = x[i] * kTwoOverPi + kRound;  // its low mantissa bits hold k (two's complement)
    const double k = shifted - kRound;
    const double r = ((x[i] - k * kP1) - k * kP2) - k * kP3;
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double ps = r + r * r2 *
        ((kSin[0] + kSin[1] * r2) + r4 * (kSin[2] + kSin[3] * r2) + r8 * ((kSin[4] + kSin[5] * r2) + r4 * (kSin[6] + kSin[7] * r2)));
    const double pc = 1.0 + r2 *
        ((kCos[0] + kCos[1] * r2) + r4 * (kCos[2] + kCos[3] * r2) + r8 * ((kCos[4] + kCos[5] * r2) + r4 * (kCos[6] + kCos[7] * r2)));
    std::uint64_t quadrant, bits_s, bits_c;
    std::memcpy(&quadrant, &shifted, sizeof quadrant);
    std::memcpy(&bits_s, &ps, sizeof bits_s);
    std::memcpy(&bits_c, &pc, sizeof bits_c);
    const std::uint64_t swap = std::uint64_t{0} - (quadrant & 1u);  // all ones for odd k
    std::uint64_t out_s = (bits_s & ~swap) | (bits_c & swap);
    std::uint64_t out_c = (bits_c & ~swap) | (bits_s & swap);
    out_s ^= (quadrant & 2u) << 62;          // sin negative for k mod 4 in {2, 3}
    out_c ^= ((quadrant + 1u) & 2u) << 62;   // cos negative for k mod 4 in {1, 2}
    std::memcpy(&s[i], &out_s, sizeof out_s);
    std::memcpy(&c[i], &out_c, sizeof out_c);
  }
}

/// \brief `cond ? a : b` on the bit patterns, so the compiler emits no branch (the conditions in
/// fastAtan2 depend on the signs of its arguments and would be mispredicted).
inline double selectBits(bool cond, double a, double b) {
  const std::uint64_t mask = std::uint64_t{0} - static_cast<std::uint64_t>(cond);
  std::uint64_t ia, ib;
  std::memcpy(&ia, &a, sizeof ia);
  std::memcpy(&ib, &b, sizeof ib);
  const std::uint64_t r = (ia & mask) | (ib & ~mask);
  double out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

/// \brief atan2(y, x) in [-pi, pi]; |error| <= ~5e-16. Zeros, infinities and NaN go to std::atan2.
inline double fastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  if (!(ax + ay < HUGE_VAL) || !(ax > 0.0 || ay > 0.0)) return std::atan2(y, x);
  // atan(t) for t = min / max in [0, 1]: t = c + (t - c), atan t = atan c + atan((t - c) / (1 + t c)) with
  // c = k / 8 the nearest eighth, so the remaining argument is below 1/16 and seven odd Taylor terms
  // leave a truncation error under 1e-19. t - c is exact (Sterbenz).
  static constexpr double kAtanEighths[9] = {0.0,
                                             0x1.fd5ba9aac2f6ep-4,
                                             0x1.f5b75f92c80ddp-3,
                                             0x1.6f61941e4def1p-2,
                                             0x1.dac670561bb4fp-2,
                                             0x1.1e00babdefeb4p-1,
                                             0x1.4978fa3269ee1p-1,
                                             0x1.700a7c5784634p-1,
                                             0x1.921fb54442d18p-1};
  constexpr double kPiOver2Hi = 0x1.921fb54442d18p+0, kPiOver2Lo = 0x1.1a62633145c07p-54;
  constexpr double kPiHi = 0x1.921fb54442d18p+1, kPiLo = 0x1.1a62633145c07p-53;
  const double t = std::min(ax, ay) / std::max(ax, ay);
  const int k = static_cast<int>(t * 8.0 + 0.5);
  const double c = 0.125 * k;
  const double u = (t - c) / (1.0 + t * c);
  const double u2 = u * u, u4 = u2 * u2;
  const double poly = u + u * u2 *
      ((-1.0 / 3 + u2 * (1.0 / 5)) + u4 * ((-1.0 / 7 + u2 * (1.0 / 9)) + u4 * (-1.0 / 11 + u2 * (1.0 / 13))));
  double a = kAtanEighths[k] + poly;
  a = selectBits(ay > ax, (kPiOver2Hi - a) + kPiOver2Lo, a);  // atan(ay / ax) = pi/2 - atan(ax / ay)
  a = selectBits(x < 0.0, (kPiHi - a) + kPiLo, a);            // left half-plane
  return std::copysign(a, y);
}

/// \brief std::nextafter(x, +infinity) for x >= 0 or NaN (NaN and +infinity are returned as they are), as plain
/// arithmetic on the bits: std::nextafter is a libm call.
inline float nextFloatUp(float x) {
  if (!(x < std::numeric_limits<float>::infinity())) return x;
  if (x == 0.0f) return std::numeric_limits<float>::denorm_min();
  std::uint32_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  ++bits;
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}

}  // namespace puma_blocks::detail
