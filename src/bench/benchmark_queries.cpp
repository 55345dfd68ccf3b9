#include "puma_blocks/bench/benchmark_queries.h"

#include <algorithm>
#include <chrono>

#include "puma_blocks/trajectory/kinematic_limits.h"

namespace puma_blocks {

BenchmarkQuerySet benchmarkQueries(std::shared_ptr<const RobotModel> robot, const Scenario& scenario,
                                   const SelfCollisionMatrix& self_collision, std::uint64_t seed) {
  BenchmarkQuerySet set;
  if (scenario.goal) {
    TaskOptions task;
    task.plan.planner = "rrtconnect";
    task.plan.time_limit = scenario.planning.time_limit;
    task.plan.seed = seed;
    task.limits = loadKinematicLimits(defaultLimitsPath());
    const auto t0 = std::chrono::steady_clock::now();
    TaskResult result = solveTask(robot, scenario, self_collision, task);
    set.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    set.task_solved = result.solved;
    set.task_failure = result.failure;
    set.queries = std::move(result.transfers);
  } else {
    set.task_failure = "the scenario has no goal";
  }
  const WorldState initial = WorldState::initial(scenario);
  for (const Query& q : scenario.queries) {
    const bool taken = std::any_of(set.queries.begin(), set.queries.end(),
                                   [&](const MotionQuery& t) { return t.name == q.name; });
    set.queries.push_back(MotionQuery{taken ? q.name + "-query" : q.name, q.from, q.to, initial});
  }
  return set;
}

std::string queryNames(const std::vector<MotionQuery>& queries) {
  std::string out;
  for (const MotionQuery& q : queries) out += (out.empty() ? "" : ", ") + q.name;
  return out;
}

}  // namespace puma_blocks
