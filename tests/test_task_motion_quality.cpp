// What a cell integrator checks in a solved task's written files: the tool moves straight up and down over the
// last and first 5 cm at every grasp and release, the arm is at rest there, the margin is kept, the motion is
// no faster than its rest-to-rest bound; and blends that would clip the wall are caught and rounded less.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "planning_queries.h"
#include "puma_blocks/io/solution_writer.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/task/blend_repair.h"
#include "puma_blocks/task/trajectory_recheck.h"
#include "puma_blocks/trajectory/rest_to_rest_bound.h"
#include "test_collision_support.h"
#include "test_task_support.h"

namespace puma_blocks {
namespace {

using test::Fixture;
using test::load;

JointVector jointsOf(const nlohmann::json& array) {
  JointVector q{};
  for (std::size_t j = 0; j < kDof; ++j) q[j] = array.at(j).get<double>();
  return q;
}

// Solves `name` and reads back the solution.json it writes.
nlohmann::json solveAndRead(Fixture& f, const std::string& name) {
  f.options.timing.dt = 0.004;  // dense enough to see the straight lines
  const TaskResult r = solveTask(f.robot, f.scenario, f.matrix, f.options);
  EXPECT_TRUE(r.solved) << r.failure;
  // Per test and process: ctest runs the tests of one scene side by side.
  std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::replace(test.begin(), test.end(), '/', '_');  // a parameterised test's name ends in "/0"
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("motion-quality-" + name + "-" + test + "-" + std::to_string(::getpid())))
                              .string();
  writeSolution(dir, *f.robot, f.scenario, f.options, r);
  std::ifstream in(dir + "/solution.json");
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove_all(dir);
  return nlohmann::json::parse(text.str());
}

class WrittenMotion : public ::testing::TestWithParam<const char*> {};

// A scene's name, or "NAME+polish": solved with 400 timings of polish a transfer (TaskOptions::polish), whose
// transfers run into the tool lines at other angles.
Fixture loadCase(const std::string& name) {
  const std::string suffix = "+polish";
  const bool polish = name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  Fixture f = load(polish ? name.substr(0, name.size() - suffix.size()) : name);
  if (polish) f.options.polish = 400;
  return f;
}

TEST_P(WrittenMotion, ToolLinesAreStraightAndTheArmRestsAtEveryGraspAndRelease) {
  Fixture f = loadCase(GetParam());
  const nlohmann::json j = solveAndRead(f, GetParam());
  const nlohmann::json& points = j.at("trajectory").at("points");
  const Pose base = f.scenario.basePose();
  auto toolAt = [&](std::size_t k) -> Eigen::Vector3d { return (base * toolPose(*f.robot, jointsOf(points[k].at("q")))).translation(); };
  ASSERT_FALSE(j.at("events").empty());
  for (const nlohmann::json& event : j.at("events")) {
    const double te = event.at("t").get<double>();
    std::size_t k = 0;
    while (k < points.size() && points[k].at("t").get<double>() < te - 1e-9) ++k;
    ASSERT_LT(k, points.size());
    ASSERT_NEAR(points[k].at("t").get<double>(), te, 1e-9) << "the grasp or release is a sample";
    for (double v : points[k].at("qd")) EXPECT_EQ(v, 0.0) << "not at rest at t = " << te;
    const Eigen::Vector3d grasp = toolAt(k);
    // The tool point is the block's centre when it closes or opens.
    const nlohmann::json& at = event.at("position");
    const Eigen::Vector3d centre(at[0].get<double>(), at[1].get<double>(), at[2].get<double>());
    EXPECT_LT((grasp - centre).norm(), 1e-6);
    // Both ways from the event, while the tool is within 5 cm above the grasp point: within 2 mm of its vertical.
    std::size_t checked = 0;
    for (int direction : {-1, 1}) {
      for (long i = static_cast<long>(k);; i += direction) {
        if (i < 0 || i >= static_cast<long>(points.size())) break;
        const Eigen::Vector3d tool = toolAt(static_cast<std::size_t>(i));
        if (tool.z() - grasp.z() > 0.05) break;
        EXPECT_LT((tool - grasp).head<2>().norm(), 0.002) << "t = " << points[i].at("t") << ", event at " << te;
        ++checked;
      }
    }
    EXPECT_GT(checked, 20u) << "too few samples on the straight line at t = " << te;
  }
}

// Distance from p to the segment [a, b].
double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

// A side grasp's straight motions are a level line along the tool's axis and a short vertical one at the block
// (TaskOptions::set_down_height). The straight zone is 5 cm of tool travel from the grasp along both: within it the
// tool keeps within 2 mm of them (the blends beyond it may leave them).
TEST(WrittenSideGraspMotion, ToolLinesAreStraightOverTheFiveCentimetresNearestEachSideGrasp) {
  Fixture f = load("ten-block-tower");
  const nlohmann::json j = solveAndRead(f, "ten-block-tower");
  const nlohmann::json& points = j.at("trajectory").at("points");
  const Pose base = f.scenario.basePose();
  const auto toolAt = [&](std::size_t k) { return base * toolPose(*f.robot, jointsOf(points[k].at("q"))); };
  const double lift = f.options.set_down_height, reach = f.options.approach_height;
  int side_events = 0;
  for (const nlohmann::json& event : j.at("events")) {
    const double te = event.at("t").get<double>();
    const nlohmann::json* move = nullptr;
    for (const nlohmann::json& m : j.at("moves"))
      if (m.at("t_start").get<double>() <= te && te <= m.at("t_end").get<double>()) move = &m;
    ASSERT_NE(move, nullptr) << "event at " << te;
    if (move->at("grasp").get<std::string>() != "side") continue;
    ++side_events;
    std::size_t k = 0;
    while (k < points.size() && points[k].at("t").get<double>() < te - 1e-9) ++k;
    ASSERT_LT(k, points.size());
    const Pose grasp = toolAt(k);
    const Eigen::Vector3d g = grasp.translation(), axis = grasp.linear().col(2), up = Eigen::Vector3d::UnitZ();
    ASSERT_LT(std::abs(axis.z()), 1e-6) << "a side grasp's tool is level";
    // The lines this grasp can use: level at the block or `lift` above it, and the vertical between the two.
    const auto offLines = [&](const Eigen::Vector3d& p) {
      return std::min({segmentDistance(p, g, g + lift * up), segmentDistance(p, g, g - reach * axis),
                       segmentDistance(p, g + lift * up, g + lift * up - reach * axis)});
    };
    std::size_t checked = 0;
    for (int direction : {-1, 1}) {
      double travelled = 0.0;
      Eigen::Vector3d previous = g;
      for (long i = static_cast<long>(k); i >= 0 && i < static_cast<long>(points.size()); i += direction) {
        const Eigen::Vector3d tool = toolAt(static_cast<std::size_t>(i)).translation();
        travelled += (tool - previous).norm();
        previous = tool;
        if (travelled > 0.05) break;
        EXPECT_LT(offLines(tool), 0.002) << "t = " << points[i].at("t") << ", side grasp at " << te;
        ++checked;
      }
    }
    EXPECT_GT(checked, 20u) << "too few samples on the straight lines at t = " << te;
  }
  // The ninth and tenth blocks of the tower under the shelf: picked and placed from the side (SideGraspTasks).
  EXPECT_GE(side_events, 2);
}

TEST_P(WrittenMotion, KeepsTheMarginAndIsNoFasterThanEitherLowerBound) {
  Fixture f = loadCase(GetParam());
  const nlohmann::json j = solveAndRead(f, GetParam());
  EXPECT_GE(j.at("min_clearance_m").get<double>(), f.options.margin - 0.5 * f.options.check_step);
  const nlohmann::json& trajectory = j.at("trajectory");
  const double duration = trajectory.at("duration_s").get<double>(), bound = trajectory.at("lower_bound_s").get<double>();
  EXPECT_GT(bound, 0.0);
  EXPECT_GE(duration, bound);
  EXPECT_NEAR(trajectory.at("ratio").get<double>(), duration / bound, 1e-12);
  // The zoned bound is sharper (joint 1 stands still on the vertical tool lines) and still a bound.
  const double zoned = trajectory.at("zone_bound_s").get<double>();
  EXPECT_GT(zoned, bound);
  EXPECT_GE(duration, zoned);
  EXPECT_NEAR(trajectory.at("zone_ratio").get<double>(), duration / zoned, 1e-12);
  // The moves and the return home split the motion and the bounds between them.
  double moves = trajectory.at("home").at("duration_s").get<double>();
  double bounds = trajectory.at("home").at("lower_bound_s").get<double>();
  double zoned_bounds = trajectory.at("home").at("zone_bound_s").get<double>();
  for (const nlohmann::json& move : j.at("moves")) {
    moves += move.at("duration_s").get<double>();
    bounds += move.at("lower_bound_s").get<double>();
    zoned_bounds += move.at("zone_bound_s").get<double>();
    EXPECT_GE(move.at("duration_s").get<double>(), move.at("zone_bound_s").get<double>());
    EXPECT_GE(move.at("zone_bound_s").get<double>(), move.at("lower_bound_s").get<double>());
    for (const nlohmann::json& motion : move.at("motions")) {
      EXPECT_GE(motion.at("joint_length_rad").get<double>(), 0.0);
      EXPECT_GE(motion.at("tool_length_m").get<double>(), 0.0);
    }
  }
  EXPECT_NEAR(moves, duration, 1e-9);
  EXPECT_NEAR(bounds, bound, 1e-9);
  EXPECT_NEAR(zoned_bounds, zoned, 1e-9);
}

TEST(StopTiming, KeepsTheRestToRestTimingForComparisonAndIsSlower) {
  Fixture blend = load("seed-3-scattered");
  Fixture stop = load("seed-3-scattered");
  stop.options.timing.blend = false;
  const TaskResult b = solveTask(blend.robot, blend.scenario, blend.matrix, blend.options);
  const TaskResult s = solveTask(stop.robot, stop.scenario, stop.matrix, stop.options);
  ASSERT_TRUE(b.solved && s.solved) << b.failure << s.failure;
  test::expectTrajectorySound(stop, s);
  test::expectTrajectorySound(blend, b);
  // Stopping, every motion is a span of its own (and a polyline transfer one per segment); blended, the arm
  // rests only at the start, the grasps and releases, and the end.
  std::size_t motions = 0;
  for (const MoveRecord& m : s.moves) motions += m.motions.size();
  EXPECT_GE(s.trajectory.spans.size(), motions);
  EXPECT_EQ(b.trajectory.spans.size(), 2 * b.moves.size() + 1);
  EXPECT_LT(b.duration_s, 0.8 * s.duration_s);
  EXPECT_NEAR(b.bound_s, s.bound_s, 1e-9) << "the same plan, the same rests";
}

// Across the wall the nearest grasps' arm must draw in round the wall's end, where the other shoulder swings over
// it; comparing both arms shortens the motion of the one-stack scene (by 6.4 % over these seeds: 130.5 s against
// 122.1 s of motion; beside the wall, where it did before the 10 cm approach, it now gains on seed 1 only).
TEST(CompareArms, KeepsTheFasterArmAndStaysSound) {
  double nearest = 0.0, compared = 0.0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Fixture f = load("seed-4-one-stack");
    f.options.plan.seed = seed;
    const TaskResult a = solveTask(f.robot, f.scenario, f.matrix, f.options);
    f.options.compare_arms = true;
    const TaskResult b = solveTask(f.robot, f.scenario, f.matrix, f.options);
    ASSERT_TRUE(a.solved && b.solved) << a.failure << b.failure;
    test::expectTrajectorySound(f, b);
    EXPECT_EQ(b.moves.size(), a.moves.size());
    nearest += a.duration_s;
    compared += b.duration_s;
  }
  EXPECT_LT(compared, 0.95 * nearest);
}

