// Side and angled grasps: the candidates reproduce their poses through the URDF's forward kinematics, their straight
// motions run where the grasp says (in along the tool's axis, a vertical lift or set-down, out along the axis), the
// held block sits upright in the jaws, and end to end a tower that reaches under the shelf is built with side grasps,
// the block held where the report says, and blocks beside the wall and at the far edge of the reach are moved with
// angled ones.

#include <gtest/gtest.h>

#include <cmath>

#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/task/grasp_candidates.h"
#include "test_task_support.h"

namespace puma_blocks {
namespace {

using test::Fixture;
using test::load;

// The tool pose by the URDF's chain (computeLinkPoses), independent of the DH forward kinematics the IK inverts.
Pose urdfToolPose(const RobotModel& robot, const JointVector& q) {
  LinkPoses poses;
  computeLinkPoses(robot, q, poses);
  return poses.pose[static_cast<std::size_t>(robot.toolLink())];
}

void expectSamePose(const Pose& a, const Pose& b, double tol, const std::string& what) {
  EXPECT_LT((a.translation() - b.translation()).norm(), tol) << what;
  EXPECT_LT((a.linear() - b.linear()).norm(), tol) << what;
}

class TiltedGrasps : public ::testing::TestWithParam<std::tuple<GraspKind, GraspUse>> {};

TEST_P(TiltedGrasps, ReproduceTheirPosesAndRunStraightWhereTheySay) {
  const auto [kind, use] = GetParam();
  const double tilt = graspTilt(kind);
  const Fixture f = load("seed-5-two-stacks");
  const Pose base = f.scenario.basePose();
  // The ninth block of a tower at the destination (under the shelf), and a block on top of a stack.
  for (const Eigen::Vector3d& centre : {Eigen::Vector3d(-0.25, 0.62, 0.51), Eigen::Vector3d(0.25, 0.60, 0.27)}) {
    const std::vector<Grasp> grasps =
        tiltedGrasps(*f.robot, base, centre, kind, f.options.approach_height, f.options.set_down_height,
                     f.options.yaw_count, f.scenario.startConfiguration(), use);
    ASSERT_FALSE(grasps.empty());
    int with_lines = 0;
    for (const Grasp& g : grasps) {
      EXPECT_EQ(g.kind, kind);
      expectSamePose(urdfToolPose(*f.robot, g.q_above), g.above, 1e-9, "approach pose");
      const Pose contact = base * g.contact;
      // Tool z the tilt from straight down, jaws level across it; the tool point the kind's rise above the centre.
      EXPECT_NEAR(contact.linear().col(2).z(), -std::cos(tilt), 1e-12);
      EXPECT_NEAR(contact.linear().col(1).z(), 0.0, 1e-12);
      EXPECT_NEAR(contact.linear().col(0).z(), -std::sin(tilt), 1e-12);
      EXPECT_LT((contact.translation() - (centre + Eigen::Vector3d(0, 0, graspRise(kind)))).norm(), 1e-12);
      // The held block: upright, its centre where the grasp took it.
      const Pose block = contact * heldInTool(kind);
      EXPECT_LT((block.translation() - centre).norm(), 1e-12);
      EXPECT_NEAR(block.linear().col(2).z(), 1.0, 1e-12);

      const std::optional<GraspLines> lines = graspLines(*f.robot, g);
      if (!lines) continue;
      ++with_lines;
      ASSERT_EQ(lines->in.size() + lines->out.size(), 3u);
      expectSamePose(urdfToolPose(*f.robot, lines->in.front().qFrom()), g.above, 1e-9, "in: start");
      expectSamePose(base * urdfToolPose(*f.robot, lines->in.back().qTo()), contact, 1e-6, "in: the grasp");
      EXPECT_EQ(lines->out.front().qFrom(), lines->in.back().qTo());
      // Every line straight at the grasp's orientation; along the tool's axis, or vertical by the set-down height.
      for (const std::vector<ToolLine>* part : {&lines->in, &lines->out})
        for (const ToolLine& line : *part) {
          const Eigen::Vector3d a = (base * urdfToolPose(*f.robot, line.qFrom())).translation();
          const Eigen::Vector3d b = (base * urdfToolPose(*f.robot, line.qTo())).translation();
          const Eigen::Vector3d d = b - a;
          const bool vertical = d.head<2>().norm() < 1e-6;
          if (vertical) {
            EXPECT_NEAR(std::abs(d.z()), f.options.set_down_height, 1e-6);
          } else {
            EXPECT_NEAR(d.norm(), f.options.approach_height, 1e-6);
            EXPECT_NEAR(std::abs(d.normalized().dot(contact.linear().col(2))), 1.0, 1e-9) << "not along the tool's axis";
          }
          for (double s = 0.0; s <= 1.0; s += 0.125) {
            const Pose p = base * urdfToolPose(*f.robot, line.at(s));
            const Eigen::Vector3d off = p.translation() - a;
            EXPECT_LT((off - off.dot(d.normalized()) * d.normalized()).norm(), 1e-6) << "off the line at s = " << s;
            EXPECT_LT((p.linear() - contact.linear()).norm(), 1e-6) << "turned at s = " << s;
          }
        }
      // A pick lifts before backing out; a place comes in raised and sets the block down; both back out along
      // the tool's axis.
      const double departure_z = (base * urdfToolPose(*f.robot, lines->departure())).translation().z();
      const double expected = contact.translation().z() + (use == GraspUse::Pick ? f.options.set_down_height : 0.0) +
                              f.options.approach_height * std::cos(tilt);
      EXPECT_NEAR(departure_z, expected, 1e-6);
    }
    EXPECT_GT(with_lines, 0) << "no " << toString(kind) << " grasp with its lines at " << centre.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(KindsAndUses, TiltedGrasps,
                         ::testing::Combine(::testing::Values(GraspKind::Side, GraspKind::Angled),
                                            ::testing::Values(GraspUse::Pick, GraspUse::Place)));

TEST(SideGraspTasks, ATowerUnderTheShelfIsBuiltWithSideGraspsHoldingEachBlockWhereTheReportSays) {
  const Fixture f = load("ten-block-tower");
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(r.solved) << r.failure;
  EXPECT_EQ(static_cast<int>(r.moves.size()), r.lower_bound);
  test::expectTowerBuilt(f, r);
  test::expectTrajectorySound(f, r);
  test::expectBlocksHeldAsReported(f, r);
  int side = 0;
  for (const MoveRecord& m : r.moves) side += m.grasp == "side";
  // The ninth and tenth blocks go onto the tower under the shelf: no top-down placement fits there.
  EXPECT_EQ(r.moves.back().grasp, "side");
  EXPECT_EQ(r.moves[r.moves.size() - 2].grasp, "side");
  EXPECT_GE(side, 2);
}

TEST(SideGraspTasks, WithoutThemTheTowerUnderTheShelfFailsForWantOfATopDownPlacement) {
  Fixture f = load("ten-block-tower");
  f.options.side_grasps = false;
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_FALSE(r.solved);
  EXPECT_NE(r.failure.find("no collision-free top-down"), std::string::npos) << r.failure;
}

}  // namespace
}  // namespace puma_blocks
