// Property: for random valid scenes (3-5 blocks in random stacks beside the wall, goal tower across it; and cluttered
// tables of 4-8 blocks in stacks up to 8 high, with and without the wall and shelf, moved with every grasp kind), every
// solve reported as solved is collision-free against the world when re-checked far finer than the solver's own
// check, with a check that shares nothing with it (no FCL: points on every link primitive and the held block,
// tested analytically against the table, obstacles and resting blocks), and the blocks end in the goal tower
// (replayed from the attach / detach events, not read from the result's final positions); the random scenes also
// with the polish (`--polish 400`).
//
// Resolution: no point of the arm moves more than 2 mm between checked instants (the solver plans at 5 mm and
// re-checks at 2.5 mm), surface points 3 mm apart. What keeps it cheap (8 scenes in ~17 s here, where testing
// every point against every object took minutes per scene) is exact culling, not sampling less: a part or a
// cluster of its points whose bounding sphere does not reach an object cannot have a point inside it.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/task/task_solver.h"
#include "test_collision_support.h"

namespace {

using namespace puma_blocks;

constexpr int kScenes = 8;
constexpr int kClutteredScenes = 16;
constexpr double kStep = 0.002;          // m: no point moves more than this between re-checked states
constexpr double kReach = 1.3;           // m: farther than any point of the arm or a held block from any joint axis
constexpr double kPointSpacing = 0.003;  // m between surface points
constexpr double kTolerance = 0.002;     // m of penetration allowed (resting contacts, grasp contacts)

// The scene with a goal of every block in one tower at the seed's destination, in a random order.
Scenario withShuffledTower(Scenario s, std::mt19937_64& rng) {
  Goal goal;
  for (const Block& b : s.blocks) goal.tower.push_back(b.name);
  std::shuffle(goal.tower.begin(), goal.tower.end(), rng);
  goal.at = Eigen::Vector2d(-0.25, 0.62);
  s.goal = goal;
  return s;
}

// A scene like the seed's (table, wall, shelf), with 3-5 blocks in 1-3 random stacks on the x > 0 side.
Scenario randomScene(std::mt19937_64& rng, int index) {
  Scenario s = test::seedFiveBlockScene();
  s.name = "random-" + std::to_string(index);
  s.blocks.clear();
  std::vector<Eigen::Vector2d> spots;
  for (double x : {0.12, 0.22, 0.32})
    for (double y : {0.58, 0.68}) spots.emplace_back(x, y);
  std::shuffle(spots.begin(), spots.end(), rng);
  const int n = std::uniform_int_distribution<int>(3, 5)(rng);
  // Enough columns for stacks at most 3 high (with fewer, the draw below would never end).
  const int columns = std::uniform_int_distribution<int>((n + 2) / 3, 3)(rng);
  std::vector<int> heights(static_cast<std::size_t>(columns), 0);
  static const char* names[] = {"red", "green", "blue", "white", "yellow"};
  for (int b = 0; b < n; ++b) {
    // Stacks at most 3 high: the shelf is at z = 0.8.
    int c;
    do c = std::uniform_int_distribution<int>(0, columns - 1)(rng);
    while (heights[static_cast<std::size_t>(c)] >= 3);
    const Eigen::Vector2d& xy = spots[static_cast<std::size_t>(c)];
    const int level = heights[static_cast<std::size_t>(c)]++;
    s.blocks.push_back({names[b], Eigen::Vector3d(xy.x(), xy.y(), s.tableTop() + s.block_height * (0.5 + level))});
  }
  return withShuffledTower(std::move(s), rng);
}

// A cluttered table like the ones benchmarks/clutter_scenes.py generates: 1 to 4 stacks holding 4 to 8 blocks
// (so up to 8 high) anywhere on the blocks' side of the wall, stacks at least 8 cm apart, every other scene without
// the wall and shelf: the scenes that need side and angled grasps and the solver's recovery.
Scenario clutteredScene(std::mt19937_64& rng, int index) {
  Scenario s = test::seedFiveBlockScene();
  s.name = "cluttered-" + std::to_string(index);
  if (index % 2 == 1) s.obstacles.clear();
  s.blocks.clear();
  const int stacks = std::uniform_int_distribution<int>(1, 4)(rng);
  const int total = std::uniform_int_distribution<int>(std::max(4, stacks), 8)(rng);
  std::vector<Eigen::Vector2d> bases;
  while (static_cast<int>(bases.size()) < stacks) {
    const Eigen::Vector2d xy(std::uniform_real_distribution<double>(0.06, 0.42)(rng),
                             std::uniform_real_distribution<double>(0.54, 0.80)(rng));
    if (std::all_of(bases.begin(), bases.end(), [&](const Eigen::Vector2d& b) { return (b - xy).norm() >= 0.08; }))
      bases.push_back(xy);
  }
  std::vector<int> heights(static_cast<std::size_t>(stacks), 0);
  for (int b = 0; b < total; ++b) {
    // Every stack has a block; the rest go to random stacks.
    const int c = b < stacks ? b : std::uniform_int_distribution<int>(0, stacks - 1)(rng);
    const int level = heights[static_cast<std::size_t>(c)]++;
    const Eigen::Vector2d& xy = bases[static_cast<std::size_t>(c)];
    s.blocks.push_back({"b" + std::to_string(b + 1),
                        Eigen::Vector3d(xy.x(), xy.y(), s.tableTop() + s.block_height * (0.5 + level))});
  }
  return withShuffledTower(std::move(s), rng);
}

// The world at time t, replayed from the events: which block is held (and how) and where the others rest.
WorldState worldAt(const RobotModel& robot, const Scenario& s, const TaskResult& r, double t) {
  WorldState w = WorldState::initial(s);
  for (const TaskEvent& e : r.events) {
    if (e.t > t) break;
    const int b = s.blockIndex(e.block);
    if (e.kind == "attach") {
      LinkPoses poses;
      computeLinkPoses(robot, r.trajectory.at(e.t).q, poses);
      const Pose tool = s.basePose() * poses.pose[static_cast<std::size_t>(robot.toolLink())];
      Pose block = Pose::Identity();
      block.translation() = e.position;
      w.held_block = b;
      w.held_in_tool = tool.inverse() * block;
    } else {
      w.held_block = -1;
      w.block_positions[static_cast<std::size_t>(b)] = e.position;
    }
  }
  return w;
}

// A solid's surface points in its own frame (sampled once), grouped into clusters of nearby points, each with
// a sphere (centre, radius) that holds its points, and one sphere for the whole solid.
struct PointCluster {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  std::vector<Eigen::Vector3d> points;
};

struct SampledSolid {
  double radius = 0.0;  // about the solid's origin
  std::vector<PointCluster> clusters;
};

constexpr double kClusterCell = 0.04;  // m: edge of the grid cells points are grouped by

SampledSolid sample(test::Solid solid) {
  solid.pose = Pose::Identity();
  std::map<std::array<long, 3>, PointCluster> cells;
  SampledSolid out;
  for (const Eigen::Vector3d& p : test::surfacePoints(solid, kPointSpacing)) {
    out.radius = std::max(out.radius, p.norm());
    const std::array<long, 3> key{std::lround(std::floor(p.x() / kClusterCell)),
                                  std::lround(std::floor(p.y() / kClusterCell)),
                                  std::lround(std::floor(p.z() / kClusterCell))};
    cells[key].points.push_back(p);
  }
  for (auto& [key, cluster] : cells) {
    for (const Eigen::Vector3d& p : cluster.points) cluster.centre += p;
    cluster.centre /= static_cast<double>(cluster.points.size());
    for (const Eigen::Vector3d& p : cluster.points) cluster.radius = std::max(cluster.radius, (p - cluster.centre).norm());
    out.clusters.push_back(std::move(cluster));
  }
  return out;
}

// The deepest penetration of any robot surface point into any world object at one instant, with where it is.
// Exact culling first: the distance to an object changes by at most the distance moved, so when a sphere's
// centre is farther from an object than its radius, none of the points inside the sphere is in the object;
// first per part (sphere about its origin), then per cluster; only the points of clusters left are tested.
struct Deepest {
  double depth = 0.0;
  std::string where;
  std::uint64_t points_tested = 0;
};

void checkInstant(const std::vector<test::Solid>& parts, const std::vector<SampledSolid>& sampled,
                  const std::vector<test::Solid>& world, double t, Deepest& deepest) {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const test::Solid& part = parts[i];
    for (const test::Solid& obj : world) {
      if (test::pointDistance(obj, part.pose.translation()) > sampled[i].radius) continue;
      const Pose to_obj = obj.pose.inverse() * part.pose;
      for (const PointCluster& cluster : sampled[i].clusters) {
        if (test::pointDistance(obj, part.pose * cluster.centre) > cluster.radius) continue;
        for (const Eigen::Vector3d& p : cluster.points) {
          const double d = test::penetrationLocal(obj, to_obj * p);
          if (d > deepest.depth) {
            deepest.depth = d;
            deepest.where = part.name + " in " + obj.name + " at t = " + std::to_string(t);
          }
        }
        deepest.points_tested += cluster.points.size();
      }
    }
  }
}