TEST(PlannerOnly, PlansEveryTransferWithTheNamedPlanner) {
  Fixture f = load("seed-3-scattered");
  const TaskResult shortcut = solveTask(f.robot, f.scenario, f.matrix, f.options);
  f.options.planner_only = true;
  const TaskResult planned = solveTask(f.robot, f.scenario, f.matrix, f.options);
  ASSERT_TRUE(shortcut.solved && planned.solved) << shortcut.failure << planned.failure;
  int others = 0;
  for (const MoveRecord& m : shortcut.moves)
    for (const MotionRecord& x : m.motions)
      others += x.method == MotionMethod::Direct || x.method == MotionMethod::ViaPoint;
  EXPECT_GT(others, 0) << "the default tries the straight motion and via points first";
  for (const MoveRecord& m : planned.moves)
    for (const MotionRecord& x : m.motions) {
      if (!isToolLine(x.kind)) {
        EXPECT_EQ(x.method, MotionMethod::Planner) << m.index << " " << toString(x.kind);
      }
    }
}

INSTANTIATE_TEST_SUITE_P(SeedScenes, WrittenMotion,
                         ::testing::Values("seed-3-scattered", "seed-4-one-stack", "seed-5-two-stacks",
                                           "seed-5-two-stacks+polish"));

TEST(BlendRepair, ABlendThatClipsTheWallIsCaughtAndRoundedLess) {
  const auto checker = std::make_shared<const CollisionChecker>(test::seedSceneChecker(0.0, false));
  const PlanResult path = testing_support::roundTheWall(checker);
  ASSERT_TRUE(path.solved()) << path.message;
  ASSERT_GE(path.waypoints.size(), 3u) << "a path round the wall has corners";
  for (std::size_t i = 1; i < path.waypoints.size(); ++i)
    ASSERT_TRUE(straightMotionValid(*checker, path.waypoints[i - 1], path.waypoints[i], 0.001));
  TimingOptions timing;
  timing.blend = true;
  timing.max_deviation = 1.5;  // far larger than the room the wall leaves
  const KinematicLimits limits = loadKinematicLimits(defaultLimitsPath());
  RecheckOptions recheck;
  recheck.check_step = 0.001;
  recheck.acceleration = limits.accelerationLimits();
  auto collisions = [&](const Trajectory& t, const std::vector<int>& = {}) {
    std::vector<double> times;
    const RecheckResult r = recheckTrajectory(*checker, t, 0.0, t.duration(), recheck);
    if (!r.valid) times.push_back(r.t);
    return times;
  };
  std::vector<PathSegment> unrepaired = polylineSegments(path.waypoints);
  ASSERT_FALSE(collisions(timeParameterize(unrepaired, limits, timing)).empty())
      << "the constructed blend does not reach the wall: the test proves nothing";
  std::vector<PathSegment> segments = polylineSegments(path.waypoints);
  const BlendRepair repaired = timeWithBlendRepair(segments, limits, timing, collisions);
  EXPECT_TRUE(repaired.collisions.empty());
  EXPECT_GT(repaired.reduced, 0);
  // An independent look: every state of the executed path, 0.5 mm of joint motion apart, is free.
  for (const JointVector& q : samplePath(repaired.trajectory, 0.0005)) ASSERT_TRUE(checker->isValid(q));

  // Handed each round unsampled, a check that samples what it looks at itself repairs the same corners into the
  // same trajectory, sampled whole once at the end.
  auto unsampled_collisions = [&](const Trajectory& t, const std::vector<int>& changed) {
    EXPECT_TRUE(t.points.empty());
    return collisions(sampleWindow(t, timing.dt, 0.0, t.path->duration()), changed);
  };
  std::vector<PathSegment> lazily = polylineSegments(path.waypoints);
  const BlendRepair lazy = timeWithBlendRepair(lazily, limits, timing, unsampled_collisions, 64, nullptr, true);
  EXPECT_EQ(lazy.reduced, repaired.reduced);
  EXPECT_EQ(lazy.rounds, repaired.rounds);
  ASSERT_EQ(lazy.trajectory.points.size(), repaired.trajectory.points.size());
  for (std::size_t i = 0; i < lazy.trajectory.points.size(); ++i) {
    ASSERT_EQ(lazy.trajectory.points[i].t, repaired.trajectory.points[i].t) << i;
    ASSERT_EQ(lazy.trajectory.points[i].q, repaired.trajectory.points[i].q) << i;
  }
}

}  // namespace
}  // namespace puma_blocks
