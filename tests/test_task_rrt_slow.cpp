// solveTask end to end with OMPL's RRT (single tree) instead of RRTConnect, with a longer time limit per
// motion (20 s, seed 1): the same checks as test_task_solver.cpp, on the seed's three scenes. RRT needs seconds
// for some transfers across the wall: here the one-stack scene takes ~10 s, the scattered one ~38 s (3 moves: a
// 20 s attempt fails before another grasp succeeds) and the two-stack one ~85 s (8 moves). Labelled slow.

#include <gtest/gtest.h>

#include "test_task_support.h"

namespace puma_blocks {
namespace {

void expectRrtSolves(const char* scene) {
  test::Fixture f = test::load(scene, "rrt", 1);
  f.options.plan.time_limit = 20.0;
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(r.solved) << r.failure;
  EXPECT_EQ(static_cast<int>(r.moves.size()), r.lower_bound);
  for (const MoveRecord& m : r.moves) {
    for (const MotionRecord& motion : m.motions) {
      if (motion.kind != MotionKind::TransferToPick && motion.kind != MotionKind::TransferToPlace) continue;
      EXPECT_EQ(motion.planner, "rrt") << toString(motion.kind);
    }
  }
  test::expectTowerBuilt(f, r);
  test::expectTrajectorySound(f, r);
}

TEST(TaskSolverRrt, BuildsTheOneStackTower) { expectRrtSolves("seed-4-one-stack"); }
TEST(TaskSolverRrt, BuildsTheScatteredTower) { expectRrtSolves("seed-3-scattered"); }
TEST(TaskSolverRrt, BuildsTheTwoStackTower) { expectRrtSolves("seed-5-two-stacks"); }

}  // namespace
}  // namespace puma_blocks
