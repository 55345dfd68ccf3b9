#include "puma_blocks/api/workcell.h"

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/planning/planner_registry.h"

namespace puma_blocks {

std::shared_ptr<const RobotModel> loadRobot(const std::string& urdf_path) {
  return std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(urdf_path));
}

SelfCollisionMatrix loadSelfCollisionMatrix(const RobotModel& robot) {
  return SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath(), robot);
}

namespace {

// The scenario's planner by the name plannerNames() gives it, checked with its parameters: a typo is the file's
// error, naming the file and the field, before anything is loaded on its account.
void checkPlanning(Scenario& scenario) {
  PlanningSettings& p = scenario.planning;
  p.planner = canonicalPlannerName(p.planner);
  try {
    validatePlanner(p.planner, p.params);
  } catch (const InputError& e) {
    const std::string& f = e.field();
    const bool param = f.compare(0, 6, "param ") == 0;
    const std::string field = param ? "planning.params." + f.substr(6) : "planning.planner";
    const std::string what = e.what();
    const std::string problem = what.compare(0, f.size() + 2, f + ": ") == 0 ? what.substr(f.size() + 2) : what;
    throw InputError(scenario.file, field, problem);
  }
}

}  // namespace

Workcell loadWorkcell(const std::string& scenario_path) {
  Workcell cell;
  cell.scenario = loadScenario(scenario_path);
  checkPlanning(cell.scenario);
  cell.robot = loadRobot(cell.scenario.urdf.empty() ? defaultUrdfPath() : cell.scenario.urdf);
  cell.self_collision = loadSelfCollisionMatrix(*cell.robot);
  cell.limits = loadKinematicLimits(defaultLimitsPath());
  return cell;
}

std::shared_ptr<const CollisionChecker> makeCollisionChecker(const Workcell& workcell) {
  if (!workcell.robot) throw InputError("makeCollisionChecker: the workcell has no robot (use loadWorkcell)");
  return std::make_shared<const CollisionChecker>(workcell.robot, workcell.scenario,
                                                  WorldState::initial(workcell.scenario), workcell.self_collision);
}

TaskOptions defaultTaskOptions(const Workcell& workcell) {
  TaskOptions options;
  options.plan = planOptionsOf(workcell.scenario.planning);
  options.limits = workcell.limits;
  return options;
}

}  // namespace puma_blocks
