// sweepApart against a sampled sweep (the independent answer): a ball turned through 7,200 angles about its
// vertical axis never comes within the padding of a box or an upright cylinder the test calls apart; the test
// calls a good share of the random objects apart (it would be worth nothing otherwise). The sphere model's answers
// with the trunk's pairs left out are held to FCL's by SphereChecker.NeverFreeWhereTheExactCheckerCollides.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "../src/collision/revolution_sweep.h"

namespace puma_blocks::collision_detail {
namespace {

// Distance from a point to an axis-aligned box or an upright cylinder (0 inside).
double distanceTo(const Eigen::Vector3d& p, bool cylinder, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  const Eigen::Vector3d d = (p - centre).cwiseAbs();
  const double ez = std::max(d.z() - half.z(), 0.0);
  if (cylinder) {
    const double radial = std::max(std::hypot(d.x(), d.y()) - half.x(), 0.0);
    return std::hypot(radial, ez);
  }
  return Eigen::Vector3d(std::max(d.x() - half.x(), 0.0), std::max(d.y() - half.y(), 0.0), ez).norm();
}

TEST(RevolutionSweep, ApartOnlyWhereNoAngleComesWithinThePadding) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), size(0.01, 0.6), unit(0.0, 1.0);
  constexpr int kAngles = 7200;
  constexpr double kPi = 3.14159265358979323846;
  int apart = 0, near = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    RevolutionSweep s;
    s.axis_x = 0.3 * u(rng);
    s.axis_y = 0.3 * u(rng);
    s.z = 0.5 + 0.3 * u(rng);
    s.rho = 0.3 * unit(rng);
    s.radius = 0.02 + 0.2 * unit(rng);
    const bool cylinder = trial % 2 == 1;
    const Eigen::Vector3d centre(u(rng), u(rng), 0.5 + u(rng));
    Eigen::Vector3d half(size(rng), size(rng), size(rng));
    if (cylinder) half.y() = half.x();
    const double padding = 0.02 * unit(rng);
    double least = 1e9;
    const double phase = 2.0 * kPi * unit(rng);
    for (int k = 0; k < kAngles; ++k) {
      const double a = phase + 2.0 * kPi * k / kAngles;
      const Eigen::Vector3d c(s.axis_x + s.rho * std::cos(a), s.axis_y + s.rho * std::sin(a), s.z);
      least = std::min(least, distanceTo(c, cylinder, centre, half) - s.radius);
    }
    if (sweepApart(s, cylinder, centre, half, padding)) {
      ++apart;
      EXPECT_GT(least, padding) << "trial " << trial << ": called apart, the ball comes within " << least;
    } else {
      ++near;
    }
  }
  EXPECT_GT(apart, 1000);
  EXPECT_GT(near, 400);
}

// An object inside the ring's hole, and one above it: both apart; one the ring passes through: not.
TEST(RevolutionSweep, TheHoleAboveAndThrough) {
  RevolutionSweep ring;
  ring.z = 1.0;
  ring.rho = 0.5;
  ring.radius = 0.1;
  EXPECT_TRUE(sweepApart(ring, true, {0, 0, 1.0}, {0.2, 0.2, 0.05}, 0.01));    // in the hole: 0.2 from the ring
  EXPECT_TRUE(sweepApart(ring, true, {0, 0, 1.0}, {0.35, 0.35, 0.05}, 0.04));   // 0.05 from it
  EXPECT_FALSE(sweepApart(ring, true, {0, 0, 1.0}, {0.35, 0.35, 0.05}, 0.06));
  EXPECT_TRUE(sweepApart(ring, false, {0.5, 0, 1.3}, {0.1, 0.1, 0.1}, 0.01));   // 0.1 above
  EXPECT_FALSE(sweepApart(ring, false, {0, 0.5, 1.0}, {0.05, 0.05, 0.05}, 0.0));  // on the circle
}

}  // namespace
}  // namespace puma_blocks::collision_detail
