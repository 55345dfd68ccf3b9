#include "puma_blocks/task/arm_search.h"

#include <algorithm>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "puma_blocks/common/cancellation.h"
#include "puma_blocks/common/parallel_for.h"
#include "puma_blocks/model/inverse_kinematics.h"

namespace puma_blocks {

namespace {

/// IkBranch::index() & 3: the shoulder and the elbow.
constexpr int kArms = 4;

/// Changes tried side by side: a fixed number, so that the search takes the same steps on any number of threads.
constexpr std::size_t kChunk = 8;

std::vector<MoveArms> armsOf(const TaskResult& r) {
  std::vector<MoveArms> arms;
  for (const MoveRecord& m : r.moves) arms.push_back(m.arms);
  return arms;
}

// Every single change of `arms`: another arm at one pick or one place, move by move.
std::vector<std::vector<MoveArms>> neighbours(const std::vector<MoveArms>& arms) {
  std::vector<std::vector<MoveArms>> out;
  for (std::size_t k = 0; k < arms.size(); ++k) {
    for (int side = 0; side < 2; ++side) {
      for (int arm = 0; arm < kArms; ++arm) {
        std::vector<MoveArms> changed = arms;
        int& slot = side == 0 ? changed[k].pick : changed[k].place;
        if (slot == arm) continue;
        slot = arm;
        out.push_back(std::move(changed));
      }
    }
  }
  // Two at once: a move's pick and place, and a place and the next move's pick, both to one arm (the transfer
  // between them is the one an arm change pays for).
  for (std::size_t k = 0; k < arms.size(); ++k) {
    for (int arm = 0; arm < kArms; ++arm) {
      if (arms[k].pick != arm && arms[k].place != arm) {
        std::vector<MoveArms> changed = arms;
        changed[k] = MoveArms{arm, arm};
        out.push_back(std::move(changed));
      }
      if (k + 1 < arms.size() && arms[k].place != arm && arms[k + 1].pick != arm) {
        std::vector<MoveArms> changed = arms;
        changed[k].place = arm;
        changed[k + 1].pick = arm;
        out.push_back(std::move(changed));
      }
    }
  }
  return out;
}

// The solve of one try: no recovery (the moves are those that solved), no progress lines, and one thread, for the
// tries themselves run side by side (a solve's answer is the same with any number).
TaskOptions tryOptions(const TaskOptions& solved_with, const std::vector<MoveArms>& arms) {
  TaskOptions o = solved_with;
  o.arms = arms;
  o.arm_search = 0;
  o.task_time_limit = 0.0;
  o.progress = nullptr;
  o.threads = 1;
  return o;
}

// "arm search: move 8 place right-up -> left-up; motion 66.19 s -> 64.75 s (96 solves)"
std::string changeText(const TaskResult& from, const TaskResult& to, int solves) {
  std::ostringstream text;
  text << "arm search:";
  const char* separator = " ";
  const auto change = [&](std::size_t k, const char* what, int a, int b) {
    if (a == b) return;
    text << separator << "move " << k + 1 << " " << what << " " << armName(a) << " -> " << armName(b);
    separator = ", ";
  };
  for (std::size_t k = 0; k < from.moves.size() && k < to.moves.size(); ++k) {
    change(k, "pick", from.moves[k].arms.pick, to.moves[k].arms.pick);
    change(k, "place", from.moves[k].arms.place, to.moves[k].arms.place);
  }
  text.precision(2);
  text << std::fixed << "; motion " << from.duration_s << " s -> " << to.duration_s << " s (" << solves << " solves)";
  return text.str();
}

}  // namespace

TaskResult searchArms(const std::shared_ptr<const RobotModel>& robot, const Scenario& scenario,
                      const SelfCollisionMatrix& self_collision, const TaskOptions& solved_with, TaskResult solved) {
  TaskResult best = std::move(solved);
  ArmSearchReport report;
  report.initial_duration_s = best.duration_s;
  int budget = solved_with.arm_search;
  // The changes are tried kChunk at a time, in order, going on from where the last kept change was: the best of a
  // chunk that shortens the motion is kept at once, and the search ends when a whole pass keeps none.
  std::size_t next = 0;      // of the current neighbours
  std::size_t unchanged = 0;  // tried since the last change
  std::vector<std::vector<MoveArms>> all = neighbours(armsOf(best));
  while (budget > 0 && unchanged < all.size() && !cancelRequested()) {
    std::vector<std::vector<MoveArms>> tries;
    while (tries.size() < kChunk && static_cast<int>(tries.size()) < budget && tries.size() + unchanged < all.size())
      tries.push_back(all[(next + tries.size()) % all.size()]);
    // The best try so far by (duration, index): the same winner whatever order the threads finish in.
    std::mutex mutex;
    std::optional<TaskResult> winner;
    std::size_t winner_index = 0;
    parallelFor(tries.size(), solved_with.threads, [&](std::size_t i) {
      TaskResult r = solveTask(robot, scenario, self_collision, tryOptions(solved_with, tries[i]));
      if (!r.solved) return;
      const std::lock_guard<std::mutex> lock(mutex);
      if (!winner || r.duration_s < winner->duration_s || (r.duration_s == winner->duration_s && i < winner_index)) {
        winner = std::move(r);
        winner_index = i;
      }
    });
    budget -= static_cast<int>(tries.size());
    report.solves += static_cast<int>(tries.size());
    // The tolerance keeps a change that gains nothing measurable from counting as one.
    if (winner && winner->duration_s < best.duration_s - 1e-6) {
      if (solved_with.progress) solved_with.progress(changeText(best, *winner, report.solves));
      winner->attempts = std::move(best.attempts);
      best = std::move(*winner);
      ++report.changes;
      // Go on from the same place in the list of the new arms' changes (the single ones come first, as many).
      next = (next + winner_index + 1) % all.size();
      all = neighbours(armsOf(best));
      unchanged = 0;
    } else {
      next = (next + tries.size()) % all.size();
      unchanged += tries.size();
    }
  }
  best.arm_search = report;
  return best;
}

TaskResult polishSearchedArms(const std::shared_ptr<const RobotModel>& robot, const Scenario& scenario,
                              const SelfCollisionMatrix& self_collision, const TaskOptions& solved_with, int polish,
                              TaskResult searched) {
  TaskOptions options = tryOptions(solved_with, armsOf(searched));
  options.polish = polish;
  options.threads = solved_with.threads;  // one solve: every thread the search had
  TaskResult polished = solveTask(robot, scenario, self_collision, options);
  if (!polished.solved) return searched;
  polished.attempts = std::move(searched.attempts);
  polished.arm_search = searched.arm_search;
  return polished;
}

}  // namespace puma_blocks
