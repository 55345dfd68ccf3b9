#include "puma_blocks/api/workcell.h"

#include "puma_blocks/common/input_error.h"

namespace puma_blocks {

std::shared_ptr<const RobotModel> loadRobot(const std::string& urdf_path) {
  return std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(urdf_path));
}

SelfCollisionMatrix loadSelfCollisionMatrix(const RobotModel& robot) {
  return SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath(), robot);
}

Workcell loadWorkcell(const std::string& scenario_path) {
  Workcell cell;
  cell.scenario = loadScenario(scenario_path);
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
