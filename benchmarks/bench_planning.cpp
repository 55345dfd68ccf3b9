// Planning one motion on the seed's 5-block scene: the scenario's across-the-wall query (above the taller stack
// to above the destination, round the near end of the wall, under the shelf), with RRTConnect and with RRT.
//
//   build/benchmarks/bench_planning --benchmark_repetitions=3
//
// Every iteration is one planMotion call with the next seed of a fixed sequence (1, 2, 3, ...), so the runs are
// the same from one invocation to the next. The time Google Benchmark reports is the planner's solve() alone
// (manual time; start and goal checks, simplification and interpolation left out, as ompl::tools::Benchmark
// times it); the counters give the median over the iterations of one repetition (`median_ms`; Google
// Benchmark's own aggregates are over repetition means), the solved fraction, and the work per run.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/planning/planning_setup.h"
#include "puma_blocks/task/task_options.h"
#include "puma_blocks/task/time_polish.h"
#include "puma_blocks/scenario/scenario.h"

namespace {

using namespace puma_blocks;

struct Fixture {
  std::shared_ptr<const CollisionChecker> checker;
  Query query;

  Fixture() {
    const Scenario s = loadScenario(std::string(PUMA_BLOCKS_SOURCE_DIR) + "/scenarios/seed-5-two-stacks.yaml");
    auto robot = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(s.urdf));
    checker = std::make_shared<const CollisionChecker>(
        robot, s, WorldState::initial(s), SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath(), *robot));
    const auto q = std::find_if(s.queries.begin(), s.queries.end(), [](const Query& x) { return x.name == "across-wall"; });
    if (q == s.queries.end()) throw std::runtime_error("seed-5-two-stacks.yaml has no query 'across-wall'");
    query = *q;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void acrossWall(benchmark::State& state, const std::string& planner, StateChecker checker = StateChecker::Fcl) {
  const Fixture& f = fixture();
  PlanOptions options;
  options.planner = planner;
  options.checker = checker;
  options.time_limit = 5.0;
  std::vector<double> times, checks, bounds, motions;
  double solved = 0.0, length = 0.0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    options.seed = ++seed;
    const PlanResult r = planMotion(f.checker, f.query.from, f.query.to, options);
    state.SetIterationTime(r.planning_time);
    times.push_back(r.planning_time * 1e3);
    checks.push_back(static_cast<double>(r.validity_checks));
    bounds.push_back(static_cast<double>(r.displacement_queries));
    motions.push_back(static_cast<double>(r.motion_checks));
    if (r.solved()) {
      solved += 1.0;
      length += r.path_length;
    }
  }
  state.counters["median_ms"] = median(times);
  state.counters["solved"] = solved / static_cast<double>(times.size());
  state.counters["checks"] = median(checks);
  state.counters["bounds"] = median(bounds);
  state.counters["motions"] = median(motions);
  state.counters["length_rad"] = solved > 0.0 ? length / solved : 0.0;
}

void BM_AcrossWallRRTConnect(benchmark::State& state) { acrossWall(state, "rrtconnect"); }
void BM_AcrossWallRRT(benchmark::State& state) { acrossWall(state, "rrt"); }
// The same with the sphere model raking the motions (`--checker spheres`, the command line's default).
void BM_AcrossWallRRTConnectSpheres(benchmark::State& state) { acrossWall(state, "rrtconnect", StateChecker::Spheres); }

// `solve --polish 400` on the way round the wall, planned as solve plans a transfer (straight line, via points,
// shortcuts, spheres) but on the bare scene, from rest to rest: ms a polish, the timings it spent and the seconds
// it took off (seeds 1, 2, ...; a path without an interior vertex is skipped).
void BM_PolishAcrossWall(benchmark::State& state) {
  const Fixture& f = fixture();
  PlanOptions options;
  options.checker = StateChecker::Spheres;
  options.interpolate = false;
  options.direct_first = true;
  options.via_points = 120;
  options.partial_shortcuts = 20;
  TaskOptions task;
  task.limits = loadKinematicLimits(defaultLimitsPath());
  TimePolishOptions polish;
  polish.evaluations = 400;
  std::vector<double> times, timings, saved;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<JointVector> path;
    PlanningSetup setup;
    while (path.size() < 3) {
      options.seed = ++seed;
      path = planMotion(f.checker, f.query.from, f.query.to, options).waypoints;
      setup = makePlanningSetup(f.checker, f.query.from, f.query.to, options);
    }
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const TimePolishResult r =
        polishForTime(*setup.simple->getSpaceInformation(), path, {}, {}, task.limits, task.timing, polish);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    timings.push_back(r.timings);
    saved.push_back(r.saved_s);
  }
  state.counters["median_ms"] = median(times);
  state.counters["timings"] = median(timings);
  state.counters["saved_s"] = median(saved);
}

BENCHMARK(BM_AcrossWallRRTConnect)->UseManualTime()->Iterations(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AcrossWallRRTConnectSpheres)->UseManualTime()->Iterations(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AcrossWallRRT)->UseManualTime()->Iterations(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PolishAcrossWall)->Iterations(30)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
