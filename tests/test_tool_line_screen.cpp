// ToolLine::valid screened by the sphere model answers as the exact checker alone, on lines that collide and lines
// that do not: the grasp lines of every block of the seed's five-block scene, top-down and tilted, on scenes where
// the fingers may touch the block (as the task checks them) and where they may not (most descents then collide).

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "puma_blocks/task/tool_line.h"
#include "test_task_support.h"

namespace puma_blocks {
namespace {

TEST(ToolLineScreen, SpheresFirstGiveTheExactCheckersAnswerOnFreeAndCollidingLines) {
  const test::Fixture f = test::load("seed-5-two-stacks");
  const Pose base = f.scenario.basePose();
  const WorldState world = WorldState::initial(f.scenario);
  CollisionOptions padded;
  padded.padding = 0.005;
  const CollisionChecker bare(f.robot, f.scenario, world, f.matrix);
  const CollisionChecker margin(f.robot, f.scenario, world, f.matrix, padded);
  const double step = f.options.plan.max_step;
  int free = 0, colliding = 0;
  for (std::size_t b = 0; b < f.scenario.blocks.size(); ++b) {
    const Eigen::Vector3d centre = world.block_positions[b];
    std::vector<Grasp> grasps = topDownGrasps(*f.robot, base, centre, f.options.approach_height, f.options.yaw_count,
                                              f.scenario.startConfiguration());
    for (const GraspKind kind : {GraspKind::Side, GraspKind::Angled}) {
      const std::vector<Grasp> tilted =
          tiltedGrasps(*f.robot, base, centre, kind, f.options.approach_height, f.options.set_down_height,
                       f.options.yaw_count, f.scenario.startConfiguration(), GraspUse::Pick);
      grasps.insert(grasps.end(), tilted.begin(), tilted.end());
    }
    for (const Grasp& g : grasps) {
      const std::optional<GraspLines> lines = graspLines(*f.robot, g);
      if (!lines) continue;
      for (const std::vector<ToolLine>* part : {&lines->in, &lines->out})
        for (const ToolLine& line : *part)
          for (const CollisionChecker* checker : {&bare, &margin}) {
            const bool exact = line.valid(*checker, step, StateChecker::Fcl);
            EXPECT_EQ(line.valid(*checker, step, StateChecker::Spheres), exact) << "block " << b;
            (exact ? free : colliding) += 1;
          }
    }
  }
  std::printf("tool lines: %d free, %d colliding\n", free, colliding);
  // Both answers occur often enough for the comparison to mean something.
  EXPECT_GT(free, 50);
  EXPECT_GT(colliding, 50);
}

}  // namespace
}  // namespace puma_blocks
