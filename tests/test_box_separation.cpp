// The collision checker's separating-axis pre-test (boxesApart in src/collision/checker_impl.h), which keeps
// pairs from libccd: over random boxes and cylinders, turned and placed at random near each other, it never
// calls apart a pair libccd finds intersecting (a rounded second shape too, as self pairs test it), and it does
// call apart most of the pairs more than a few centimetres apart; and its gap (boxGap) never exceeds FCL's distance,
// so the clearance measurement may skip pairs on it.

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include <Eigen/Geometry>

#include "../src/collision/checker_impl.h"

namespace puma_blocks {
namespace {

using checker_detail::Bounds;
using collision_detail::Primitive;

Primitive randomPrimitive(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> size(0.01, 0.4);
  if (rng() & 1) return Primitive{Geometry::Type::Box, Eigen::Vector3d(size(rng), size(rng), size(rng))};
  return Primitive{Geometry::Type::Cylinder, Eigen::Vector3d(0.5 * size(rng), size(rng), 0.0)};
}

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

struct Tally {
  std::size_t intersecting = 0, wrong = 0, far = 0, far_apart = 0;
  std::size_t gap_over = 0;  // boxGap above the distance: it would not be a lower bound
};

void tally(bool apart, bool intersecting, double distance, Tally& t) {
  t.intersecting += intersecting;
  t.wrong += apart && intersecting;
  if (distance > 0.05) {
    ++t.far;
    t.far_apart += apart;
  }
}

// 20,000 random pairs near each other, `a` turned; `b` turned too when `turned_b`, else axis-aligned at the
// origin (a world object's bounds); the second shape rounded by 0, 1 or 2 cm when `padded` (as a self pair).
Tally randomPairs(std::uint64_t seed, bool turned_b, bool padded) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  Tally t;
  for (int i = 0; i < 20000; ++i) {
    const Primitive a = randomPrimitive(rng), b = randomPrimitive(rng);
    const double padding = padded ? (i % 3) * 0.01 : 0.0;
    Pose pa = Pose::Identity(), pb = Pose::Identity();
    pa.linear() = randomRotation(rng);
    pa.translation() = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    if (turned_b) {
      pb.linear() = randomRotation(rng);
      pb.translation() = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    }
    const Eigen::Vector3d grown = halfExtent(b) + Eigen::Vector3d::Constant(padding);
    const bool apart =
        turned_b ? checker_detail::boxesApart(pa.translation(), pa.linear(), halfExtent(a), pb.translation(),
                                              pb.linear(), grown)
                 : checker_detail::boxesApart(pa.translation(), pa.linear(), halfExtent(a),
                                              Bounds{pb.translation(), grown});
    collision_detail::PlacedPrimitive xa, xb;
    collision_detail::place(a, pa, xa);
    collision_detail::place(b, pb, xb, padding);
    const double distance = collision_detail::distance(a, pa, b, pb) - padding;
    tally(apart, collision_detail::intersect(xa, xb), distance, t);
    // The clearance measurement skips a pair whose gap is no smaller than the nearest distance found so far.
    if (!turned_b && checker_detail::boxGap(pa.translation(), pa.linear(), halfExtent(a), Bounds{pb.translation(), grown}) >
                         std::max(0.0, distance) + 1e-9)
      ++t.gap_over;
  }
  std::printf("%s: %zu intersecting; %zu of %zu pairs over 5 cm apart called apart\n",
              turned_b ? "two turned shapes" : "turned against axis-aligned", t.intersecting, t.far_apart, t.far);
  return t;
}

TEST(BoxesApart, TurnedAgainstAxisAlignedNeverMissesAnIntersection) {
  const Tally t = randomPairs(5, false, false);
  EXPECT_GT(t.intersecting, 1000u);
  EXPECT_EQ(t.wrong, 0u);
  EXPECT_EQ(t.gap_over, 0u) << "boxGap must bound the distance from below";
  EXPECT_GT(t.far_apart, t.far * 8 / 10);
}

TEST(BoxesApart, TwoTurnedShapesNeverMissAnIntersectionWithThePadding) {
  const Tally t = randomPairs(6, true, true);
  EXPECT_GT(t.intersecting, 1000u);
  EXPECT_EQ(t.wrong, 0u);
  EXPECT_GT(t.far_apart, t.far * 7 / 10);
}

}  // namespace
}  // namespace puma_blocks