// Sum over joints of |qd_j| * kReach: no point of the arm or a held block moves faster (m/s).
double pointSpeedBound(const JointVector& qd) {
  double speed = 0.0;
  for (double v : qd) speed += std::abs(v) * kReach;
  return speed;
}

struct SceneCounts {
  int valid = 0, solved = 0;
  int tilted_moves = 0;  ///< moves of solved scenes held from the side or at an angle
};

// Solves `count` scenes of `generate` and checks every solved one as the file comment says.
SceneCounts checkSolvedScenes(Scenario (*generate)(std::mt19937_64&, int), int count, std::uint64_t seed,
                              int polish = 0) {
  const auto robot = test::puma();
  const SelfCollisionMatrix& matrix = test::shippedMatrix();
  TaskOptions options;
  options.plan.planner = "rrtconnect";
  options.plan.time_limit = 1.0;
  options.max_candidates = 2;  // a scene the arm cannot do fails fast instead of retrying for minutes
  options.limits = loadKinematicLimits(defaultLimitsPath());
  options.polish = polish;
  // The fastest a point can speed up (m/s^2) under the acceleration limits the trajectory is timed with.
  const double accel_bound = pointSpeedBound(options.limits.accelerationLimits());
  std::mt19937_64 rng(seed);
  SceneCounts stats;
  int& valid = stats.valid;
  int& solved = stats.solved;
  std::uint64_t instants = 0, points_tested = 0;
  double deepest_seen = 0.0;
  for (int i = 0; i < count; ++i) {
    const Scenario s = generate(rng, i);
    try {
      validateScenario(s);
    } catch (const InputError& e) {
      continue;  // e.g. a stack too close to the wall for the validator's gripper clearance
    }
    ++valid;
    options.plan.seed = static_cast<std::uint64_t>(i + 1);
    const auto t_solve = std::chrono::steady_clock::now();
    const TaskResult r = solveTask(robot, s, matrix, options);
    int tilted = 0;  // moves held from the side or at an angle
    for (const MoveRecord& m : r.moves) tilted += m.grasp != "top-down";
    std::printf("%s: %zu blocks, %s in %.1f s, %d of %zu moves not top-down%s%s\n", s.name.c_str(), s.blocks.size(),
                r.solved ? "solved" : "not solved",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t_solve).count(), tilted,
                r.moves.size(), r.solved ? "" : ": ", r.failure.c_str());
    std::fflush(stdout);
    if (!r.solved) continue;
    ++solved;
    stats.tilted_moves += tilted;
    SCOPED_TRACE(s.name);

    // The robot's parts in the order robotSolids gives them (links, then the held block), sampled once.
    std::vector<SampledSolid> sampled;
    WorldState holding_one = WorldState::initial(s);
    holding_one.held_block = 0;
    for (const test::Solid& part : test::robotSolids(*robot, s, holding_one, s.startConfiguration()))
      sampled.push_back(sample(part));

    Deepest deepest;
    const double duration = r.trajectory.duration();
    // The world changes only at events: it is replayed again only when another event has passed.
    std::size_t events_passed = 0;
    WorldState w = worldAt(*robot, s, r, 0.0);
    std::vector<test::Solid> world = test::worldSolids(s, w);
    TrajectoryPoint now = r.trajectory.at(0.0);
    for (double t = 0.0;;) {
      std::size_t passed = 0;
      while (passed < r.events.size() && r.events[passed].t <= t) ++passed;
      if (passed != events_passed) {
        events_passed = passed;
        w = worldAt(*robot, s, r, t);
        world = test::worldSolids(s, w);
      }
      checkInstant(test::robotSolids(*robot, s, w, now.q), sampled, world, t, deepest);
      ++instants;
      if (t >= duration) break;
      // Step so that no point moves more than kStep: with point speed v now and speed-up at most accel_bound,
      // a point moves at most v dt + accel_bound dt^2 / 2. The bound is checked at the step's end (halving dt
      // when the speed there says otherwise), so the step does not rest on the limits alone.
      const double v = pointSpeedBound(now.qd);
      double dt = (std::sqrt(v * v + 2.0 * accel_bound * kStep) - v) / accel_bound;
      TrajectoryPoint next = r.trajectory.at(std::min(t + dt, duration));
      while (dt > 1e-6 && pointSpeedBound(next.qd) > v + accel_bound * dt * (1.0 + 1e-9)) {
        dt *= 0.5;
        next = r.trajectory.at(std::min(t + dt, duration));
      }
      t = std::min(t + dt, duration);
      now = next;
    }
    points_tested += deepest.points_tested;
    deepest_seen = std::max(deepest_seen, deepest.depth);
    const double deepest_depth = deepest.depth;
    const std::string& where = deepest.where;
    EXPECT_LE(deepest_depth, kTolerance) << "deepest penetration " << deepest_depth << " m: " << where;

    // The tower, from the replayed block positions after the last event.
    const WorldState end = worldAt(*robot, s, r, r.trajectory.duration() + 1.0);
    EXPECT_EQ(end.held_block, -1);
    for (std::size_t k = 0; k < s.goal->tower.size(); ++k) {
      const int b = s.blockIndex(s.goal->tower[k]);
      const Eigen::Vector3d want(s.goal->at.x(), s.goal->at.y(), s.tableTop() + s.block_height * (0.5 + k));
      EXPECT_LT((end.block_positions[static_cast<std::size_t>(b)] - want).norm(), 1e-6) << s.goal->tower[k];
    }
  }
  ::testing::Test::RecordProperty("valid_scenes", valid);
  ::testing::Test::RecordProperty("solved_scenes", solved);
  ::testing::Test::RecordProperty("instants_checked", std::to_string(instants));
  ::testing::Test::RecordProperty("points_tested", std::to_string(points_tested));
  ::testing::Test::RecordProperty("deepest_penetration_um", static_cast<int>(std::lround(deepest_seen * 1e6)));
  return stats;
}

