// Placing a primitive for the narrow phase turns its rotation matrix into libccd's quaternion with our own
// conversion (a branch-free Shepperd method, collision_detail::place). These tests check the placed shape is
// where the pose says, for the rotations where a conversion goes wrong: the identity, half turns (the
// quaternion's w is 0 and another component carries it), quarter turns, rotations just short of a half
// turn, and random ones. A placed box must contain tiny spheres just inside each of its corners and face
// centres, and miss ones just outside: a wrong sign or a swapped axis moves a corner by centimetres.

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

std::vector<Eigen::Matrix3d> hardRotations() {
  std::vector<Eigen::Matrix3d> out{Eigen::Matrix3d::Identity()};
  const std::vector<Eigen::Vector3d> axes{
      Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
      Eigen::Vector3d(1, 1, 0).normalized(), Eigen::Vector3d(0, 1, -1).normalized(),
      Eigen::Vector3d(-1, 0, 1).normalized(), Eigen::Vector3d(1, -2, 3).normalized()};
  for (const Eigen::Vector3d& axis : axes)
    for (const double angle : {M_PI, M_PI / 2, -M_PI / 2, M_PI - 1e-9, M_PI - 1e-3, 1e-9})
      out.push_back(Eigen::AngleAxisd(angle, axis).toRotationMatrix());
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 200; ++i)
    out.push_back(Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix());
  return out;
}

bool touches(const PlacedPrimitive& box, const Eigen::Vector3d& point) {
  PlacedPrimitive probe;
  collision_detail::place(Primitive{Geometry::Type::Sphere, Eigen::Vector3d(1e-4, 0, 0)}, Eigen::Matrix3d::Identity(),
                          point, probe);
  return collision_detail::intersect(box, probe);
}

TEST(PrimitivePlacement, APlacedBoxIsWhereItsRotationAndCentreSay) {
  const Primitive box{Geometry::Type::Box, Eigen::Vector3d(0.3, 0.12, 0.05)};
  const Eigen::Vector3d half = 0.5 * box.size;
  const Eigen::Vector3d centre(0.4, -0.2, 0.7);
  std::vector<Eigen::Vector3d> directions;  // the 8 corners and 6 face centres, in the box's frame
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        const int nonzero = (x != 0) + (y != 0) + (z != 0);
        if (nonzero == 3 || nonzero == 1) directions.emplace_back(x, y, z);
      }
  for (const Eigen::Matrix3d& r : hardRotations()) {
    PlacedPrimitive placed;
    collision_detail::place(box, r, centre, placed);
    for (const Eigen::Vector3d& d : directions) {
      const Eigen::Vector3d local = d.cwiseProduct(half);
      EXPECT_TRUE(touches(placed, centre + r * (0.98 * local))) << "inside\n" << r << "\nat " << d.transpose();
      EXPECT_FALSE(touches(placed, centre + r * (1.02 * local + d.normalized() * 2e-3)))
          << "outside\n" << r << "\nat " << d.transpose();
    }
  }
}

// The pose overload and the rotation-and-centre one place a shape alike, and both agree with fcl::collide
// (which converts the pose with Eigen) on pairs well clear of touching.
TEST(PrimitivePlacement, AgreesWithFclCollideOnRandomPairs) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> offset(-0.25, 0.25);
  const Primitive box{Geometry::Type::Box, Eigen::Vector3d(0.3, 0.1, 0.08)};
  const Primitive cylinder{Geometry::Type::Cylinder, Eigen::Vector3d(0.05, 0.3, 0)};
  const std::vector<Eigen::Matrix3d> rotations = hardRotations();
  int compared = 0, hits = 0;
  for (std::size_t i = 0; i < rotations.size(); ++i) {
    Pose pa = Pose::Identity(), pb = Pose::Identity();
    pa.linear() = rotations[i];
    pb.linear() = rotations[(i * 7 + 3) % rotations.size()];
    pb.translation() = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    if (std::abs(collision_detail::distance(box, pa, cylinder, pb)) < 1e-4) continue;
    PlacedPrimitive a, b, b_pose;
    collision_detail::place(box, pa.linear(), pa.translation(), a);
    collision_detail::place(cylinder, pb.linear(), pb.translation(), b);
    collision_detail::place(cylinder, pb, b_pose);
    const bool hit = collision_detail::intersect(a, b);
    EXPECT_EQ(hit, collision_detail::collideReference(box, pa, cylinder, pb)) << i;
    EXPECT_EQ(hit, collision_detail::intersect(a, b_pose)) << i;
    ++compared;
    hits += hit;
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(hits, 20);
  EXPECT_LT(hits, compared - 20);
}

}  // namespace
