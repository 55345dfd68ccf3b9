// CollisionChecker::safeDisplacement: a lower bound that must be sound (every configuration reached by moving
// no point further than the bound is valid, checked with isValid along straight joint steps whose sweep
// bound is the displacement), below the clearance, zero in collision, and large enough to be useful.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "test_collision_support.h"

namespace puma_blocks {
namespace {

using test::degrees;
using test::puma;
using test::shippedMatrix;

CollisionChecker checker(double padding, bool holding) { return test::seedSceneChecker(padding, holding); }

// The sweep bound of a joint step: no point moves further (CollisionChecker::jointReach).
double sweep(const CollisionChecker& c, const JointVector& dq) {
  double s = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) s += std::abs(dq[j]) * c.jointReach()[j];
  return s;
}

// A random joint direction, scaled so that its sweep bound is `length`.
JointVector stepOfSweep(const CollisionChecker& c, double length, std::mt19937_64& rng) {
  JointVector dq{};
  std::normal_distribution<double> n(0.0, 1.0);
  for (double& v : dq) v = n(rng);
  // Sometimes a single joint, the case the sum bound is tightest for.
  if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) {
    const int j = std::uniform_int_distribution<int>(0, kDof - 1)(rng);
    for (int k = 0; k < static_cast<int>(kDof); ++k)
      if (k != j) dq[static_cast<std::size_t>(k)] = 0.0;
  }
  const double scale = length / sweep(c, dq);
  for (double& v : dq) v *= scale;
  return dq;
}

TEST(SafeDisplacement, MovingNoPointFurtherKeepsTheConfigurationValid) {
  for (const double padding : {0.0, 0.0025}) {
    for (const bool holding : {false, true}) {
      SCOPED_TRACE(testing::Message() << "padding " << padding << (holding ? ", holding" : ""));
      const CollisionChecker c = checker(padding, holding);
      std::mt19937_64 rng(31);
      int tested = 0, useful = 0;
      while (tested < 300) {
        const JointVector q = test::randomConfiguration(*puma(), rng);
        if (!c.isValid(q)) {
          EXPECT_EQ(c.safeDisplacement(q), 0.0);
          continue;
        }
        ++tested;
        const double d = c.safeDisplacement(q);
        EXPECT_GE(d, 0.0);
        // Balls hold the shapes: the world part of the bound is at most the (padded) clearance.
        EXPECT_LE(d, c.clearance(q) + 1e-9);
        if (d <= 0.0) continue;
        useful += d > 0.001;
        // Straight steps of sweep bound d in random directions, checked 20 times along the way (joint
        // limits do not matter to the bound).
        for (int k = 0; k < 10; ++k) {
          const JointVector dq = stepOfSweep(c, d, rng);
          for (int i = 1; i <= 20; ++i) {
            JointVector x = q;
            for (std::size_t j = 0; j < kDof; ++j) x[j] += dq[j] * i / 20.0;
            ASSERT_TRUE(c.isValid(x)) << "d = " << d << " at step " << i;
          }
        }
      }
      // Small: the wrist cylinder keeps only 6.8 mm from the forearm box, and both may move (half of it).
      EXPECT_GT(useful, 100);
    }
  }
}

// safeMotionFraction along a given motion: every state up to the fraction is valid, and it is far larger
// than safeDisplacement allows (each shape and self pair bounded by the joints that move it).
TEST(SafeMotionFraction, EveryStateUpToTheFractionIsValid) {
  for (const double padding : {0.0, 0.0025}) {
    for (const bool holding : {false, true}) {
      SCOPED_TRACE(testing::Message() << "padding " << padding << (holding ? ", holding" : ""));
      const CollisionChecker c = checker(padding, holding);
      std::mt19937_64 rng(37);
      int tested = 0, useful = 0;
      while (tested < 400) {
        const JointVector q = test::randomConfiguration(*puma(), rng);
        const JointVector dq = stepOfSweep(c, std::uniform_real_distribution<double>(0.05, 1.0)(rng), rng);
        if (!c.isValid(q)) {
          EXPECT_EQ(c.safeMotionFraction(q, dq), 0.0);
          continue;
        }
        ++tested;
        const double f = c.safeMotionFraction(q, dq);
        EXPECT_GE(f, 0.0);
        if (f <= 0.0) continue;
        // The sweep bound covered: at least the plain displacement bound's worth.
        EXPECT_GE(f * sweep(c, dq), c.safeDisplacement(q) - 1e-12);
        useful += f * sweep(c, dq) > 0.01;
        const double end = std::min(f, 1.0);
        for (int i = 1; i <= 40; ++i) {
          JointVector x = q;
          for (std::size_t j = 0; j < kDof; ++j) x[j] += dq[j] * end * i / 40.0;
          ASSERT_TRUE(c.isValid(x)) << "f = " << f << " at step " << i;
        }
      }
      EXPECT_GT(useful, 100);
    }
  }
}

