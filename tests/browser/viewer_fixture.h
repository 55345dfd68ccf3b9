#pragma once
// Test fixture for the viewer: the seed's five-block, two-stack scene built in code (docs/seed-report.md),
// and a synthetic but physically consistent solution for it made from real parts: tool-down configurations
// from a damped-least-squares inverse kinematics over our FK, a trajectory through them, blocks attached at
// the tool pose our FK gives. It is not a plan: the motion between configurations is a straight line in
// joint space and is not collision-checked. Alongside it, the values a correct page must show (joint values,
// tool poses and block positions at sample times), computed here in C++.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/model/robot_model.h"
#include "../seed_scene.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks::test {

inline Scenario seedFiveBlockScenario() { return seedFiveBlockScene(); }

/// World pose of the tool at q.
inline Pose worldToolPose(const RobotModel& model, const Scenario& scenario, const JointVector& q) {
  return scenario.basePose() * toolPose(model, q);
}

/// A configuration putting the tool point at `target` (world) with the tool pointing straight down, by
/// damped least squares on our FK from a grid of seeds; the first converged one inside the limits.
inline JointVector toolDownIk(const RobotModel& model, const Scenario& scenario, const Eigen::Vector3d& target) {
  Eigen::Matrix3d goal_rotation;
  goal_rotation << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // tool z = world -z
  const auto error = [&](const JointVector& q) {
    const Pose p = worldToolPose(model, scenario, q);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target - p.translation();
    const Eigen::AngleAxisd r(goal_rotation * p.linear().transpose());
    e.tail<3>() = r.angle() * r.axis();
    return e;
  };
  const Eigen::Vector3d in_base = scenario.basePose().inverse() * target;
  const double heading = std::atan2(in_base.y(), in_base.x());
  for (double q1 : {heading, heading - M_PI / 2, heading + M_PI / 2})
    for (double q2 : {0.3, 0.8, -0.3})
      for (double q3 : {-2.5, -1.5, -3.0})
        for (double q5 : {0.8, -0.8}) {
          JointVector q{q1, q2, q3, 0.0, q5, 0.0};
          for (int iteration = 0; iteration < 200; ++iteration) {
            const Eigen::Matrix<double, 6, 1> e = error(q);
            if (e.norm() < 1e-12) break;
            Eigen::Matrix<double, 6, 6> jacobian;
            for (std::size_t j = 0; j < kDof; ++j) {
              JointVector dq = q;
              dq[j] += 1e-7;
              jacobian.col(static_cast<int>(j)) = (error(q) - error(dq)) / 1e-7;
            }
            const Eigen::Matrix<double, 6, 6> damped =
                jacobian * jacobian.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
            const Eigen::Matrix<double, 6, 1> step = jacobian.transpose() * damped.ldlt().solve(e);
            for (std::size_t j = 0; j < kDof; ++j) q[j] += step[static_cast<int>(j)];
          }
          if (error(q).norm() < 1e-10 && model.withinLimits(q)) return q;
        }
  throw std::runtime_error("viewer fixture: no tool-down configuration found for a target");
}

/// q at time t, interpolated as the page does: linear between the points around t, clamped at the ends.
inline JointVector interpolate(const std::vector<std::pair<double, JointVector>>& points, double t) {
  if (t <= points.front().first) return points.front().second;
  if (t >= points.back().first) return points.back().second;
  std::size_t hi = 1;
  while (points[hi].first <= t) ++hi;
  const auto& [ta, a] = points[hi - 1];
  const auto& [tb, b] = points[hi];
  const double s = (t - ta) / (tb - ta);
  JointVector q{};
  for (std::size_t j = 0; j < kDof; ++j) q[j] = a[j] + s * (b[j] - a[j]);
  return q;
}

inline nlohmann::json toJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline nlohmann::json toJson(const JointVector& q) { return nlohmann::json(std::vector<double>(q.begin(), q.end())); }
inline nlohmann::json rowMajor(const Pose& pose) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.push_back(pose.matrix()(r, c));
  return out;
}

struct ViewerFixture {
  std::string solution_json;  ///< the solution document
  nlohmann::json expected;    ///< {start, end, final: [{name, position}], samples: [{t, q, tool, blocks, current_move}]}
};

