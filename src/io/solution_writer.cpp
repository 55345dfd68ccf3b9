#include "puma_blocks/io/solution_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "fixed_decimal.h"
#include "puma_blocks/common/parallel_for.h"
#include "puma_blocks/io/atomic_file.h"
#include "puma_blocks/model/inverse_kinematics.h"

namespace puma_blocks {

namespace {

using Json = nlohmann::ordered_json;

Json point(const Eigen::Vector3d& p) { return Json::array({p.x(), p.y(), p.z()}); }

Json motionJson(const MotionRecord& m) {
  // Tool lines are written with the planner "tool-line" and no method, as before the kinds were typed.
  const bool line = m.method == MotionMethod::ToolLine;
  Json j = {{"kind", toString(m.kind)}, {"planner", line ? toString(m.method) : m.planner}, {"status", m.status},
            {"planning_time_s", m.planning_time_s}, {"path_length", m.path_length}, {"t_start", m.t_start},
            {"t_end", m.t_end},     {"joint_length_rad", m.joint_length}, {"tool_length_m", m.tool_length},
            {"min_clearance_m", m.min_clearance}};
  if (!line) {
    j["method"] = toString(m.method);
    j["planner_runs"] = m.planner_runs;
  }
  if (!m.message.empty()) j["message"] = m.message;
  return j;
}

Json movesJson(const TaskResult& r) {
  Json moves = Json::array();
  for (const MoveRecord& m : r.moves) {
    Json motions = Json::array();
    for (const MotionRecord& x : m.motions) motions.push_back(motionJson(x));
    Json move = {{"index", m.index}, {"block", m.block}, {"from", point(m.from)}, {"to", point(m.to)},
                     {"onto", m.onto}, {"grasp", m.grasp}, {"t_start", m.t_start}, {"t_end", m.t_end},
                     {"planning_time_s", m.planning_time_s}, {"path_length", m.path_length},
                     {"duration_s", m.duration_s}, {"lower_bound_s", m.bound_s}, {"margin_m", m.margin},
                     {"ratio", m.bound_s > 0.0 ? m.duration_s / m.bound_s : 0.0},
                     {"zone_bound_s", m.zone_bound_s},
                     {"zone_ratio", m.zone_bound_s > 0.0 ? m.duration_s / m.zone_bound_s : 0.0},
                     {"motions", motions}};
    if (m.arms.pick >= 0) move["arms"] = {{"pick", armName(m.arms.pick)}, {"place", armName(m.arms.place)}};
    moves.push_back(std::move(move));
  }
  return moves;
}

// The trajectory without its points (an empty array): they are written as text, see solutionJson.
Json trajectoryJson(const RobotModel& robot, const TaskResult& r) {
  Json names = Json::array();
  for (const Joint& j : robot.joints()) names.push_back(j.name);
  return {{"joint_names", names},
          {"duration_s", r.trajectory.duration()},
          {"lower_bound_s", r.bound_s},
          {"ratio", r.bound_s > 0.0 ? r.duration_s / r.bound_s : 0.0},
          {"zone_bound_s", r.zone_bound_s},
          {"zone_ratio", r.zone_bound_s > 0.0 ? r.duration_s / r.zone_bound_s : 0.0},
          {"home",
           {{"duration_s", r.home_duration_s},
            {"lower_bound_s", r.home_bound_s},
            {"zone_bound_s", r.home_zone_bound_s},
            {"margin_m", r.home_margin}}},
          {"points", Json::array()}};
}

// A double as JSON: the shortest text that reads back to the same value (std::to_chars), null when not
// finite (as nlohmann::json writes those).
void appendNumber(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char text[32];
  const auto written = std::to_chars(text, text + sizeof text, v);
  out.append(text, written.ptr);
}

// {"t": t, "q": [q1, ..., q6], "qd": [...], "qdd": [...]} for points [begin, end), each after a comma but the
// first of all, so that consecutive ranges join into the array's text. Thousands of points: built as nlohmann::json
// objects (an allocation per node) and dumped they took ten times as long as written as text here.
void appendPointsJson(std::string& out, const TaskResult& r, std::size_t begin, std::size_t end) {
  out.reserve(out.size() + (end - begin) * 400 + 8);
  for (std::size_t i = begin; i < end; ++i) {
    const TrajectoryPoint& p = r.trajectory.points[i];
    out += i ? ",{\"t\":" : "{\"t\":";
    appendNumber(out, p.t);
    const auto vector = [&out](const char* key, const JointVector& v) {
      out += key;
      for (std::size_t j = 0; j < kDof; ++j) {
        if (j) out += ',';
        appendNumber(out, v[j]);
      }
      out += ']';
    };
    vector(",\"q\":[", p.q);
    vector(",\"qd\":[", p.qd);
    vector(",\"qdd\":[", p.qdd);
    out += '}';
  }
}

constexpr const char* kSolutionJsonTail = "]}}\n";  // closes the points, the trajectory and the document

constexpr const char* kCsvHeader = "t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6\n";

// trajectory.csv's rows for points [begin, end).
void appendCsvRows(std::string& out, const TaskResult& r, std::size_t begin, std::size_t end) {
  // What "%.6f,%.12f,...\n" prints (exact, like printf), several times faster than printf or to_chars.
  out.reserve(out.size() + (end - begin) * 320);
  constexpr std::size_t kColumns = 1 + 3 * kDof;
  char row[kColumns * (detail::kFixedTextMax + 1)];
  for (std::size_t i = begin; i < end; ++i) {
    const TrajectoryPoint& p = r.trajectory.points[i];
    char* text = row;
    const auto write = [&text](double v, int precision) {
      if (std::abs(v) < 5e-13) v = 0.0;  // no "-0.000000000000" for a joint at rest
      text = detail::writeFixed(text, v, precision);
    };
    write(p.t, 6);
    for (const JointVector* v : {&p.q, &p.qd, &p.qdd})
      for (std::size_t j = 0; j < kDof; ++j) {
        *text++ = ',';
        write((*v)[j], 12);
      }
    *text++ = '\n';
    out.append(row, text);
  }
}

// Point ranges [bounds[k], bounds[k + 1]) of about equal size, `pieces` of them.
std::vector<std::size_t> splitPoints(std::size_t points, std::size_t pieces) {
  std::vector<std::size_t> bounds(pieces + 1);
  for (std::size_t k = 0; k <= pieces; ++k) bounds[k] = points * k / pieces;
  return bounds;
}

}  // namespace

namespace {

// solution.json up to and including the "[" that opens the trajectory's points.
std::string solutionJsonHead(const RobotModel& robot, const Scenario& scenario, const TaskOptions& options,
                             const TaskResult& r) {
  Json j;
  j["status"] = r.solved ? "solved" : "failed";
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.file.empty() ? "" : std::filesystem::absolute(scenario.file).lexically_normal().string();
  j["urdf"] = robot.source();
  j["strategy"] = r.strategy.empty() ? options.strategy : r.strategy;
  if (r.roomy_spots > 0.0) j["roomy_spots_m"] = r.roomy_spots;
  if (r.attempts.size() > 1) {
    Json attempts = Json::array();
    for (const TaskAttempt& a : r.attempts) {
      Json x = {{"what", a.what}, {"strategy", a.strategy}, {"roomy_spots_m", a.roomy_spots}, {"solved", a.solved},
                {"moves", a.moves}, {"seconds", a.seconds}};
      if (!a.solved) x["failure"] = a.failure;
      attempts.push_back(x);
    }
    j["attempts"] = attempts;
  }
  if (!r.strategy_rule.empty()) j["strategy_rule"] = r.strategy_rule;
  if (options.polish > 0)
    j["polish"] = {{"evaluations", options.polish},
                   {"transfers_changed", r.polish.changed},
                   {"saved_s", r.polish.saved_s},
                   {"timings", r.polish.timings},
                   {"time_s", r.polish.time_s}};
  if (r.arm_search.solves > 0)
    j["arm_search"] = {{"solves", r.arm_search.solves},
                       {"changes", r.arm_search.changes},
                       {"initial_duration_s", r.arm_search.initial_duration_s}};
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
  j["margin_m"] = options.margin;
  j["timing_mode"] = options.timing.blend ? "blend" : "stop";
  j["max_deviation_rad"] = options.timing.max_deviation;
  j["sample_period_s"] = options.timing.dt;
  j["blends_reduced"] = r.blends_reduced;
  j["checked_states"] = r.checked_states;
  j["recheck_bounds"] = r.recheck_bounds;
  j["timing"] = {{"total_s", r.timing.total_s},     {"planning_s", r.timing.planning_s},
                 {"strategy_s", r.timing.strategy_s}, {"grasps_s", r.timing.grasps_s},
                 {"timing_s", r.timing.timing_s},     {"check_s", r.timing.check_s},
                 {"scenes_s", r.timing.scenes_s},     {"ik_s", r.timing.ik_s},
                 {"tool_lines_s", r.timing.tool_lines_s}};
  // Last, so that its points (an empty array here) end the text and can be spliced in as text.
  j["trajectory"] = trajectoryJson(robot, r);
  std::string text = j.dump();
  const std::string empty_points_end = "\"points\":[]}}";
  if (text.size() < empty_points_end.size() ||
      text.compare(text.size() - empty_points_end.size(), empty_points_end.size(), empty_points_end) != 0)
    throw std::logic_error("solutionJson: the trajectory's points are not where they were put");
  text.resize(text.size() - 3);  // drop "]}}"
  return text;
}

}  // namespace

std::string solutionJson(const RobotModel& robot, const Scenario& scenario, const TaskOptions& options,
                         const TaskResult& r) {
  std::string text = solutionJsonHead(robot, scenario, options, r);
  appendPointsJson(text, r, 0, r.trajectory.points.size());
  return text += kSolutionJsonTail;
}

std::string trajectoryCsv(const TaskResult& r) {
  std::string out = kCsvHeader;
  appendCsvRows(out, r, 0, r.trajectory.points.size());
  return out;
}

void writeSolution(const std::string& dir, const RobotModel& robot, const Scenario& scenario,
                   const TaskOptions& options, const TaskResult& result, std::string* solution_json) {
  ensureWritableDirectory(dir);
  // Both texts are built whole before anything is written, so a failure leaves neither file half done. They are
  // built in pieces, shared out among the threads, and each file is written from its pieces in order: on seed-5
  // with two threads this took 2.9 to 3.7 ms against 3.4 to 5.0 ms with the JSON on one thread and the CSV on
  // the other. The two files are then written side by side (3 to 4 ms, each write waiting on its fsync).
  const std::size_t threads = std::max(1u, options.threads == 0 ? defaultThreads() : options.threads);
  const std::size_t n = result.trajectory.points.size();
  // A JSON point takes about three times as long to write as a CSV row: twice the pieces, of equal work.
  const std::vector<std::size_t> json_at = splitPoints(n, 2 * threads), csv_at = splitPoints(n, threads);
  const std::size_t json_pieces = json_at.size() - 1, csv_pieces = csv_at.size() - 1;
  std::vector<std::string> json(json_pieces + 2), csv(csv_pieces);
  json.back() = kSolutionJsonTail;
  csv.front() = kCsvHeader;
  // The points first, the head (a tenth of the JSON's work) last, to fill a thread's idle end.
  parallelFor(json_pieces + csv_pieces + 1, options.threads, [&](std::size_t i) {
    if (i < json_pieces)
      appendPointsJson(json[i + 1], result, json_at[i], json_at[i + 1]);
    else if (i < json_pieces + csv_pieces)
      appendCsvRows(csv[i - json_pieces], result, csv_at[i - json_pieces], csv_at[i - json_pieces + 1]);
    else
      json.front() = solutionJsonHead(robot, scenario, options, result);
  });
  // Should both writes fail, the error reported is the JSON's, whichever thread failed first.
  std::exception_ptr failed[2];
  parallelFor(2, options.threads, [&](std::size_t i) {
    try {
      writeFileAtomically(dir + (i == 0 ? "/solution.json" : "/trajectory.csv"), i == 0 ? json : csv);
    } catch (...) {
      failed[i] = std::current_exception();
    }
  });
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  if (solution_json) {
    solution_json->clear();
    for (const std::string& piece : json) *solution_json += piece;
  }
}

}  // namespace puma_blocks
