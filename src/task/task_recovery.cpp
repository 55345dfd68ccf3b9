#include "task_recovery.h"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "puma_blocks/common/cancellation.h"

namespace puma_blocks {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TaskAttempt attemptOf(const std::string& what, const TaskOptions& o, const TaskResult& r, double seconds) {
  TaskAttempt a{what, o.strategy, o.roomy_spots, r.solved, static_cast<int>(r.moves.size()), r.failure, seconds};
  if (!r.solved && r.failed_move >= 0) a.moves = r.failed_move + 1;
  return a;
}

// m: how near (centre to centre) a neighbour's block stands to a block no grasp reached for the recovery to set it
// aside first: the wrist, 9 cm across, reaches 4.5 cm beyond the tool point's line, a block 3 cm beyond its axis.
constexpr double kClearingRadius = 0.15;

// Where no grasp of a block was free where it stood (the failed move's pick): the blocks of the other stacks within
// kClearingRadius that stand above its level (what a wrist coming down to it meets), in the scene as given, tops
// first. Empty when there are none.
std::vector<int> neighboursToClear(const Scenario& scenario, const TaskResult& first) {
  std::vector<int> out;
  if (first.blocked_block < 0 || first.failed_move < 0) return out;
  const Eigen::Vector3d from = first.moves[static_cast<std::size_t>(first.failed_move)].from;
  for (std::size_t b = 0; b < scenario.blocks.size(); ++b) {
    const Eigen::Vector3d& p = scenario.blocks[b].position;
    const double apart = (p.head<2>() - from.head<2>()).norm();
    const bool in_tower = (p.head<2>() - scenario.goal->at).norm() < scenario.block_radius;
    if (static_cast<int>(b) != first.blocked_block && apart > scenario.block_radius && apart < kClearingRadius &&
        p.z() > from.z() + 1e-6 && !in_tower)
      out.push_back(static_cast<int>(b));
  }
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) {
    return scenario.blocks[static_cast<std::size_t>(a)].position.z() > scenario.blocks[static_cast<std::size_t>(b)].position.z();
  });
  return out;
}

// Neighbours set aside first, at most this many, are tried before the other alternatives: each can cost a move
// beyond the fewest, and past two the table strategy often needs fewer. More are tried after them, a last resort
// (a six-high stack 11 cm from the block: its top four set aside, two moves beyond the fewest).
constexpr std::size_t kClearedFirst = 2;

// The alternatives the recovery tries after the task as asked (`first`), in order.
std::vector<std::pair<std::string, TaskOptions>> alternatives(const TaskOptions& asked, const Scenario& scenario,
                                                              const TaskResult& first) {
  std::vector<std::pair<std::string, TaskOptions>> out;
  std::optional<std::pair<std::string, TaskOptions>> clearing;
  TaskOptions o = asked;
  if (asked.clear_first.empty()) {
    o.clear_first = neighboursToClear(scenario, first);
    if (!o.clear_first.empty()) {
      std::string what = "setting ";
      for (std::size_t i = 0; i < o.clear_first.size(); ++i)
        what += (i ? " and '" : "'") + scenario.blocks[static_cast<std::size_t>(o.clear_first[i])].name + "'";
      clearing.emplace(what + " aside first (clearing '" +
                           scenario.blocks[static_cast<std::size_t>(first.blocked_block)].name + "')",
                       o);
      if (o.clear_first.size() <= kClearedFirst) {
        out.push_back(std::move(*clearing));
        clearing.reset();
      }
    }
    o = asked;
  }
  if (asked.roomy_spots <= 0.0) {
    o.roomy_spots = kRoomySpot;
    out.emplace_back("roomy spots", o);
  }
  if (asked.strategy != "table") {
    o = asked;
    o.strategy = "table";
    out.emplace_back("table strategy", o);
    if (asked.roomy_spots <= 0.0) {
      o.roomy_spots = kRoomySpot;
      out.emplace_back("table strategy, roomy spots", o);
    }
  }
  if (clearing) out.push_back(std::move(*clearing));
  return out;
}

}  // namespace

TaskResult solveWithRecovery(const TaskRunner& runOnce, const Scenario& scenario, const TaskOptions& options,
                             TaskOptions& solved_with, std::chrono::steady_clock::time_point t0) {
  solved_with = options;
  TaskResult first = runOnce(options);
  first.attempts.push_back(attemptOf("as asked", options, first, secondsSince(t0)));
  // Only a move that geometry refused is worth another try: not a strategy without a plan, nor an interruption.
  const bool retry = !first.solved && first.failed_move >= 0 && options.task_time_limit > 0.0 && !cancelRequested();
  if (!retry) return first;
  for (const auto& [what, alternative] : alternatives(options, scenario, first)) {
    if (secondsSince(t0) >= options.task_time_limit || cancelRequested()) break;
    const auto ta = std::chrono::steady_clock::now();
    TaskResult r = runOnce(alternative);
    first.attempts.push_back(attemptOf(what, alternative, r, secondsSince(ta)));
    if (r.solved) {
      r.attempts = std::move(first.attempts);
      solved_with = alternative;
      return r;
    }
  }
  return first;
}

}  // namespace puma_blocks