/// The whole five-block task with buffer places (the towers' blocks are under others), as a solution.
inline ViewerFixture makeViewerFixture(const RobotModel& model, const Scenario& scenario) {
  struct Task {
    std::string block;
    Eigen::Vector3d to;
    std::string onto;
  };
  const double h = scenario.block_height;
  const Eigen::Vector3d tower(scenario.goal->at.x(), scenario.goal->at.y(), h / 2);
  const std::vector<Task> tasks = {
      {"white", {0.35, 0.75, h / 2}, "table"}, {"blue", {0.05, 0.75, h / 2}, "table"},
      {"green", tower, "tower"},                {"red", {0.35, 0.6, h / 2}, "table"},
      {"yellow", tower + Eigen::Vector3d(0, 0, h), "tower"},     {"white", tower + Eigen::Vector3d(0, 0, 2 * h), "tower"},
      {"red", tower + Eigen::Vector3d(0, 0, 3 * h), "tower"},    {"blue", tower + Eigen::Vector3d(0, 0, 4 * h), "tower"}};
  // Transfers pass the near end of the wall, above the table's front edge.
  const JointVector via = toolDownIk(model, scenario, {0.0, 0.35, 0.4});
  const Eigen::Vector3d lift(0.0, 0.0, 0.1);

  std::vector<std::pair<double, JointVector>> points{{0.0, scenario.startConfiguration()}};
  // A segment sampled at a smooth time law, so the page's interpolation works between many points.
  const auto segment = [&](const JointVector& to, double duration) {
    const auto [t0, from] = points.back();
    for (int k = 1; k <= 8; ++k) {
      const double u = k / 8.0;
      const double s = u * u * (3.0 - 2.0 * u);
      JointVector q{};
      for (std::size_t j = 0; j < kDof; ++j) q[j] = from[j] + s * (to[j] - from[j]);
      points.emplace_back(t0 + u * duration, q);
    }
    return points.back().first;
  };

  segment(via, 1.5);  // from the start configuration to the first move's start (no move under way)

  std::vector<Eigen::Vector3d> position;
  for (const Block& b : scenario.blocks) position.push_back(b.position);
  nlohmann::json moves = nlohmann::json::array();
  nlohmann::json events = nlohmann::json::array();
  struct Hold {
    std::string block;
    double t_attach, t_detach;
    Pose offset;  // tool -> block
  };
  std::vector<Hold> holds;
  nlohmann::json panel_lines = nlohmann::json::array();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Task& task = tasks[i];
    const std::size_t b = static_cast<std::size_t>(scenario.blockIndex(task.block));
    const Eigen::Vector3d from = position[b];
    const JointVector above_pick = toolDownIk(model, scenario, from + lift);
    const JointVector pick = toolDownIk(model, scenario, from);
    const JointVector above_place = toolDownIk(model, scenario, task.to + lift);
    const JointVector place = toolDownIk(model, scenario, task.to);
    nlohmann::json motions = nlohmann::json::array();
    const double t_start = points.back().first;
    // The transfers' paths made three ways, each keeping its own clearance; the tool lines' status is "valid".
    const char* const methods[] = {"direct", "via-point", "planner"};
    int transfers = 0;
    const auto motion = [&](const char* kind, const JointVector& to, double duration) {
      const double t0 = points.back().first;
      const double t1 = segment(to, duration);
      const bool transfer = std::string(kind) == "transfer";
      nlohmann::json m = {{"kind", kind}, {"planner", "fixture"}, {"status", transfer ? "exact" : "valid"},
                          {"t_start", t0}, {"t_end", t1}};
      if (transfer) {
        m["method"] = methods[transfers % 3];
        m["min_clearance_m"] = 0.0213 - 0.001 * static_cast<double>(i) + 0.004 * transfers;
        ++transfers;
      }
      motions.push_back(m);
    };
    motion("transfer", above_pick, 1.5);
    motion("descend", pick, 0.5);
    const double t_attach = points.back().first;
    Pose block_pose = Pose::Identity();
    block_pose.translation() = from;
    const Pose offset = worldToolPose(model, scenario, pick).inverse() * block_pose;
    events.push_back({{"t", t_attach}, {"kind", "attach"}, {"block", task.block}});
    motion("lift", above_pick, 0.5);
    motion("transfer", via, 1.5);
    motion("transfer", above_place, 1.5);
    motion("descend", place, 0.5);
    const double t_detach = points.back().first;
    position[b] = (worldToolPose(model, scenario, place) * offset).translation();
    events.push_back({{"t", t_detach}, {"kind", "detach"}, {"block", task.block}, {"position", toJson(position[b])}});
    holds.push_back({task.block, t_attach, t_detach, offset});
    motion("lift", above_place, 0.5);
    const double duration = 7.03 + 0.31 * static_cast<double>(i), zone_ratio = 1.234 + 0.052 * static_cast<double>(i);
    moves.push_back({{"index", i}, {"block", task.block}, {"from", toJson(from)}, {"to", toJson(task.to)},
                     {"onto", task.onto}, {"t_start", t_start}, {"t_end", points.back().first},
                     {"duration_s", duration}, {"zone_ratio", zone_ratio},
                     {"arms", {{"pick", "right-up"}, {"place", "left-down"}}}, {"motions", motions}});
    // The move's line in the panel: its time against its bound, its transfers' least clearance (the first's,
    // 21.3 mm less a millimetre a move), its arms and how its paths were made; tool lines, being "valid", unnamed.
    char line[200];
    std::snprintf(line, sizeof line, "%.1f s (%.2f\u00d7 bound) \u00b7 clearance %.1f mm \u00b7 arms right-up/left-down "
                  "\u00b7 paths direct/via-point/planner", duration, zone_ratio, (0.0213 - 0.001 * static_cast<double>(i)) * 1e3);
    panel_lines.push_back(line);
  }
  segment(via, 1.5);
  segment(scenario.startConfiguration(), 1.5);

  nlohmann::json final_blocks = nlohmann::json::array();
  for (std::size_t b = 0; b < scenario.blocks.size(); ++b)
    final_blocks.push_back({{"name", scenario.blocks[b].name}, {"position", toJson(position[b])}});
  nlohmann::json trajectory_points = nlohmann::json::array();
  for (const auto& [t, q] : points) trajectory_points.push_back({{"t", t}, {"q", toJson(q)}});
  nlohmann::json joint_names = nlohmann::json::array();
  for (const Joint& j : model.joints()) joint_names.push_back(j.name);
  const nlohmann::json solution = {
      {"status", "solved"},
      {"scenario", scenario.name},
      {"urdf", model.source()},
      {"strategy", "fixture"},
      {"planner", "fixture"},
      {"seed", 1},
      {"moves", moves},
      {"events", events},
      {"final", {{"blocks", final_blocks}}},
      {"trajectory", {{"joint_names", joint_names}, {"zone_ratio", 1.5678}, {"points", trajectory_points}}},
      {"timing", {{"total_s", 0.0}, {"planning_s", 0.0}}}};

  // Expected page state at sample times: mid-segment, at and just after an attach, during a hold, at a
  // detach, and past the end; block positions from the holds' offsets, not from the events.
  const double end = points.back().first;
  std::vector<double> times = {0.0, 0.7, 1.77, end, end + 5.0};
  for (const Hold& hold : holds) {
    times.push_back(hold.t_attach);
    times.push_back(0.4 * hold.t_attach + 0.6 * hold.t_detach);
  }
  times.push_back(holds[2].t_detach);
  std::sort(times.begin(), times.end());
  nlohmann::json samples = nlohmann::json::array();
  for (double t : times) {
    const double clamped = std::min(t, end);
    const JointVector q = interpolate(points, clamped);
    const Pose tool = worldToolPose(model, scenario, q);
    nlohmann::json blocks = nlohmann::json::array();
    for (std::size_t b = 0; b < scenario.blocks.size(); ++b) {
      const std::string& name = scenario.blocks[b].name;
      Eigen::Vector3d p = scenario.blocks[b].position;
      for (const Hold& hold : holds) {
        if (hold.block != name || hold.t_attach > clamped) continue;
        p = clamped < hold.t_detach ? (tool * hold.offset).translation()
                                    : (worldToolPose(model, scenario, interpolate(points, hold.t_detach)) * hold.offset).translation();
      }
      blocks.push_back({{"name", name}, {"position", toJson(p)}});
    }
    nlohmann::json current = nullptr;
    for (std::size_t i = 0; i < moves.size(); ++i)
      if (moves[i]["t_start"].get<double>() <= clamped && clamped <= moves[i]["t_end"].get<double>()) current = i;
    samples.push_back({{"t", t}, {"q", toJson(q)}, {"tool", rowMajor(tool)}, {"blocks", blocks}, {"current_move", current}});
  }
  ViewerFixture fixture;
  fixture.solution_json = solution.dump(2);
  fixture.expected = {{"start", 0.0}, {"end", end}, {"final", final_blocks}, {"samples", samples},
                      {"panel", {{"meta", "1.57\u00d7 the zoned lower bound"}, {"moves", panel_lines}}}};
  return fixture;
}

