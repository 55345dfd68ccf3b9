// puma-blocks check: is one configuration collision-free in a scenario, and how close is it to the world.

#include <cmath>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "command.h"
#include "options.h"
#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks::cli {

namespace {

nlohmann::json reportJson(const CollisionReport& r) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const CollisionPair& p : r.pairs) pairs.push_back({p.first, p.second});
  nlohmann::json out = {{"valid", r.valid}, {"within_limits", r.within_limits}, {"collisions", pairs}};
  // JSON has no infinity: an empty world has no nearest object.
  out["clearance"] = std::isfinite(r.clearance) ? nlohmann::json(r.clearance) : nlohmann::json(nullptr);
  out["nearest"] = r.nearest_robot.empty() ? nlohmann::json(nullptr) : nlohmann::json({r.nearest_robot, r.nearest_world});
  return out;
}

void printReport(std::ostream& out, const CollisionReport& r) {
  out << (r.valid ? "valid" : "invalid") << "\n";
  out << "joint limits: " << (r.within_limits ? "within" : "outside") << "\n";
  if (r.pairs.empty()) {
    out << "collisions: none\n";
  } else {
    out << "collisions:\n";
    for (const CollisionPair& p : r.pairs) out << "  " << p.first << " - " << p.second << "\n";
  }
  out << "clearance: " << r.clearance << " m";
  if (!r.nearest_robot.empty()) out << " (" << r.nearest_robot << " - " << r.nearest_world << ")";
  out << "\n";
}

}  // namespace

int runCheck(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()
      ("help", "show this help")
      ("deg", "joint values are in degrees (default radians)")
      ("json", "print JSON: {\"valid\", \"within_limits\", \"collisions\": [[a, b], ...], \"clearance\", \"nearest\": [a, b]}")
      ("matrix", po::value<std::string>(), "self-collision matrix SRDF (default: the shipped config/puma560.srdf)")
      ("scenario", po::value<std::string>(), "scenario file")
      ("q", po::value<std::vector<double>>()->multitoken(), "joint values Q1..Q6");
  po::positional_options_description positional;
  positional.add("scenario", 1).add("q", -1);
  const po::variables_map vm = parseArguments(args, options, positional);
  if (vm.count("help")) {
    printCommandHelp(std::cout, "check", "SCENARIO Q1 Q2 Q3 Q4 Q5 Q6 [--deg] [--json]",
                     "Checks one arm configuration against the scenario's table, obstacles and blocks and against\n"
                     "itself. Exit status 0 when valid, 1 when in collision or outside the joint limits, 2 on bad input.",
                     options);
    return kExitOk;
  }
  if (!vm.count("scenario")) throw UsageError("missing SCENARIO: expected a scenario file and six joint values");
  const JointVector q = jointVectorFrom(vm, "q", vm.count("deg") > 0);
  const Scenario scenario = loadScenario(vm["scenario"].as<std::string>());
  auto robot = std::make_shared<const RobotModel>(
      RobotModel::fromUrdfFile(scenario.urdf.empty() ? defaultUrdfPath() : scenario.urdf));
  const std::string matrix_path = vm.count("matrix") ? vm["matrix"].as<std::string>() : SelfCollisionMatrix::defaultPath();
  const SelfCollisionMatrix matrix = SelfCollisionMatrix::load(matrix_path, *robot);
  const CollisionChecker checker(robot, scenario, WorldState::initial(scenario), matrix);
  const CollisionReport report = checker.report(q);
  if (vm.count("json")) {
    std::cout << reportJson(report).dump() << "\n";
  } else {
    printReport(std::cout, report);
  }
  return report.valid ? kExitOk : kExitNotSolved;
}

}  // namespace puma_blocks::cli
