// A rounded primitive is the set of points within `rounding` of it, exactly: the narrow phase tests a padding
// this way. Checked against FCL's distance (an independent routine, GJK on the unrounded shapes) on random pairs
// of every kind, and at a box's corner, where the inflated box the distance bounds use over-covers.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "../src/collision/primitive_collision.h"

namespace {

using namespace puma_blocks;
using collision_detail::PlacedPrimitive;
using collision_detail::Primitive;

Pose randomPose(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> offset(-0.2, 0.2);
  Pose p = Pose::Identity();
  p.linear() = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
  p.translation() = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
  return p;
}

TEST(PrimitiveRounding, HitsExactlyWhenTheShapesAreCloserThanTheRoundings) {
  const std::vector<Primitive> shapes{{Geometry::Type::Box, Eigen::Vector3d(0.2, 0.08, 0.05)},
                                      {Geometry::Type::Cylinder, Eigen::Vector3d(0.04, 0.25, 0)},
                                      {Geometry::Type::Sphere, Eigen::Vector3d(0.05, 0, 0)}};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> rounding(0.0, 0.04);
  int compared = 0, hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Primitive& a = shapes[static_cast<std::size_t>(i % 3)];
    const Primitive& b = shapes[static_cast<std::size_t>((i / 3) % 3)];
    const Pose pa = randomPose(rng), pb = randomPose(rng);
    const double ra = rounding(rng), rb = i % 2 ? rounding(rng) : 0.0;
    const double d = collision_detail::distance(a, pa, b, pb);
    if (d < 1e-3 || std::abs(d - ra - rb) < 1e-4) continue;  // touching: outside both routines' tolerance
    PlacedPrimitive placed_a, placed_b;
    collision_detail::place(a, pa, placed_a, ra);
    collision_detail::place(b, pb, placed_b, rb);
    const bool hit = collision_detail::intersect(placed_a, placed_b);
    EXPECT_EQ(hit, d < ra + rb) << "pair " << i << ": distance " << d << ", roundings " << ra << " + " << rb;
    ++compared;
    hits += hit;
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(hits, 200);
  EXPECT_LT(hits, compared - 200);
}

TEST(PrimitiveRounding, KeepsABoxCornerRoundWhereTheInflatedBoxReachesFarther) {
  const Primitive box{Geometry::Type::Box, Eigen::Vector3d(0.02, 0.4, 1.2)};  // the seed's wall
  const Primitive probe{Geometry::Type::Sphere, Eigen::Vector3d(1e-4, 0, 0)};
  // A point 10 mm from the box's corner, along its diagonal.
  const Eigen::Vector3d corner = 0.5 * box.size;
  const Eigen::Vector3d point = corner + 0.01 * Eigen::Vector3d(1, 1, 1).normalized();
  PlacedPrimitive at_point;
  collision_detail::place(probe, Pose(Eigen::Translation3d(point)), at_point);
  const auto hits = [&](const Primitive& shape, double rounding) {
    PlacedPrimitive placed;
    collision_detail::place(shape, Pose::Identity(), placed, rounding);
    return collision_detail::intersect(placed, at_point);
  };
  EXPECT_FALSE(hits(box, 0.0098));
  EXPECT_TRUE(hits(box, 0.0102));
  // Inflated by 6.5 mm the box already covers it (its corner moves 6.5 sqrt(3) = 11.3 mm along the diagonal).
  EXPECT_TRUE(hits(collision_detail::inflated(box, 0.0065), 0.0));
}

}  // namespace