TEST(PropertySlow, EverySolvedTrajectoryIsCollisionFreeAndBuildsTheTower) {
  const auto [valid, solved, tilted] = checkSolvedScenes(randomScene, kScenes, 20240613);
  // The property must not hold vacuously.
  EXPECT_GE(valid, kScenes / 2);
  EXPECT_GE(solved, valid / 2) << valid << " valid scenes, " << solved << " solved";
}

// The polish moves the transfers' vertices after planning, up to the obstacles, and reshapes the blends round them.
TEST(PropertySlow, EverySolvedPolishedTrajectoryIsCollisionFreeAndBuildsTheTower) {
  const auto [valid, solved, tilted] = checkSolvedScenes(randomScene, kScenes, 20240613, 400);
  EXPECT_GE(valid, kScenes / 2);
  EXPECT_GE(solved, valid / 2) << valid << " valid scenes, " << solved << " solved";
}

TEST(PropertySlow, EverySolvedClutteredSceneIsCollisionFreeAndBuildsTheTower) {
  const auto [valid, solved, tilted] = checkSolvedScenes(clutteredScene, kClutteredScenes, 20261221);
  EXPECT_GE(valid, kClutteredScenes / 2);
  EXPECT_GT(tilted, 0) << "no move held from the side or at an angle: the property says nothing of them";
  // The cluttered scenes of the benchmark are all solved (72 of 72, 200 of 200); a few here may not be.
  EXPECT_GE(solved, valid - 1) << valid << " valid scenes, " << solved << " solved";
}

}  // namespace