/// The values a correct page shows for any solution document (e.g. a real one from `solve`): q interpolated
/// linearly, the tool pose from our FK, blocks replayed from the events (a held block keeps the pose relative
/// to the tool it had at attach; a detach puts it at the event's position). Samples at `count` evenly spaced
/// times, at every event and in the middle of every hold. "final" is the solution's final.blocks when it has
/// them, else the replayed end positions.
inline nlohmann::json expectedFromSolution(const RobotModel& model, const Scenario& scenario, const nlohmann::json& doc,
                                           int count = 7) {
  std::vector<std::pair<double, JointVector>> points;
  for (const auto& p : doc.at("trajectory").at("points")) {
    JointVector q{};
    for (std::size_t j = 0; j < kDof; ++j) q[j] = p.at("q").at(j).get<double>();
    points.emplace_back(p.at("t").get<double>(), q);
  }
  const nlohmann::json events = doc.value("events", nlohmann::json::array());
  const nlohmann::json& moves = doc.at("moves");
  const double start = points.front().first;
  double end = points.back().first;
  for (const auto& e : events) end = std::max(end, e.at("t").get<double>());
  for (const auto& m : moves) end = std::max(end, m.at("t_end").get<double>());

  std::vector<double> times;
  for (int k = 0; k < count; ++k) times.push_back(start + (end - start) * k / (count - 1));
  for (std::size_t i = 0; i < events.size(); ++i) {
    times.push_back(events[i].at("t").get<double>());
    if (i + 1 < events.size()) times.push_back(0.5 * (events[i].at("t").get<double>() + events[i + 1].at("t").get<double>()));
  }
  std::sort(times.begin(), times.end());

  const auto blocksAt = [&](double t) {
    std::vector<Eigen::Vector3d> position;
    for (const Block& b : scenario.blocks) position.push_back(b.position);
    int held = -1;
    Pose offset = Pose::Identity();
    for (const auto& e : events) {
      if (e.at("t").get<double>() > t) break;
      const int b = scenario.blockIndex(e.at("block").get<std::string>());
      const Pose tool = worldToolPose(model, scenario, interpolate(points, e.at("t").get<double>()));
      if (e.at("kind") == "attach") {
        Pose block = Pose::Identity();
        block.translation() = position[static_cast<std::size_t>(b)];
        offset = tool.inverse() * block;
        held = b;
      } else {
        position[static_cast<std::size_t>(b)] =
            e.contains("position") ? Eigen::Vector3d(e["position"][0], e["position"][1], e["position"][2])
                                   : (tool * offset).translation();
        held = -1;
      }
    }
    if (held >= 0) position[static_cast<std::size_t>(held)] = (worldToolPose(model, scenario, interpolate(points, t)) * offset).translation();
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t b = 0; b < scenario.blocks.size(); ++b)
      out.push_back({{"name", scenario.blocks[b].name}, {"position", toJson(position[b])}});
    return out;
  };

  nlohmann::json samples = nlohmann::json::array();
  for (double t : times) {
    const JointVector q = interpolate(points, t);
    nlohmann::json current = nullptr;
    for (std::size_t i = 0; i < moves.size(); ++i)
      if (moves[i].at("t_start").get<double>() <= t && t <= moves[i].at("t_end").get<double>())
        current = moves[i].contains("index") ? moves[i]["index"] : nlohmann::json(i);
    samples.push_back({{"t", t}, {"q", toJson(q)}, {"tool", rowMajor(worldToolPose(model, scenario, q))},
                       {"blocks", blocksAt(t)}, {"current_move", current}});
  }
  const bool has_final = doc.contains("final") && doc["final"].contains("blocks") && !doc["final"]["blocks"].empty();
  return {{"start", start}, {"end", end}, {"final", has_final ? doc["final"]["blocks"] : blocksAt(end)}, {"samples", samples}};
}

}  // namespace puma_blocks::test