// The bound depends on |dq| only, so it holds backwards too (the motion validator bounds from the middle of an
// interval both ways), and on the whole joint box |x_j - q_j| <= f |dq_j| (the final re-check of a trajectory
// relies on that); with `enough` above 1 it is min(bound, enough): the pairs it stops refining cannot matter.
// With `enough` up to 1 the shapes' speeds are read where the arm is, so it is at least that and at most enough.
TEST(SafeMotionFraction, HoldsOnTheWholeJointBoxAndEnoughCapsItExactly) {
  for (const double padding : {0.0, 0.0025}) {
    for (const bool holding : {false, true}) {
      SCOPED_TRACE(testing::Message() << "padding " << padding << (holding ? ", holding" : ""));
      const CollisionChecker c = checker(padding, holding);
      std::mt19937_64 rng(41);
      int tested = 0, capped = 0;
      while (tested < 300) {
        const JointVector q = test::randomConfiguration(*puma(), rng);
        const JointVector dq = stepOfSweep(c, std::uniform_real_distribution<double>(0.05, 1.0)(rng), rng);
        if (!c.isValid(q)) continue;
        ++tested;
        const double f = c.safeMotionFraction(q, dq);
        EXPECT_EQ(c.safeMotionFraction(q, dq, 0.0), 0.0);
        for (const double enough : {0.5 * f, 2.0 * f, 0.01, 1.0, 1.5, 4.0}) {
          if (!(enough > 0.0) || !std::isfinite(enough)) continue;
          const double e = c.safeMotionFraction(q, dq, enough);
          const double tolerance = 1e-12 * std::max(1.0, enough);
          if (enough > 1.0) {
            EXPECT_NEAR(e, std::min(f, enough), tolerance) << "f = " << f << ", enough " << enough;
          } else {
            EXPECT_LE(e, enough) << "f = " << f;
            EXPECT_GE(e, std::min(f, enough) - tolerance) << "f = " << f << ", enough " << enough;
          }
          capped += e < f;
        }
        const double end = std::min(f, 1.0);
        for (int i = 1; i <= 20 && f > 0.0; ++i) {
          JointVector x = q;
          for (std::size_t j = 0; j < kDof; ++j) x[j] -= dq[j] * end * i / 20.0;
          ASSERT_TRUE(c.isValid(x)) << "f = " << f << " at step -" << i;
        }
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < 20 && f > 0.0; ++i) {
          JointVector x = q;
          // Corners of the box half the time (where the sum bound is tight), inside it otherwise.
          for (std::size_t j = 0; j < kDof; ++j)
            x[j] += end * std::abs(dq[j]) * (i % 2 ? u(rng) : (u(rng) < 0.0 ? -1.0 : 1.0));
          ASSERT_TRUE(c.isValid(x)) << "f = " << f << " at box sample " << i;
        }
      }
      EXPECT_GT(capped, 100);
    }
  }
}

// Capped at 1 or less, the bound reads each shape's distance from the first three joints' axes where the arm is,
// instead of the farthest it could be over every configuration. Sound on the whole joint box of what it returns
// (the re-check and the motion validator cap it so), and larger than the uncapped bound where the arm is folded
// in: on random states of the seed scene within 2 cm of something, by more than 5 % in about half.
TEST(SafeMotionFraction, CappedItReadsTheArmWhereItIsAndStaysSound) {
  for (const bool holding : {false, true}) {
    SCOPED_TRACE(holding ? "holding" : "empty");
    const CollisionChecker c = checker(0.005, holding);
    std::mt19937_64 rng(53);
    int tested = 0, sharper = 0;
    while (tested < 300) {
      const JointVector q = test::randomConfiguration(*puma(), rng);
      if (!c.isValid(q) || c.clearance(q) > 0.02) continue;
      ++tested;
      const JointVector dq = stepOfSweep(c, std::uniform_real_distribution<double>(0.01, 0.5)(rng), rng);
      const double plain = c.safeMotionFraction(q, dq);
      for (const double enough : {1.0, 0.25}) {
        const double e = c.safeMotionFraction(q, dq, enough);
        ASSERT_LE(e, enough);
        ASSERT_GE(e, std::min(plain, enough) - 1e-12);
        if (enough == 1.0) sharper += e > 1.05 * std::min(plain, enough);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < 40 && e > 0.0; ++i) {
          JointVector x = q;
          // Corners of the box half the time, inside it otherwise, then along the motion both ways.
          for (std::size_t j = 0; j < kDof; ++j) {
            const double side = i < 20 ? (i % 2 ? u(rng) : (u(rng) < 0.0 ? -1.0 : 1.0)) : (i - 30) / 10.0;
            x[j] += e * std::abs(dq[j]) * (i < 20 ? side : (dq[j] < 0.0 ? -side : side));
          }
          ASSERT_TRUE(c.isValid(x)) << "e = " << e << " (enough " << enough << ") at sample " << i;
        }
      }
    }
    EXPECT_GT(sharper, tested / 3) << sharper;  // 143 and 144 of 300 when written
  }
}

