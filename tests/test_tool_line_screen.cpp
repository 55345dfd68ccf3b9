// ToolLine::valid screened by the sphere model answers as the exact checker alone, on lines that collide and lines
// that do not: the grasp lines of every block of the seed's five-block scene, top-down and tilted, on scenes where
// the fingers may touch the block (as the task checks them) and where they may not (most descents then collide).

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "puma_blocks/task/pick_place.h"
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

// A top-down grasp's line is travelled in on one scene and back out on another (with the block held, whose reach
// makes that sampling the denser): validThereAndBack samples it once for both and answers as the two checks of
// valid() do, the way out on the reversed line.
TEST(ToolLineScreen, ThereAndBackAnswersAsTheLineInAndItsReverseOut) {
  const test::Fixture f = test::load("seed-5-two-stacks");
  const Pose base = f.scenario.basePose();
  const WorldState world = WorldState::initial(f.scenario);
  CollisionOptions padded;  // wide enough that some lines are free in and not out
  padded.padding = 0.01;
  const double step = f.options.plan.max_step;
  int both = 0, one = 0, neither = 0;
  for (std::size_t b = 0; b < f.scenario.blocks.size(); ++b) {
    // As the task checks them: the fingers may touch the block going in, the held block its support coming out.
    WorldState in = world;
    for (const char* finger : {"finger_left", "finger_right"})
      in.allowed_contacts.push_back({ObjectId{ObjectId::Kind::Link, f.robot->linkIndex(finger)},
                                     ObjectId{ObjectId::Kind::Block, static_cast<int>(b)}});
    WorldState held = world;
    held.held_block = static_cast<int>(b);
    held.held_in_tool = heldInTool(GraspKind::TopDown);
    held.allowed_contacts.push_back({ObjectId{ObjectId::Kind::HeldBlock, 0}, supportOf(f.scenario, world, static_cast<int>(b))});
    const CollisionChecker bare(f.robot, f.scenario, in, f.matrix);
    const CollisionChecker holding(f.robot, f.scenario, held, f.matrix);
    const CollisionChecker holding_wide(f.robot, f.scenario, held, f.matrix, padded);
    const Eigen::Vector3d centre = world.block_positions[b];
    for (const Grasp& g : topDownGrasps(*f.robot, base, centre, f.options.approach_height, f.options.yaw_count,
                                        f.scenario.startConfiguration())) {
      const std::optional<GraspLines> lines = graspLines(*f.robot, g);
      if (!lines) continue;
      ASSERT_EQ(lines->in.size(), 1u);
      const ToolLine& line = lines->in.front();
      for (const auto& [there, back] :
           {std::pair{&bare, &holding}, std::pair{&holding, &bare}, std::pair{&bare, &holding_wide}})
        for (const StateChecker screen : {StateChecker::Fcl, StateChecker::Spheres}) {
          const bool in = line.valid(*there, step, screen), out = line.reversed().valid(*back, step, screen);
          EXPECT_EQ(line.validThereAndBack(*there, *back, step, screen), in && out) << "block " << b;
          (in && out ? both : in || out ? one : neither) += 1;
        }
    }
  }
  std::printf("top-down lines there and back: %d free both ways, %d one way, %d neither\n", both, one, neither);
  EXPECT_GT(both, 20);
  EXPECT_GT(one, 20);
}

}  // namespace
}  // namespace puma_blocks
