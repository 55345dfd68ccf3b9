// Regression scenes, one a failure kind seen on cluttered tables (benchmarks/clutter_scenes.py, seed 1: scenes 3, 7,
// 31 and 41 of 72, scenes 106 and 108 of 200; seeds 27 and 28: scenes 23 and 58 of 200). Each once failed with top-down grasps and the fewest moves alone; each is now
// built, correctly, in the moves the test names, with the grasp kind that made it possible. With top-down grasps
// only, the same scene still fails where it did, naming the block: the grasps, not a change of scene, solve it.

#include <gtest/gtest.h>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "puma_blocks/scenario/scenario.h"
#include "test_task_support.h"

namespace puma_blocks {
namespace {

using test::Fixture;
using test::load;

struct RegressionScene {
  std::string name;
  bool obstacles;                   // the seed's wall and shelf
  std::vector<std::string> blocks;  // "name x y z"
  std::string tower;                // the goal, bottom to top, comma separated
  std::string block;                // the block that failed with top-down grasps only
  std::string kind;                 // the grasp it is now moved with ("" when it is not the point)
  int extra_moves;                  // beyond the fewest
  std::string solved_by;            // the start of the recovery's try that solves it ("" when the first does)
  std::string top_down_block = "";  // where top-down grasps alone fail first, if not at `block`
};

void PrintTo(const RegressionScene& s, std::ostream* os) { *os << s.name; }

Scenario sceneOf(const RegressionScene& r) {
  std::string yaml = "name: " + r.name + "\n" +
                     "robot: {urdf: puma560/puma560.urdf, base: [0.0, 0.0, 0.371], start_deg: [0, 90, -90, 0, 0, 0]}\n"
                     "table: {center: [0.0, 0.7, -0.01], size: [1.0, 0.4, 0.02]}\n";
  if (r.obstacles)
    yaml +=
        "obstacles:\n"
        "  - {name: wall, box: {center: [0.0, 0.7, 0.6], size: [0.02, 0.4, 1.2]}}\n"
        "  - {name: shelf, box: {center: [0.0, 0.7, 0.8], size: [1.0, 0.4, 0.02]}}\n";
  yaml += "blocks:\n  radius: 0.03\n  height: 0.06\n  items:\n";
  for (const std::string& b : r.blocks) {
    std::istringstream in(b);
    std::string name, x, y, z;
    in >> name >> x >> y >> z;
    yaml += "    - {name: " + name + ", position: [" + x + ", " + y + ", " + z + "]}\n";
  }
  yaml += "goal: {tower: [" + r.tower + "], at: [-0.25, 0.62]}\n";
  return parseScenario(yaml, r.name, dataPath(""));
}

std::vector<std::string> stack(const std::string& prefix, const std::string& xy, int height) {
  std::vector<std::string> out;
  for (int i = 0; i < height; ++i)
    out.push_back(prefix + std::to_string(i + 1) + " " + xy + " " + std::to_string(0.03 + 0.06 * i));
  return out;
}

std::vector<std::string> joined(std::vector<std::vector<std::string>> parts) {
  std::vector<std::string> out;
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

const RegressionScene kScenes[] = {
    // The top of an eight-high stack at the table's far side, 34 cm under the shelf: out of reach pointing down
    // (its pre-grasp is 10 cm above it), taken at 45 degrees; the next two from the side.
    {"eight-high-under-the-shelf", true, stack("s1b", "0.2202 0.7803", 8),
     "s1b1, s1b3, s1b5, s1b2, s1b6, s1b4, s1b8, s1b7", "s1b8", "angled", 0, ""},
    // A lone block 8.8 cm from a three-high stack: every top-down wrist meets the stack; taken from the side.
    {"bottom-block-beside-a-three-high-neighbour", true,
     joined({stack("s1b", "0.3720 0.6257", 1), stack("s2b", "0.1400 0.7906", 2), stack("s3b", "0.3144 0.7594", 2),
             stack("s4b", "0.2841 0.6223", 3)}),
     "s3b1, s3b2, s1b1, s4b1, s2b2, s2b1, s4b3, s4b2", "s1b1", "side", 0, ""},
    // A block 2 cm from the wall: a top-down wrist (link 5, 9 cm across) or forearm meets the wall, a level one the
    // table; at 45 degrees the wrist centre stands 12 cm farther from the wall.
    {"block-two-centimetres-from-the-wall", true,
     joined({stack("s1b", "0.0606 0.6804", 1), stack("s2b", "0.3431 0.6261", 1), stack("s3b", "0.2759 0.7492", 2),
             stack("s4b", "0.1251 0.5638", 2)}),
     "s2b1, s3b2, s4b2, s1b1, s3b1, s4b1", "s1b1", "angled", 0, ""},
    // A stack at the far corner of the reach (87 cm from the base's axis): pointing down, the straight line leaves
    // the reach or the wrist folds onto the forearm; the middle block is taken from the side (and the bottom one at
    // 45 degrees).
    {"stack-at-the-far-corner", false, joined({stack("s1b", "0.3935 0.6482", 3), stack("s2b", "0.3899 0.7798", 3)}),
     "s2b1, s2b2, s2b3, s1b3, s1b2, s1b1", "s2b2", "side", 0, ""},
    // A block at the far corner 9 cm from a two-high stack: no grasp of any kind is free until the stack's top block
    // is set aside, which the fewest moves do only later (the tower's bottom block goes first). The recovery sets it
    // aside first and plans the rest from there: still the fewest moves.
    {"a-neighbour-set-aside-first", false,
     joined({stack("s1b", "0.3517 0.7123", 2), stack("s2b", "0.2146 0.7589", 1), stack("s3b", "0.1014 0.5973", 2),
             stack("s4b", "0.4104 0.7810", 1)}),
     "s4b1, s3b2, s1b1, s1b2, s2b1, s3b1", "s4b1", "", 0, "setting 's1b2' aside first"},
    // A block at the far corner beside its neighbours, wall and shelf: no order of the fewest moves reaches it, nor
    // does setting its neighbour aside first; the table strategy, one move more, does.
    {"solvable-with-an-extra-move", true,
     joined({stack("s1b", "0.3320 0.7368", 2), stack("s2b", "0.1689 0.6383", 3), stack("s3b", "0.3938 0.7930", 2),
             stack("s4b", "0.3985 0.6460", 1)}),
     "s4b1, s3b1, s2b1, s1b2, s3b2, s1b1, s2b3, s2b2", "s3b1", "", 1, "table strategy", "s3b2"},
    // A block at the second level 13 cm from a five-high stack, wall and shelf (clutter_scenes.py --seed 27, scene
    // 23): no grasp of any kind is free while the stack's three blocks above its level stand, and no other try
    // sets them aside; setting all three aside first does, still in the fewest moves.
    {"three-neighbours-set-aside-last", true,
     joined({stack("s1b", "0.1293 0.7016", 3), stack("s2b", "0.1981 0.5942", 5)}),
     "s1b1, s2b1, s2b2, s2b4, s1b2, s1b3, s2b3, s2b5", "s1b2", "", 0,
     "setting 's2b5' and 's2b4' and 's2b3' aside first"},
    // The same beside a six-high stack 11 cm off (--seed 28, scene 58): its top four set aside, two moves beyond the
    // fewest.
    {"four-neighbours-set-aside-last", true,
     joined({stack("s1b", "0.1777 0.6779", 2), stack("s2b", "0.2185 0.5770", 6)}),
     "s1b2, s2b6, s2b5, s2b1, s1b1, s2b2, s2b3, s2b4", "s1b2", "", 2,
     "setting 's2b6' and 's2b5' and 's2b4' and 's2b3' aside first"},
};

class ClutterRegression : public ::testing::TestWithParam<RegressionScene> {};

TEST_P(ClutterRegression, IsBuiltWithTheGraspThatReachesIt) {
  const RegressionScene& scene = GetParam();
  Fixture f = load("seed-5-two-stacks");
  f.scenario = sceneOf(scene);
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(r.solved) << r.failure;
  test::expectTowerBuilt(f, r);
  test::expectTrajectorySound(f, r);
  test::expectBlocksHeldAsReported(f, r);
  EXPECT_EQ(static_cast<int>(r.moves.size()), r.lower_bound + scene.extra_moves);
  if (!scene.kind.empty()) {
    bool found = false;
    for (const MoveRecord& m : r.moves)
      if (m.block == scene.block && m.from == f.scenario.blocks[f.scenario.blockIndex(m.block)].position) {
        EXPECT_EQ(m.grasp, scene.kind) << "the first move of " << scene.block;
        found = true;
        break;
      }
    EXPECT_TRUE(found) << scene.block << " never moved from where it stood";
  }
  if (!scene.solved_by.empty()) {
    // The task as asked was tried first and failed; the report says so and what was tried instead.
    ASSERT_GE(r.attempts.size(), 2u);
    EXPECT_FALSE(r.attempts.front().solved);
    EXPECT_NE(r.attempts.front().failure.find("'" + scene.block + "'"), std::string::npos) << r.attempts.front().failure;
    EXPECT_TRUE(r.attempts.back().solved);
    EXPECT_EQ(r.attempts.back().what.rfind(scene.solved_by, 0), 0u) << r.attempts.back().what;
  } else {
    EXPECT_EQ(r.attempts.size(), 1u) << r.attempts.back().what;
  }
}

TEST_P(ClutterRegression, FailsWithTopDownGraspsAndTheFewestMovesAlone) {
  const RegressionScene& scene = GetParam();
  Fixture f = load("seed-5-two-stacks");
  f.scenario = sceneOf(scene);
  f.options.side_grasps = false;
  f.options.task_time_limit = 0.0;
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_FALSE(r.solved);
  const std::string& block = scene.top_down_block.empty() ? scene.block : scene.top_down_block;
  EXPECT_NE(r.failure.find("top-down grasp of '" + block + "'"), std::string::npos) << r.failure;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ClutterRegression, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<RegressionScene>& info) {
                           std::string name;
                           for (char ch : info.param.name) name += ch == '-' ? '_' : ch;
                           return name;
                         });

}  // namespace
}  // namespace puma_blocks
