#include "puma_blocks/io/solution_writer.h"

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "puma_blocks/io/atomic_file.h"

namespace puma_blocks {

namespace {

using Json = nlohmann::ordered_json;

Json point(const Eigen::Vector3d& p) { return Json::array({p.x(), p.y(), p.z()}); }

Json motionJson(const MotionRecord& m) {
  Json j = {{"kind", m.kind},           {"planner", m.planner},         {"status", m.status},
            {"planning_time_s", m.planning_time_s}, {"path_length", m.path_length}, {"t_start", m.t_start},
            {"t_end", m.t_end}};
  if (!m.message.empty()) j["message"] = m.message;
  return j;
}

Json movesJson(const TaskResult& r) {
  Json moves = Json::array();
  for (const MoveRecord& m : r.moves) {
    Json motions = Json::array();
    for (const MotionRecord& x : m.motions) motions.push_back(motionJson(x));
    moves.push_back({{"index", m.index}, {"block", m.block}, {"from", point(m.from)}, {"to", point(m.to)},
                     {"onto", m.onto}, {"t_start", m.t_start}, {"t_end", m.t_end},
                     {"planning_time_s", m.planning_time_s}, {"path_length", m.path_length}, {"motions", motions}});
  }
  return moves;
}

Json trajectoryJson(const RobotModel& robot, const TaskResult& r) {
  Json names = Json::array();
  for (const Joint& j : robot.joints()) names.push_back(j.name);
  Json points = Json::array();
  for (const TrajectoryPoint& p : r.trajectory.points)
    points.push_back({{"t", p.t}, {"q", Json::array({p.q[0], p.q[1], p.q[2], p.q[3], p.q[4], p.q[5]})}});
  return {{"joint_names", names}, {"duration_s", r.trajectory.duration()}, {"points", points}};
}

}  // namespace

std::string solutionJson(const RobotModel& robot, const Scenario& scenario, const TaskOptions& options,
                         const TaskResult& r) {
  Json j;
  j["status"] = r.solved ? "solved" : "failed";
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.file.empty() ? "" : std::filesystem::absolute(scenario.file).lexically_normal().string();
  j["urdf"] = robot.source();
  j["strategy"] = options.strategy;
  j["planner"] = options.plan.planner;
  j["seed"] = options.plan.seed;
  j["lower_bound"] = r.lower_bound;
  if (!r.solved) j["failure"] = {{"move", r.failed_move}, {"reason", r.failure}};
  j["moves"] = movesJson(r);
  Json events = Json::array();
  for (const TaskEvent& e : r.events)
    events.push_back({{"t", e.t}, {"kind", e.kind}, {"block", e.block}, {"position", point(e.position)}});
  j["events"] = events;
  Json blocks = Json::array();
  for (std::size_t i = 0; i < scenario.blocks.size() && i < r.final_positions.size(); ++i)
    blocks.push_back({{"name", scenario.blocks[i].name}, {"position", point(r.final_positions[i])}});
  j["final"] = {{"blocks", blocks}};
  j["min_clearance_m"] = r.min_clearance;
  j["checked_states"] = r.checked_states;
  j["recheck_bounds"] = r.recheck_bounds;
  j["trajectory"] = trajectoryJson(robot, r);
  j["timing"] = {{"total_s", r.timing.total_s},     {"planning_s", r.timing.planning_s},
                 {"strategy_s", r.timing.strategy_s}, {"grasps_s", r.timing.grasps_s},
                 {"timing_s", r.timing.timing_s},     {"check_s", r.timing.check_s},
                 {"scenes_s", r.timing.scenes_s},     {"ik_s", r.timing.ik_s},
                 {"tool_lines_s", r.timing.tool_lines_s}};
  return j.dump() + "\n";
}

std::string trajectoryCsv(const TaskResult& r) {
  std::string out = "t,q1,q2,q3,q4,q5,q6\n";
  char line[256];
  for (const TrajectoryPoint& p : r.trajectory.points) {
    std::snprintf(line, sizeof line, "%.6f,%.12f,%.12f,%.12f,%.12f,%.12f,%.12f\n", p.t, p.q[0], p.q[1], p.q[2],
                  p.q[3], p.q[4], p.q[5]);
    out += line;
  }
  return out;
}

void writeSolution(const std::string& dir, const RobotModel& robot, const Scenario& scenario,
                   const TaskOptions& options, const TaskResult& result) {
  ensureWritableDirectory(dir);
  // Both texts are built before anything is written, so a failure leaves neither file half done.
  const std::string json = solutionJson(robot, scenario, options, result);
  const std::string csv = trajectoryCsv(result);
  writeFileAtomically(dir + "/trajectory.csv", csv);
  writeFileAtomically(dir + "/solution.json", json);
}

}  // namespace puma_blocks
