// Side grasps: the candidates reproduce their poses through the URDF's forward kinematics, their straight motions
// run where the grasp says (level in, a vertical lift or set-down, level out), the held block sits upright in the
// jaws, and end to end a tower that reaches under the shelf is built with them, the block held where the report says.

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

class SideGrasps : public ::testing::TestWithParam<GraspUse> {};

TEST_P(SideGrasps, ReproduceTheirPosesAndRunStraightWhereTheySay) {
  const Fixture f = load("seed-5-two-stacks");
  const Pose base = f.scenario.basePose();
  // The ninth block of a tower at the destination (under the shelf), and a block on top of a stack.
  for (const Eigen::Vector3d& centre : {Eigen::Vector3d(-0.25, 0.62, 0.51), Eigen::Vector3d(0.25, 0.60, 0.27)}) {
    const std::vector<Grasp> grasps =
        sideGrasps(*f.robot, base, centre, f.options.approach_height, f.options.set_down_height, f.options.yaw_count,
                   f.scenario.startConfiguration(), GetParam());
    ASSERT_FALSE(grasps.empty());
    int with_lines = 0;
    for (const Grasp& g : grasps) {
      EXPECT_EQ(g.kind, GraspKind::Side);
      expectSamePose(urdfToolPose(*f.robot, g.q_above), g.above, 1e-9, "approach pose");
      const Pose contact = base * g.contact;
      // Tool z level, jaws level across it, x straight down; the tool point above the block's centre.
      EXPECT_NEAR(contact.linear().col(2).z(), 0.0, 1e-12);
      EXPECT_NEAR(contact.linear().col(1).z(), 0.0, 1e-12);
      EXPECT_NEAR(contact.linear().col(0).z(), -1.0, 1e-12);
      EXPECT_LT((contact.translation() - (centre + Eigen::Vector3d(0, 0, kSideGraspRise))).norm(), 1e-12);
      // The held block: upright, its centre where the grasp took it.
      const Pose block = contact * heldInTool(GraspKind::Side);
      EXPECT_LT((block.translation() - centre).norm(), 1e-12);
      EXPECT_NEAR(block.linear().col(2).z(), 1.0, 1e-12);

      const std::optional<GraspLines> lines = graspLines(*f.robot, g);
      if (!lines) continue;
      ++with_lines;
      ASSERT_EQ(lines->in.size() + lines->out.size(), 3u);
      expectSamePose(urdfToolPose(*f.robot, lines->in.front().qFrom()), g.above, 1e-9, "in: start");
      expectSamePose(base * urdfToolPose(*f.robot, lines->in.back().qTo()), contact, 1e-6, "in: the grasp");
      EXPECT_EQ(lines->out.front().qFrom(), lines->in.back().qTo());
      // Every line straight at the grasp's orientation; level, or vertical by the set-down height.
      for (const std::vector<ToolLine>* part : {&lines->in, &lines->out})
        for (const ToolLine& line : *part) {
          const Eigen::Vector3d a = (base * urdfToolPose(*f.robot, line.qFrom())).translation();
          const Eigen::Vector3d b = (base * urdfToolPose(*f.robot, line.qTo())).translation();
          const Eigen::Vector3d d = b - a;
          const bool vertical = std::abs(d.z()) > 1e-6;
          if (vertical) {
            EXPECT_NEAR(std::abs(d.z()), f.options.set_down_height, 1e-6);
            EXPECT_LT(d.head<2>().norm(), 1e-6);
          } else {
            EXPECT_NEAR(d.norm(), f.options.approach_height, 1e-6);
          }
          for (double s = 0.0; s <= 1.0; s += 0.125) {
            const Pose p = base * urdfToolPose(*f.robot, line.at(s));
            const Eigen::Vector3d off = p.translation() - a;
            EXPECT_LT((off - off.dot(d.normalized()) * d.normalized()).norm(), 1e-6) << "off the line at s = " << s;
            EXPECT_LT((p.linear() - contact.linear()).norm(), 1e-6) << "turned at s = " << s;
          }
        }
      // A pick lifts before backing out; a place comes in raised and sets the block down.
      const double departure_z = (base * urdfToolPose(*f.robot, lines->departure())).translation().z();
      const double expected = contact.translation().z() + (GetParam() == GraspUse::Pick ? 1.0 : 0.0) * f.options.set_down_height;
      EXPECT_NEAR(departure_z, expected, 1e-6);
    }
    EXPECT_GT(with_lines, 0) << "no side grasp with its lines at " << centre.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Uses, SideGrasps, ::testing::Values(GraspUse::Pick, GraspUse::Place));

TEST(SideGraspTasks, ATowerUnderTheShelfIsBuiltWithSideGraspsHoldingEachBlockWhereTheReportSays) {
  const Fixture f = load("ten-block-tower");
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(r.solved) << r.failure;
  EXPECT_EQ(static_cast<int>(r.moves.size()), r.lower_bound);
  test::expectTowerBuilt(f, r);
  test::expectTrajectorySound(f, r);
  int side = 0;
  const Pose base = f.scenario.basePose();
  for (std::size_t k = 0; k < r.moves.size(); ++k) {
    const MoveRecord& m = r.moves[k];
    ASSERT_TRUE(m.grasp == "top-down" || m.grasp == "side") << m.grasp;
    // At the grasp and the release the tool holds the block as the move's grasp says.
    for (const TaskEvent* e : {&r.events[2 * k], &r.events[2 * k + 1]}) {
      EXPECT_EQ(e->block, m.block);
      const Pose tool = base * urdfToolPose(*f.robot, r.trajectory.at(e->t).q);
      const Eigen::Vector3d& centre = e == &r.events[2 * k] ? m.from : m.to;
      EXPECT_LT((e->position - centre).norm(), 1e-9);
      const Pose held = tool * heldInTool(m.grasp == "side" ? GraspKind::Side : GraspKind::TopDown);
      EXPECT_LT((held.translation() - centre).norm(), 1e-6) << "move " << k + 1 << " " << e->kind;
      EXPECT_GT(std::abs(held.linear().col(2).z()), 1.0 - 1e-6) << "move " << k + 1 << ": block not upright";
    }
    side += m.grasp == "side";
  }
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