// A running minimum: clearance(q, at_most) is min(clearance(q), at_most), whichever pairs it skips.
TEST(Clearance, WithAnUpperLimitIsTheMinimumOfBoth) {
  const CollisionChecker c = checker(0.0025, true);
  std::mt19937_64 rng(43);
  int valid = 0;
  for (int i = 0; i < 300; ++i) {
    const JointVector q = test::randomConfiguration(*puma(), rng);
    const double d = c.clearance(q);
    valid += d > 0.0;
    for (const double at_most : {0.0, 0.001, 0.5 * d, d, 2.0 * d, 0.3}) {
      EXPECT_DOUBLE_EQ(c.clearance(q, at_most), std::min(d, at_most)) << "clearance " << d << ", at most " << at_most;
    }
  }
  EXPECT_GT(valid, 50);
}

// Close to contact the bound must stay sound: states just outside collision, found by bisection between a
// free and a colliding configuration, with steps up to the bound.
TEST(SafeDisplacement, SoundNextToContact) {
  const CollisionChecker c = checker(0.0025, true);
  std::mt19937_64 rng(41);
  int near = 0;
  for (int trial = 0; trial < 400 && near < 300; ++trial) {
    const JointVector a = test::randomConfiguration(*puma(), rng), b = test::randomConfiguration(*puma(), rng);
    if (!c.isValid(a) || c.isValid(b)) continue;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      JointVector x{};
      for (std::size_t j = 0; j < kDof; ++j) x[j] = a[j] + mid * (b[j] - a[j]);
      (c.isValid(x) ? lo : hi) = mid;
    }
    // A few free states approaching the contact.
    for (const double back : {1e-3, 1e-2, 5e-2}) {
      const double t = std::max(0.0, lo - back);
      JointVector q{};
      for (std::size_t j = 0; j < kDof; ++j) q[j] = a[j] + t * (b[j] - a[j]);
      ASSERT_TRUE(c.isValid(q));
      const double d = c.safeDisplacement(q);
      if (d > 0.0) {
        for (int k = 0; k < 20; ++k) {
          const JointVector dq = stepOfSweep(c, d, rng);
          for (int i = 1; i <= 10; ++i) {
            JointVector x = q;
            for (std::size_t j = 0; j < kDof; ++j) x[j] += dq[j] * i / 10.0;
            ASSERT_TRUE(c.isValid(x)) << "d = " << d;
          }
        }
      }
      // Along the motion toward the contact, and in random directions.
      std::vector<JointVector> directions = {JointVector{}};
      for (std::size_t j = 0; j < kDof; ++j) directions[0][j] = b[j] - a[j];
      for (int k = 0; k < 5; ++k) directions.push_back(stepOfSweep(c, 0.5, rng));
      for (const JointVector& dq : directions) {
        const double f = std::min(1.0, c.safeMotionFraction(q, dq));
        near += f > 0.0;
        for (int i = 1; i <= 20 && f > 0.0; ++i) {
          JointVector x = q;
          for (std::size_t j = 0; j < kDof; ++j) x[j] += dq[j] * f * i / 20.0;
          ASSERT_TRUE(c.isValid(x)) << "f = " << f;
        }
      }
    }
  }
  EXPECT_GT(near, 100);
}

TEST(SafeDisplacement, ZeroInCollisionAndForNonFiniteConfigurations) {
  const CollisionChecker c = checker(0.0, false);
  for (const JointVector& q : {degrees(60, -30, -90, 0, 0, 0), degrees(100, 0, -90, 0, 0, 0),
                               degrees(0, 90, -90, 0, 99, 0), degrees(0, 205, 40, 0, 0, 0)}) {
    ASSERT_FALSE(c.isValid(q));
    EXPECT_EQ(c.safeDisplacement(q), 0.0);
  }
  JointVector q = degrees(0, 90, -90, 0, 0, 0);
  q[1] = std::nan("");
  EXPECT_EQ(c.safeDisplacement(q), 0.0);
}

// Useful, not just sound: turning the shoulder with the arm straight up, far from everything, a long way is
// provably free; next to the wall the bound shrinks with the clearance, and padding comes off it.
TEST(SafeMotionFraction, TracksTheClearance) {
  const CollisionChecker plain = checker(0.0, false), padded = checker(0.0025, false);
  const JointVector up = degrees(0, 90, -90, 0, 0, 0);
  const JointVector turn = degrees(30, 0, 0, 0, 0, 0);
  EXPECT_GT(plain.safeMotionFraction(up, turn) * sweep(plain, turn), 0.1);
  EXPECT_GT(plain.safeDisplacement(up), 0.001);
  // Tool point 20 mm short of the wall's end face: finger tips about 10 mm from it.
  const JointVector wall = {2.085144, 1.865835, -3.829701, 0.975109, 0.636437, 0.0};
  const double d = plain.safeMotionFraction(wall, turn) * sweep(plain, turn);
  EXPECT_GT(d, 0.002);
  EXPECT_LT(padded.safeMotionFraction(wall, turn), plain.safeMotionFraction(wall, turn));
}

}  // namespace
}  // namespace puma_blocks
