#include "scene_loading.h"

#include <cmath>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/planning/planner_registry.h"

namespace puma_blocks::cli {

Scene loadScene(const po::variables_map& vm) {
  if (!vm.count("scenario")) throw UsageError("missing SCENARIO: expected the path of a scenario file (scenarios/*.yaml)");
  return loadWorkcell(vm["scenario"].as<std::string>());
}

std::string joinedPlannerNames() {
  std::string out;
  for (const std::string& n : plannerNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

StateChecker checkerFrom(const po::variables_map& vm) {
  const std::string name = vm["checker"].as<std::string>();
  if (name != "fcl" && name != "spheres") throw UsageError("--checker: expected fcl or spheres, got '" + name + "'");
  return stateCheckerNamed(name);
}

PlanOptions planOptionsFrom(const po::variables_map& vm, const Scene& scene) {
  PlanOptions o = planOptionsOf(scene.scenario.planning);
  if (vm.count("planner")) o.planner = canonicalPlannerName(vm["planner"].as<std::string>());
  if (vm.count("time-limit")) o.time_limit = vm["time-limit"].as<double>();
  if (vm.count("seed")) o.seed = vm["seed"].as<std::uint64_t>();
  o.simplify = vm.count("no-simplify") == 0;  // only plan offers --no-simplify
  if (vm.count("attempts")) {
    o.attempts = vm["attempts"].as<int>();
    if (o.attempts < 1) throw UsageError("--attempts: expected a whole number >= 1, got " + std::to_string(o.attempts));
  }
  if (vm.count("checker")) o.checker = checkerFrom(vm);
  if (vm.count("param")) {
    for (const std::string& kv : vm["param"].as<std::vector<std::string>>()) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw UsageError("--param: expected K=V (an OMPL parameter name and value), got '" + kv + "'");
      o.params[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
  }
  if (!(std::isfinite(o.time_limit) && o.time_limit > 0.0))
    throw UsageError("--time-limit: expected a positive number of seconds, got " + std::to_string(o.time_limit));
  // Validate the planner and its parameters now, so a typo is a usage error before any work is done.
  try {
    validatePlanner(o.planner, o.params);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  return o;
}

void requireWithinLimits(const RobotModel& robot, const JointVector& q, const std::string& option) {
  for (std::size_t j = 0; j < kDof; ++j) {
    const Joint& joint = robot.joints()[j];
    if (q[j] < joint.lower || q[j] > joint.upper)
      throw UsageError(option + ": " + joint.name + " = " + std::to_string(q[j]) + " rad is outside its limits [" +
                       std::to_string(joint.lower) + ", " + std::to_string(joint.upper) + "]");
  }
}

}  // namespace puma_blocks::cli
