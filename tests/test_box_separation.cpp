// The collision checker's separating-axis pre-test (boxesApart in src/collision/checker_impl.h), which keeps
// pairs from libccd: over random boxes and cylinders, turned and placed at random near each other, it never
// calls apart a pair libccd finds intersecting (a rounded second shape too, as self pairs test it), and it does
// call apart most of the pairs more than a few centimetres apart.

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
};

void tally(bool apart, bool intersecting, double distance, Tally& t) {
  t.intersecting += intersecting;
  t.wrong += apart && intersecting;
  if (distance > 0.05) {
    ++t.far;
    t.far_apart += apart;
  }
}

TEST(BoxesApart, TurnedAgainstAxisAlignedNeverMissesAnIntersection) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  Tally t;
  for (int i = 0; i < 20000; ++i) {
    const Primitive a = randomPrimitive(rng), b = randomPrimitive(rng);
    const Eigen::Matrix3d ra = randomRotation(rng);
    const Eigen::Vector3d ca(offset(rng), offset(rng), offset(rng)), cb = Eigen::Vector3d::Zero();
    Pose pa = Pose::Identity(), pb = Pose::Identity();
    pa.linear() = ra;
    pa.translation() = ca;
    // The world object's bounds, as the checker keeps them: its box, axis-aligned.
    const Bounds bounds{cb, halfExtent(b)};
    const bool apart = checker_detail::boxesApart(ca, ra, halfExtent(a), bounds);
    collision_detail::PlacedPrimitive xa, xb;
    collision_detail::place(a, pa, xa);
    collision_detail::place(b, pb, xb);
    tally(apart, collision_detail::intersect(xa, xb), collision_detail::distance(a, pa, b, pb), t);
  }
  std::printf("turned against axis-aligned: %zu intersecting; %zu of %zu pairs over 5 cm apart called apart\n",
              t.intersecting, t.far_apart, t.far);
  EXPECT_GT(t.intersecting, 1000u);
  EXPECT_EQ(t.wrong, 0u);
  EXPECT_GT(t.far_apart, t.far * 8 / 10);
}

TEST(BoxesApart, TwoTurnedShapesNeverMissAnIntersectionWithThePadding) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  Tally t;
  for (int i = 0; i < 20000; ++i) {
    const Primitive a = randomPrimitive(rng), b = randomPrimitive(rng);
    const double padding = (i % 3) * 0.01;
    Pose pa = Pose::Identity(), pb = Pose::Identity();
    pa.linear() = randomRotation(rng);
    pb.linear() = randomRotation(rng);
    pa.translation() = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    pb.translation() = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    const bool apart = checker_detail::boxesApart(pa.translation(), pa.linear(), halfExtent(a), pb.translation(),
                                                  pb.linear(), halfExtent(b) + Eigen::Vector3d::Constant(padding));
    collision_detail::PlacedPrimitive xa, xb;
    collision_detail::place(a, pa, xa);
    collision_detail::place(b, pb, xb, padding);  // rounded, as the second shape of a self pair
    tally(apart, collision_detail::intersect(xa, xb), collision_detail::distance(a, pa, b, pb) - padding, t);
  }
  std::printf("two turned shapes: %zu intersecting; %zu of %zu pairs over 5 cm apart called apart\n", t.intersecting,
              t.far_apart, t.far);
  EXPECT_GT(t.intersecting, 1000u);
  EXPECT_EQ(t.wrong, 0u);
  EXPECT_GT(t.far_apart, t.far * 7 / 10);
}

}  // namespace
}  // namespace puma_blocks
