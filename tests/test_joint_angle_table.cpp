// The joint-angle tables of the sphere checker (src/collision/joint_angle_table.h): which self pairs one joint
// alone turns, that a cell the table calls apart is apart wherever the FCL checker looks in it (at random
// configurations, all six joints drawn), that the table is tight (only cells near contact are left to the
// spheres), that its cells wrap with the turns of the joint, and that the FCL checker leaves out the pairs a
// table proves never near.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>

#include "../src/collision/joint_angle_table.h"
#include "../src/collision/robot_shapes.h"
#include "test_collision_support.h"

namespace puma_blocks {
namespace {

using checker_detail::JointAngleTable;
using checker_detail::MovingShape;
using checker_detail::PairMotion;

// The `index`-th collision shape of a link, as the checker carries it (every Puma link with a shape has a joint,
// so its frame is its own).
MovingShape shapeOf(const std::string& link, std::size_t index = 0) {
  const RobotModel& robot = *test::puma();
  const int l = robot.linkIndex(link);
  std::size_t seen = 0;
  for (const collision_detail::RobotShape& r : collision_detail::robotShapes(robot)) {
    if (r.link != l || seen++ != index) continue;
    MovingShape m;
    m.name = link;
    m.link = m.frame = l;
    m.primitive = r.primitive;
    m.origin = r.origin;
    m.joints = collision_detail::movingJoints(robot, l);
    return m;
  }
  ADD_FAILURE() << "no shape " << index << " on " << link;
  return {};
}

TEST(JointAngleTable, WristPairsTurnedByOneJoint) {
  const RobotModel& robot = *test::puma();
  // The tool disc spins about joint 6's axis: against the wrist housing only joint 5 turns it.
  PairMotion m = checker_detail::pairMotion(robot, shapeOf("link4"), shapeOf("link6"));
  EXPECT_EQ(m.kind, PairMotion::Kind::OneJoint);
  EXPECT_EQ(m.joint, 4);
  // Either order.
  EXPECT_EQ(checker_detail::pairMotion(robot, shapeOf("link6"), shapeOf("link4")).joint, 4);
  // The wrist cylinder lies along joint 5's axis: against the forearm only joint 4 turns it.
  m = checker_detail::pairMotion(robot, shapeOf("link3", 1), shapeOf("link5"));
  EXPECT_EQ(m.kind, PairMotion::Kind::OneJoint);
  EXPECT_EQ(m.joint, 3);
  // The disc against the forearm: joints 4 and 5.
  EXPECT_EQ(checker_detail::pairMotion(robot, shapeOf("link3", 1), shapeOf("link6")).kind, PairMotion::Kind::Several);
  // The gripper's box is no cylinder: joints 5 and 6 both turn it against the housing.
  EXPECT_EQ(checker_detail::pairMotion(robot, shapeOf("link4"), shapeOf("gripper")).kind, PairMotion::Kind::Several);
  // One link's two shapes never move apart.
  EXPECT_EQ(checker_detail::pairMotion(robot, shapeOf("link3", 0), shapeOf("link3", 1)).kind, PairMotion::Kind::Fixed);
}

TEST(JointAngleTable, CellsWrapWithTheTurns) {
  constexpr double kPi = 3.14159265358979323846;
  EXPECT_EQ(JointAngleTable::cell(0.0), JointAngleTable::kCells / 2);
  EXPECT_EQ(JointAngleTable::cell(-kPi + 1e-9), 0u);
  EXPECT_EQ(JointAngleTable::cell(kPi - 1e-9), JointAngleTable::kCells - 1);
  EXPECT_LT(JointAngleTable::cell(1e4), JointAngleTable::kCells);
  EXPECT_LT(JointAngleTable::cell(-1e4), JointAngleTable::kCells);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const double width = 2.0 * kPi / JointAngleTable::kCells;
  std::size_t moved = 0;
  for (int i = 0; i < 10000; ++i) {
    const double q = angle(rng);
    const std::uint32_t c = JointAngleTable::cell(q);
    EXPECT_LE(-kPi + c * width, q + 1e-12);
    EXPECT_GE(-kPi + (c + 1) * width, q - 1e-12);
    for (const int turns : {-1000, -3, 1, 2, 1000}) {
      // A turn added moves q by up to 1e-12 rad in double precision: the cell may change only at a cell's end.
      const std::uint32_t d = JointAngleTable::cell(q + turns * 2.0 * kPi);
      if (d != c) {
        ++moved;
        EXPECT_LT(std::abs(std::remainder(q + kPi, width)), 1e-9) << q;
      }
    }
  }
  EXPECT_LT(moved, 10u);
}

// Over random configurations of the whole arm, the FCL checker never reports the pair where the table calls
// its cell apart; and the table calls apart every angle that is clear of contact by more than a few cells.
void checkTable(const std::string& proximal, std::size_t proximal_index, const std::string& distal,
                double self_padding) {
  const RobotModel& robot = *test::puma();
  const MovingShape a = shapeOf(proximal, proximal_index), b = shapeOf(distal);
  const PairMotion motion = checker_detail::pairMotion(robot, a, b);
  ASSERT_EQ(motion.kind, PairMotion::Kind::OneJoint);
  const double clearance = self_padding + 5e-5;
  const auto start = std::chrono::steady_clock::now();
  const auto table = checker_detail::jointAngleTable(robot, a, b, motion.joint, clearance);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(checker_detail::jointAngleTable(robot, a, b, motion.joint, clearance), table) << "kept for the process";
  std::size_t apart = 0;
  for (const std::uint8_t c : table->apart) apart += c;

  const Scenario s = test::seedFiveBlockScene();
  CollisionOptions options;
  options.padding = 0.0;
  options.self_padding = self_padding;
  const CollisionChecker checker(test::puma(), s, WorldState::initial(s), test::shippedMatrix(), options);
  std::mt19937_64 rng(11);
  std::size_t reported = 0, wrong = 0, clear = 0, clear_missed = 0;
  const double slack = 2e-3;  // a few cells' sweep of the farthest point (well under 0.5 m from the axis)
  for (int i = 0; i < 20000; ++i) {
    const JointVector q = test::randomConfiguration(robot, rng);
    const bool table_apart = table->apart[JointAngleTable::cell(q[static_cast<std::size_t>(motion.joint)])];
    bool pair_reported = false;
    for (const CollisionPair& p : checker.report(q).pairs)
      pair_reported |= (p.first == proximal && p.second == distal) || (p.first == distal && p.second == proximal);
    reported += pair_reported;
    if (pair_reported && table_apart) {
      ++wrong;
      ADD_FAILURE() << proximal << " / " << distal << ": the table calls apart a pair FCL reports";
    }
    LinkPoses poses;
    computeLinkPoses(robot, q, poses);
    const double d = collision_detail::distance(a.primitive, Pose(poses.pose[a.frame] * a.origin), b.primitive,
                                                Pose(poses.pose[b.frame] * b.origin));
    if (d > clearance + slack) {
      ++clear;
      clear_missed += !table_apart;
    }
  }
  std::printf("%s / %s, self padding %.3f: joint %d, %zu of %u cells apart, %zu distances, %.2f ms; FCL reported "
              "the pair at %zu of 20000 states; %zu of %zu clear states left to the spheres\n",
              proximal.c_str(), distal.c_str(), self_padding, motion.joint + 1, apart, JointAngleTable::kCells,
              table->evaluations, ms, reported, clear_missed, clear);
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(clear_missed, 0u);
}

TEST(JointAngleTable, DiscAgainstWristHousing) {
  checkTable("link4", 0, "link6", 0.0);
  checkTable("link4", 0, "link6", 0.01);
}

TEST(JointAngleTable, WristAgainstForearm) {
  checkTable("link3", 1, "link5", 0.0);
  checkTable("link3", 1, "link5", 0.01);
}

// The FCL checker leaves the wrist cylinder against the forearm out where the table proves them apart (6.8 mm
// apart whatever joint 4 does), and keeps it with a self padding that brings them within reach of each other.
TEST(JointAngleTable, PairsNeverNearAreLeftOutOfTheChecker) {
  const Scenario s = test::seedFiveBlockScene();
  const auto tested = [&](double self_padding) {
    CollisionOptions options;
    options.self_padding = self_padding;
    const CollisionChecker checker(test::puma(), s, WorldState::initial(s), test::shippedMatrix(), options);
    bool wrist = false, disc = false;
    for (const PrimitivePair& p : checker.narrowPhasePairs(JointVector{}, CollisionChecker::PairSelection::All)) {
      wrist |= p.first_name == "link3" && p.second_name == "link5";
      disc |= p.first_name == "link4" && p.second_name == "link6";
    }
    return std::make_pair(wrist, disc);
  };
  EXPECT_EQ(tested(0.0), std::make_pair(false, true));  // the disc does reach the housing
  EXPECT_EQ(tested(0.005), std::make_pair(false, true));
  EXPECT_EQ(tested(0.01), std::make_pair(true, true));
}

}  // namespace
}  // namespace puma_blocks
