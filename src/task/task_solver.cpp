#include "puma_blocks/task/task_solver.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "puma_blocks/common/cancellation.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/common/parallel_for.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/task/arm_search.h"
#include "puma_blocks/task/background_timing.h"
#include "puma_blocks/task/grasp_candidates.h"
#include "puma_blocks/task/motion_measures.h"
#include "puma_blocks/task/blend_repair.h"
#include "puma_blocks/task/blocks_problem.h"
#include "puma_blocks/task/strategy.h"
#include "puma_blocks/task/pick_place.h"
#include "puma_blocks/task/run_recheck.h"
#include "puma_blocks/task/stacks.h"
#include "puma_blocks/task/table_spots.h"
#include "puma_blocks/task/trajectory_recheck.h"
#include "puma_blocks/trajectory/rest_to_rest_bound.h"
#include "task_recovery.h"

namespace puma_blocks {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string formatPoint(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

std::vector<int> goalIndices(const Scenario& scenario) {
  std::vector<int> goal;
  for (const std::string& name : scenario.goal->tower) goal.push_back(scenario.blockIndex(name));
  return goal;
}

// The blocks-world problem of the scene as it stands, with the table spots the geometry offers.
struct AbstractTask {
  std::vector<BlockStack> stacks;
  BlocksProblem problem;
  std::size_t free_spots = 0;
};

AbstractTask abstractTask(const Scenario& scenario, const WorldState& world) {
  AbstractTask task;
  task.stacks = identifyStacks(world.block_positions, scenario.block_radius);
  const Eigen::Vector2d destination = scenario.goal->at;
  const std::optional<std::size_t> at_destination = stackAt(task.stacks, destination, scenario.block_radius);
  std::vector<Eigen::Vector2d> bases;
  for (const BlockStack& s : task.stacks) bases.push_back(s.base);
  const Eigen::Vector2d centre = scenario.table.center.head<2>();
  task.free_spots = packSpots(freeTableSpots(scenario, bases, destination, centre), scenario.block_radius).size();
  task.problem = makeBlocksProblemFromStacks(task.stacks, at_destination, goalIndices(scenario), task.free_spots);
  const SpotGrid grid = tableSpotGrid(scenario);
  task.problem.table_length_cells = grid.columns;
  task.problem.table_breadth_cells = grid.rows;
  return task;
}

// Where a move's block lands, and on what.
struct Landing {
  std::vector<Eigen::Vector3d> candidates;  ///< several only for a new table spot (nearest first)
  ObjectId support;
  std::string onto;
};

// The first collision the re-check found: in which motion, when, where.
struct CheckFailure {
  std::size_t motion = 0;
  double t = 0.0;
  JointVector q{};
};

class TaskRun {
 public:
  TaskRun(std::shared_ptr<const RobotModel> robot, const Scenario& scenario, const SelfCollisionMatrix& matrix,
          const TaskOptions& options)
      : scenario_(scenario), options_(options), world_(WorldState::initial(scenario)) {
    context_.robot = std::move(robot);
    context_.scenario = &scenario_;
    context_.scene = SceneGeometry::of(scenario_);
    context_.self_collision = &matrix;
    context_.options = &options_;
    context_.margin = options_.margin;
    context_.base = scenario.basePose();
    for (const char* finger : {"finger_left", "finger_right"}) {
      const int link = context_.robot->linkIndex(finger);
      if (link >= 0) context_.finger_links.push_back(link);
    }
  }

  TaskResult run();

 private:
  JointVector startConfiguration() const;
  Landing landing(const Move& move, const BlocksState& state) const;
  std::vector<Eigen::Vector2d> roomySpots(const std::vector<Eigen::Vector2d>& spots, int moving,
                                          const BlocksState& state) const;
  bool executeMoves(const Plan& plan, BlocksState state, JointVector& q, int first = 0, int total = -1);
  bool clearFirst(JointVector& q);
  void useSpotsOfTask();
  MovePlan planWithMargin(const JointVector& q, const MoveSpec& spec, MoveRecord& rec);
  void record(int move_index, std::vector<PlannedMotion> motions);
  void timeAndCheck();
  void assignTimes(const Trajectory& trajectory, const std::vector<std::pair<int, int>>& ranges);
  std::vector<CheckFailure> checkTrajectory(const Trajectory& trajectory, std::vector<bool>& valid);
  RecheckOptions recheckOptions() const;
  // The collisions the re-checks ahead found, at their times on `trajectory`, whose first timing took every run
  // from `runs`.
  std::vector<CheckFailure> aheadFailures(const Trajectory& trajectory, const SpanTimings& runs,
                                          const std::vector<std::pair<int, int>>& ranges,
                                          const std::vector<std::optional<RecheckResult>>& ahead) const;
  // The runs of `segments` (all the motions') timed, each motion re-checked on its run and each run's blends
  // repaired (in `segments`), here: what the background timing does while the task plans, where it could not. The
  // checks' time is added to `check_s`.
  struct AheadWork {
    std::unique_ptr<SpanTimings> timings;
    std::vector<std::optional<RecheckResult>> checks;
    std::vector<std::optional<MotionMeasures>> measures;
    int blends_reduced = 0;  // corners the runs' own repair rounded less (in the segments given)
  };
  AheadWork timeAndCheckRuns(std::vector<PathSegment>& segments, double& check_s) const;
  MeasureSpec measureSpec(const PlannedMotion& m) const;
  void reportCheckFailure(std::size_t motion, double t, const JointVector& q);
  // Each motion's lengths and clearance: on its run (`ahead[i]` where it holds, the run measured before blend repair
  // and not changed since), or on the trajectory where it is in no run of `runs`.
  void measureMotions(const SpanTimings& runs, const std::vector<std::pair<int, int>>& ranges,
                      const std::vector<std::optional<MotionMeasures>>& ahead);
  void measureDurations();
  void checkGoal();

  Scenario scenario_;
  TaskOptions options_;
  TaskContext context_;
  WorldState world_;
  AbstractTask task_;
  std::map<int, Eigen::Vector2d> spot_xy_;
  std::vector<PlannedMotion> motions_;   // in execution order, all moves
  std::vector<int> motion_move_;         // the move index of each entry of motions_
  TaskResult result_;
  // Times the motions recorded while the next are planned (on a second thread, where there is one).
  std::unique_ptr<BackgroundTiming> background_timing_;
};

JointVector TaskRun::startConfiguration() const {
  const JointVector q = scenario_.startConfiguration();
  const std::string field = scenario_.start ? "robot.start" : "default start (qr)";
  if (!context_.robot->withinLimits(q))
    throw InputError(scenario_.file, field, "is outside the joint limits");
  const CollisionChecker checker(context_.robot, scenario_, world_, *context_.self_collision);
  if (!checker.isValid(q)) {
    std::string pairs;
    for (const CollisionPair& p : checker.report(q).pairs) pairs += " " + p.first + "-" + p.second;
    throw InputError(scenario_.file, field, "is in collision:" + pairs);
  }
  return q;
}

Landing TaskRun::landing(const Move& move, const BlocksState& state) const {
  const double h = scenario_.block_height;
  const double z0 = scenario_.tableTop() + 0.5 * h;
  Landing l;
  switch (move.to.kind) {
    case Target::Kind::Tower: {
      const auto& tower = state.destination;
      l.candidates = {Eigen::Vector3d(scenario_.goal->at.x(), scenario_.goal->at.y(), z0 + h * tower.size())};
      l.support = tower.empty() ? ObjectId{ObjectId::Kind::Table, 0} : ObjectId{ObjectId::Kind::Block, tower.back()};
      l.onto = "tower";
      break;
    }
    case Target::Kind::OntoBlock: {
      l.candidates = {world_.block_positions[static_cast<std::size_t>(move.to.block)] + Eigen::Vector3d(0, 0, h)};
      l.support = ObjectId{ObjectId::Kind::Block, move.to.block};
      l.onto = scenario_.blocks[static_cast<std::size_t>(move.to.block)].name;
      break;
    }
    case Target::Kind::Table: {
      l.support = ObjectId{ObjectId::Kind::Table, 0};
      l.onto = "table";
      const auto known = spot_xy_.find(move.to.stack);
      if (known != spot_xy_.end()) {
        l.candidates = {Eigen::Vector3d(known->second.x(), known->second.y(), z0)};
        break;
      }
      // A new spot: clear of every block now on the table and of every spot already in use, near the block.
      std::vector<Eigen::Vector2d> occupied;
      for (std::size_t b = 0; b < world_.block_positions.size(); ++b) occupied.push_back(world_.block_positions[b].head<2>());
      for (const auto& [id, xy] : spot_xy_) occupied.push_back(xy);
      const Eigen::Vector2d near = world_.block_positions[static_cast<std::size_t>(move.block)].head<2>();
      // Nearest first, but each candidate a block's width and margin from those before it: the grid's neighbours
      // of a spot the arm cannot place at mostly fail for the same reason (the wall, a neighbour), so the next
      // try should be somewhere else.
      std::vector<Eigen::Vector2d> spots = freeTableSpots(scenario_, occupied, scenario_.goal->at, near);
      if (options_.roomy_spots > 0.0) spots = roomySpots(spots, move.block, state);
      for (const Eigen::Vector2d& xy : packSpots(spots, scenario_.block_radius))
        l.candidates.push_back(Eigen::Vector3d(xy.x(), xy.y(), z0));
      break;
    }
  }
  return l;
}

// The spots at least TaskOptions::roomy_spots from every block not yet in the tower (but `moving`), in their order;
// all of them where none is that far.
std::vector<Eigen::Vector2d> TaskRun::roomySpots(const std::vector<Eigen::Vector2d>& spots, int moving,
                                                 const BlocksState& state) const {
  std::vector<bool> placed(world_.block_positions.size(), false);
  for (int b : state.destination) placed[static_cast<std::size_t>(b)] = true;
  std::vector<Eigen::Vector2d> roomy;
  for (const Eigen::Vector2d& xy : spots) {
    bool ok = true;
    for (std::size_t b = 0; b < world_.block_positions.size() && ok; ++b)
      if (!placed[b] && static_cast<int>(b) != moving)
        ok = (world_.block_positions[b].head<2>() - xy).norm() >= options_.roomy_spots;
    if (ok) roomy.push_back(xy);
  }
  return roomy.empty() ? spots : roomy;
}

void TaskRun::record(int move_index, std::vector<PlannedMotion> motions) {
  for (PlannedMotion& m : motions) {
    if (!isToolLine(m.record.kind) && !m.waypoints.empty()) {
      const std::string kind = toString(m.record.kind);
      const std::string name = move_index < 0 ? kind : "move" + std::to_string(move_index + 1) + "-" + kind;
      result_.transfers.push_back(MotionQuery{name, m.waypoints.front(), m.waypoints.back(), m.checker->world()});
    }
    result_.polish.changed += m.record.polish_saved_s > 0.0;
    result_.polish.saved_s += m.record.polish_saved_s;
    result_.polish.time_s += m.record.polish_time_s;
    result_.polish.timings += m.record.polish_timings;
    if (background_timing_) background_timing_->add(m.segments, m.checker, measureSpec(m));
    motions_.push_back(std::move(m));
    motion_move_.push_back(move_index);
  }
}

// The move with the full margin; where its geometry leaves no room for it, with half, then none (unless strict).
MovePlan TaskRun::planWithMargin(const JointVector& q, const MoveSpec& spec, MoveRecord& rec) {
  MovePlan plan;
  for (double margin : {options_.margin, 0.5 * options_.margin, 0.0}) {
    context_.margin = margin;
    MovePlan next = planPickPlace(context_, world_, q, spec);
    next.addTimesOf(plan);
    plan = std::move(next);
    rec.margin = margin;
    if (plan.ok || options_.strict_margin || options_.margin == 0.0) break;
  }
  context_.margin = options_.margin;
  return plan;
}

// The plan's moves are numbered from `first` of `total` (-1: unknown, the moves that clear a neighbour first).
bool TaskRun::executeMoves(const Plan& plan, BlocksState state, JointVector& q, int first, int total) {
  constexpr int kMaxSpotsTried = 8;
  const std::string of = total >= 0 ? " of " + std::to_string(total) : "";
  for (int i = 0; i < static_cast<int>(plan.moves.size()); ++i) {
    const Move& move = plan.moves[static_cast<std::size_t>(i)];
    const int k = first + i;
    const std::string& name = scenario_.blocks[static_cast<std::size_t>(move.block)].name;
    MoveRecord rec;
    rec.index = k;
    rec.block = name;
    rec.from = world_.block_positions[static_cast<std::size_t>(move.block)];
    const Landing landing = this->landing(move, state);
    rec.onto = landing.onto;
    MovePlan mp;
    mp.failure = "no free table spot for '" + name + "'";
    std::string first_failure;
    int tried = 0;
    for (const Eigen::Vector3d& to : landing.candidates) {
      if (++tried > kMaxSpotsTried) break;
      MovePlan attempt = planWithMargin(q, MoveSpec{k, move.block, to, landing.support}, rec);
      result_.timing.grasps_s += attempt.grasps_s;
      result_.timing.scenes_s += attempt.scenes_s;
      result_.timing.ik_s += attempt.ik_s;
      result_.timing.tool_lines_s += attempt.tool_lines_s;
      result_.timing.planning_s += attempt.planning_s;
      rec.planning_time_s += attempt.planning_s;
      mp = std::move(attempt);
      if (mp.ok) {
        rec.to = to;
        rec.grasp = toString(mp.grasp);
        rec.arms = mp.arms;
        break;
      }
      if (tried == 1) first_failure = mp.failure;
      if (mp.no_grasp) break;
    }
    // Where several spots were tried, the nearest one's reason is the one to show (the farther ones often fail
    // only for being far), with how many others failed too.
    if (!mp.ok && tried > 1 && !mp.no_grasp) {
      const int others = std::min(tried, kMaxSpotsTried) - 1;
      mp.failure = first_failure + " (and " + std::to_string(others) + " other table spot" + (others > 1 ? "s" : "") +
                   " tried)";
    }
    for (const PlannedMotion& m : mp.motions) {
      rec.motions.push_back(m.record);
      rec.path_length += m.record.path_length;
    }
    result_.moves.push_back(rec);
    if (!mp.ok) {
      result_.failed_move = k;
      if (mp.no_grasp) result_.blocked_block = move.block;
      result_.failure = "move " + std::to_string(k + 1) + of + " (" + name + " to " +
                        landing.onto + "): " + mp.failure;
      if (options_.progress) options_.progress(result_.failure);
      // Keep what was planned before the failure: the failed move's motions are recorded but not executed.
      return false;
    }
    if (move.to.kind == Target::Kind::Table && !spot_xy_.count(move.to.stack)) spot_xy_[move.to.stack] = rec.to.head<2>();
    record(k, std::move(mp.motions));
    world_.block_positions[static_cast<std::size_t>(move.block)] = rec.to;
    applyMove(state, move);
    context_.last_released = move.block;
    q = mp.q_end;
    if (options_.progress) {
      std::ostringstream line;
      line.precision(1);
      line << std::fixed << "move " << k + 1 << of << ": " << name << " " << formatPoint(rec.from) << " -> "
           << landing.onto << " " << formatPoint(rec.to) << "  planned in " << rec.planning_time_s * 1e3 << " ms";
      options_.progress(line.str());
    }
  }
  return true;
}


// The table spots of task_'s stacks, by spot id: where a Table move to a known spot lands.
void TaskRun::useSpotsOfTask() {
  spot_xy_.clear();
  for (std::size_t id = 0; id < task_.problem.spot_stack.size(); ++id)
    spot_xy_[static_cast<int>(id)] = task_.stacks[task_.problem.spot_stack[id]].base;
}

// TaskOptions::clear_first: each block to a new table spot, planned and executed like any move.
bool TaskRun::clearFirst(JointVector& q) {
  BlocksState state = task_.problem.initial;
  Plan clearing;
  for (int b : options_.clear_first) {
    const std::optional<Location> at = state.find(b);
    const std::optional<int> spot = state.freeSpot();
    if (!at || at->stack == kDestinationStack || !state.isClear(b) || !spot) {
      result_.failure = "setting '" + scenario_.blocks[static_cast<std::size_t>(b)].name +
                        "' aside first: it is not the top of a stack on the table, or no spot is free";
      return false;
    }
    Move m;
    m.block = b;
    m.from = *at;
    m.to.kind = Target::Kind::Table;
    m.to.stack = *spot;
    applyMove(state, m);
    clearing.moves.push_back(m);
  }
  return executeMoves(clearing, task_.problem.initial, q);
}

TaskResult TaskRun::run() {
  const Clock::time_point t0 = Clock::now();
  if (!scenario_.goal) throw InputError(scenario_.file, "goal", "is missing: solve needs a goal tower");
  const JointVector start = startConfiguration();
  JointVector q = start;
  if ((options_.threads == 0 ? defaultThreads() : options_.threads) > 1)
    background_timing_ = std::make_unique<BackgroundTiming>(
        options_.limits, options_.timing,
        options_.recheck_ahead ? std::optional<RecheckOptions>(recheckOptions()) : std::nullopt,
        /*repair_blends=*/options_.recheck_ahead);

  const Clock::time_point ts = Clock::now();
  task_ = abstractTask(scenario_, world_);
  Plan plan = planMoves(task_.problem, options_.strategy);
  result_.timing.strategy_s = secondsSince(ts);
  result_.lower_bound = plan.lower_bound;  // of the scene as given, whatever is set aside first
  result_.strategy = options_.strategy;
  result_.roomy_spots = options_.roomy_spots;
  result_.strategy_rule = plan.rule;
  useSpotsOfTask();

  bool ok = plan.solved;
  int first = 0;
  if (ok && !options_.clear_first.empty()) {
    ok = clearFirst(q);
    if (ok) {
      // The strategy plans the rest from the scene the clearing moves left.
      first = static_cast<int>(options_.clear_first.size());
      const Clock::time_point tr = Clock::now();
      task_ = abstractTask(scenario_, world_);
      plan = planMoves(task_.problem, options_.strategy);
      result_.timing.strategy_s += secondsSince(tr);
      result_.strategy_rule = plan.rule;
      useSpotsOfTask();
      ok = plan.solved;
    }
  }
  if (!ok && result_.failure.empty()) {
    result_.failure = "strategy '" + options_.strategy + "' found no plan: " + plan.reason;
  } else if (ok) {
    ok = executeMoves(plan, task_.problem.initial, q, first, first + static_cast<int>(plan.moves.size()));
  }
  if (ok && options_.return_home) {
    bool home_ok = false;
    std::vector<int> zone;
    if (context_.last_released >= 0) zone.push_back(context_.last_released);
    PlannedMotion home;
    // The way home starts from the last retreat's top, moving: it is timed with that line's last chord.
    std::vector<PathSegment> from_retreat;
    if (!motions_.empty() && !motions_.back().segments.empty()) from_retreat = {motions_.back().segments.back()};
    for (double margin : {options_.margin, 0.5 * options_.margin, 0.0}) {
      context_.margin = margin;
      home = planTransfer(context_, world_, q, start, MotionKind::Home, -1, home_ok, zone, from_retreat);
      result_.timing.planning_s += home.record.planning_time_s;
      result_.home_margin = margin;
      if (home_ok || options_.strict_margin || options_.margin == 0.0) break;
    }
    if (home_ok && !from_retreat.empty()) {
      polishTransfer(context_, home, from_retreat, {});
      result_.timing.planning_s += home.record.polish_time_s;
    }
    context_.margin = options_.margin;
    if (home_ok) {
      record(-1, {home});
    } else {
      ok = false;
      result_.failure = "return to the start configuration: " + home.record.planner + " " + home.record.status +
                        " (" + home.record.message + ")";
    }
  }
  result_.final_positions = world_.block_positions;
  timeAndCheck();
  if (ok && result_.failure.empty()) checkGoal();
  result_.solved = ok && result_.failure.empty();
  result_.timing.total_s = secondsSince(t0);
  return std::move(result_);
}

// Whether a segment in `changed` lies in a span that the motion with segments `range` is part of.
bool spanChanged(const Trajectory& t, const std::pair<int, int>& range, const std::vector<int>& changed) {
  for (const Trajectory::Span& span : t.spans) {
    if (span.last_segment < range.first || span.first_segment > range.second) continue;
    for (int k : changed)
      if (k >= span.first_segment && k <= span.last_segment) return true;
  }
  return false;
}

void TaskRun::timeAndCheck() {
  const Clock::time_point t0 = Clock::now();
  std::vector<PathSegment> segments;
  std::vector<std::pair<int, int>> ranges;  // segment index range of each motion
  for (const PlannedMotion& m : motions_) {
    const int first = static_cast<int>(segments.size());
    segments.insert(segments.end(), m.segments.begin(), m.segments.end());
    ranges.emplace_back(first, static_cast<int>(segments.size()) - 1);
  }
  if (segments.empty()) return;
  double check_s = 0.0;
  std::vector<CheckFailure> failures;
  // Only the spans whose corners changed are checked again: the others' geometry is the same.
  std::vector<bool> motion_valid(motions_.size(), false);
  // Each round's trajectory is checked where it is, not copied into the result first (half a megabyte a round on
  // seed-5); the last round's is moved there.
  // Most motions were re-checked on their runs as those were timed, and the runs' blends repaired, in the background
  // while the task planned.
  std::unique_ptr<SpanTimings> prepared;
  std::vector<std::optional<RecheckResult>> ahead;
  std::vector<std::optional<MotionMeasures>> measured;  // on the runs, ahead; dropped where blend repair changes a run
  int reduced_ahead = 0;  // corners the runs' repair rounded less, ahead
  if (background_timing_) {
    prepared = background_timing_->finish();
    ahead = background_timing_->checks();
    measured = background_timing_->measures();
    // The runs were repaired as they were timed: their segments time as the thread left them.
    const std::vector<double> deviations = background_timing_->deviations();
    for (std::size_t k = 0; k < deviations.size() && k < segments.size(); ++k)
      segments[k].blend_deviation = deviations[k];
    reduced_ahead = background_timing_->blendsReduced();
  }
  background_timing_.reset();
  if (!prepared && options_.recheck_ahead) {
    AheadWork work = timeAndCheckRuns(segments, check_s);
    prepared = std::move(work.timings);
    ahead = std::move(work.checks);
    measured = std::move(work.measures);
    reduced_ahead = work.blends_reduced;
  }
  // The runs the last round keeps, for measuring the motions on them.
  if (!prepared) prepared = std::make_unique<SpanTimings>();
  measured.resize(motions_.size());
  for (const std::optional<RecheckResult>& r : ahead) {
    if (!r) continue;
    result_.checked_states += r->exact_checks;
    result_.recheck_bounds += r->bounds;
  }
  bool first_round = true;
  BlendRepair repaired = timeWithBlendRepair(
      segments, options_.limits, options_.timing, [&](const Trajectory& t, const std::vector<int>& changed) {
        assignTimes(t, ranges);
        const Clock::time_point t1 = Clock::now();
        std::vector<CheckFailure> known;  // collisions found ahead, on this trajectory
        if (first_round) {
          first_round = false;
          if (prepared) known = aheadFailures(t, *prepared, ranges, ahead);
          for (std::size_t i = 0; i < motions_.size() && i < ahead.size(); ++i) motion_valid[i] = ahead[i] && ahead[i]->valid;
        } else {
          for (std::size_t i = 0; i < motions_.size(); ++i) {
            if (!spanChanged(t, ranges[i], changed)) continue;
            motion_valid[i] = false;
            measured[i].reset();
          }
        }
        // The motions found colliding ahead are not checked again: their collisions are known.
        std::vector<bool> skip = motion_valid;
        for (const CheckFailure& f : known) skip[f.motion] = true;
        failures = checkTrajectory(t, skip);
        for (std::size_t i = 0; i < motions_.size(); ++i) motion_valid[i] = skip[i];
        for (const CheckFailure& f : known) motion_valid[f.motion] = false;
        failures.insert(failures.end(), known.begin(), known.end());
        std::stable_sort(failures.begin(), failures.end(),
                         [](const CheckFailure& x, const CheckFailure& y) { return x.motion < y.motion; });
        check_s += secondsSince(t1);
        std::vector<double> times;
        for (const CheckFailure& f : failures) times.push_back(f.t);
        return times;
      },
      /*max_rounds=*/64, prepared.get(), /*check_unsampled=*/true);
  result_.trajectory = std::move(repaired.trajectory);
  result_.blends_reduced = reduced_ahead + repaired.reduced;
  if (!failures.empty()) reportCheckFailure(failures.front().motion, failures.front().t, failures.front().q);
  // Clearances and lengths are measured on the final runs, and counted with the checks.
  const Clock::time_point tm = Clock::now();
  measureMotions(*prepared, ranges, measured);
  check_s += secondsSince(tm);
  result_.timing.check_s = check_s;
  result_.timing.timing_s = secondsSince(t0) - check_s;
}

void TaskRun::assignTimes(const Trajectory& trajectory, const std::vector<std::pair<int, int>>& ranges) {
  result_.events.clear();
  std::map<int, std::size_t> record_index;  // next record to fill per move
  for (std::size_t i = 0; i < motions_.size(); ++i) {
    const double a = trajectory.segment_times[static_cast<std::size_t>(ranges[i].first)].t0;
    const double b = trajectory.segment_times[static_cast<std::size_t>(ranges[i].second)].t1;
    motions_[i].record.t_start = a;
    motions_[i].record.t_end = b;
    const int move = motion_move_[i];
    if (move < 0) continue;
    MoveRecord& rec = result_.moves[static_cast<std::size_t>(move)];
    std::size_t& r = record_index[move];
    rec.motions[r].t_start = a;
    rec.motions[r].t_end = b;
    if (r == 0) rec.t_start = a;
    rec.t_end = b;
    ++r;
    const MotionKind kind = motions_[i].record.kind;
    const Eigen::Vector3d at = kind == MotionKind::Descend ? rec.from : rec.to;
    if (kind == MotionKind::Descend) result_.events.push_back(TaskEvent{b, "attach", rec.block, at});
    if (kind == MotionKind::Lower) result_.events.push_back(TaskEvent{b, "detach", rec.block, at});
  }
}

void TaskRun::reportCheckFailure(std::size_t motion, double t, const JointVector& q) {
  if (!result_.failure.empty()) return;
  const PlannedMotion& m = motions_[motion];
  std::ostringstream why;
  why.precision(3);
  why << std::fixed << "final re-check of the timed trajectory: " << toString(m.record.kind) << " at t = " << t
      << " s collides:";
  for (const CollisionPair& p : m.checker->report(q).pairs) why << " " << p.first << "-" << p.second;
  result_.failure = why.str();
  result_.failed_move = motion_move_[motion];
}

std::vector<CheckFailure> TaskRun::aheadFailures(const Trajectory& trajectory, const SpanTimings& runs,
                                                 const std::vector<std::pair<int, int>>& ranges,
                                                 const std::vector<std::optional<RecheckResult>>& ahead) const {
  // A run taken from `runs` starts where its span does: a state found colliding on the run alone is on the
  // trajectory that much later.
  std::vector<CheckFailure> failures;
  for (std::size_t i = 0; i < ahead.size() && i < ranges.size(); ++i) {
    if (!ahead[i] || ahead[i]->valid) continue;
    const auto first = static_cast<std::size_t>(ranges[i].first), last = static_cast<std::size_t>(ranges[i].second);
    const std::optional<std::size_t> run = runs.keptRun(first, last);
    const auto span = std::find_if(trajectory.spans.begin(), trajectory.spans.end(), [&](const Trajectory::Span& x) {
      return run && x.first_segment == static_cast<int>(*run);
    });
    if (span == trajectory.spans.end()) continue;  // not taken as checked: checked again on the trajectory
    failures.push_back(CheckFailure{i, span->t0 + ahead[i]->t, ahead[i]->q});
  }
  return failures;
}

RecheckOptions TaskRun::recheckOptions() const {
  RecheckOptions recheck;
  recheck.check_step = options_.check_step;
  recheck.acceleration = options_.limits.accelerationLimits();
  return recheck;
}

MeasureSpec TaskRun::measureSpec(const PlannedMotion& m) const {
  // Distance queries cost ten validity checks or more: transfers get 24 samples, tool lines (short, slow) 6.
  constexpr int kTransferClearanceSamples = 24, kToolLineClearanceSamples = 6;
  MeasureSpec spec;
  spec.robot = context_.robot;
  spec.base = scenario_.basePose();
  // Clearance from the scene as it is (the checker's padding is the margin, added back).
  spec.scene = m.clearance_checker ? m.clearance_checker : m.checker;
  spec.clearance_samples = isToolLine(m.record.kind) ? kToolLineClearanceSamples : kTransferClearanceSamples;
  return spec;
}

TaskRun::AheadWork TaskRun::timeAndCheckRuns(std::vector<PathSegment>& segments, double& check_s) const {
  auto timings = std::make_unique<SpanTimings>();
  RunRecheck runs(recheckOptions(), options_.timing.dt);
  for (const PlannedMotion& m : motions_) runs.add(m.segments.size(), m.checker, measureSpec(m));
  RunRecheck::Repair repair{segments, options_.limits, options_.timing};
  try {
    const std::size_t timed = timings->prepare(segments, 0, options_.limits, options_.timing);
    const Clock::time_point t0 = Clock::now();
    runs.check(*timings, timed, repair);
    check_s += secondsSince(t0);
  } catch (const InputError&) {
    // Segments that do not time are reported by the timing that follows (the corners rounded so far stay so).
  }
  return {std::move(timings), runs.results(), runs.measures(), repair.reduced};
}

// The first collision of every motion that has one (in order), empty when the trajectory is free. Motions marked
// valid are skipped; those found free are marked.
std::vector<CheckFailure> TaskRun::checkTrajectory(const Trajectory& trajectory, std::vector<bool>& valid) {
  // Every motion re-checked on its own scene, along the timed trajectory: continuously where distance bounds
  // vouch for it, state by state finer than the planner checked where they cannot. The motions are independent
  // (each checker is immutable), so they are checked side by side and gathered in order.
  const RecheckOptions recheck = recheckOptions();
  std::vector<std::size_t> pending;
  for (std::size_t index = 0; index < motions_.size(); ++index)
    if (!valid[index]) pending.push_back(index);
  // Longest first, so that no thread is left with a long transfer when the others are done.
  std::vector<std::size_t> order(pending.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  const auto span = [&](std::size_t k) {
    return motions_[pending[k]].record.t_end - motions_[pending[k]].record.t_start;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return span(x) > span(y); });
  std::vector<RecheckResult> checked(pending.size());
  parallelFor(order.size(), options_.threads, [&](std::size_t o) {
    const std::size_t k = order[o];
    const PlannedMotion& m = motions_[pending[k]];
    // Blend repair hands over its rounds unsampled: each motion samples its own stretch.
    const bool unsampled = trajectory.points.empty();
    const Trajectory window =
        unsampled ? sampleWindow(trajectory, options_.timing.dt, m.record.t_start, m.record.t_end) : Trajectory{};
    const Trajectory& sampled = unsampled ? window : trajectory;
    const auto [a, b] = sampleCover(sampled, m.record.t_start, m.record.t_end);
    checked[k] = recheckTrajectory(*m.checker, sampled, a, b, recheck);
  });
  std::vector<CheckFailure> failures;
  for (std::size_t k = 0; k < pending.size(); ++k) {
    const RecheckResult& r = checked[k];
    result_.checked_states += r.exact_checks;
    result_.recheck_bounds += r.bounds;
    if (!r.valid)
      failures.push_back(CheckFailure{pending[k], r.t, r.q});
    else
      valid[pending[k]] = true;
  }
  return failures;
}

void TaskRun::measureMotions(const SpanTimings& runs, const std::vector<std::pair<int, int>>& ranges,
                             const std::vector<std::optional<MotionMeasures>>& ahead) {
  const Trajectory& trajectory = result_.trajectory;
  // Each motion's own stretch of time on the trajectory, for one in no run: shared blend arcs split in the middle.
  const std::size_t n = motions_.size();
  std::vector<double> own(n + 1, 0.0);
  own[n] = trajectory.duration();
  for (std::size_t i = 1; i < n; ++i)
    own[i] = 0.5 * (motions_[i - 1].record.t_end + motions_[i].record.t_start);
  // A motion is measured on its run alone from t = 0, as the runs are measured ahead (its samples then do not
  // depend on how long the motions before it take), so that what is reported is the same with or without that.
  parallelFor(n, options_.threads, [&](std::size_t i) {
    PlannedMotion& m = motions_[i];
    MotionRecord& rec = m.record;
    MotionMeasures measures;
    const auto first = static_cast<std::size_t>(ranges[i].first), end = static_cast<std::size_t>(ranges[i].second) + 1;
    const std::optional<std::size_t> run = first < end ? runs.keptRun(first, end - 1) : std::nullopt;
    if (ahead[i] && run) {
      measures = *ahead[i];
    } else if (run) {
      measures = measureOnRun(measureSpec(m), runs.runTrajectory(*run, options_.timing.dt), *run, first, end);
    } else {
      measures = measureMotion(measureSpec(m), trajectory, own[i], own[i + 1], rec.t_start, rec.t_end);
    }
    rec.joint_length = measures.joint_length;
    rec.tool_length = measures.tool_length;
    rec.min_clearance = measures.min_clearance;
  });
  double min_clearance = std::numeric_limits<double>::infinity();
  std::map<int, std::size_t> record_index;
  for (std::size_t i = 0; i < n; ++i) {
    const MotionRecord& rec = motions_[i].record;
    if (!isToolLine(rec.kind)) min_clearance = std::min(min_clearance, rec.min_clearance);
    if (motion_move_[i] >= 0) {
      MoveRecord& move = result_.moves[static_cast<std::size_t>(motion_move_[i])];
      move.motions[record_index[motion_move_[i]]++] = rec;
    }
  }
  result_.min_clearance = std::isfinite(min_clearance) ? min_clearance : 0.0;
  measureDurations();
}

void TaskRun::measureDurations() {
  // The rests the task imposes: the start, each grasp (end of a descend), each release (end of a lower), the end.
  // Each grasp and release is reached and left along its straight zone, which the zoned bound accounts for.
  const Trajectory& trajectory = result_.trajectory;
  const KinematicLimits& limits = options_.limits;
  double t_rest = 0.0;
  std::vector<JointVector> leave{trajectory.points.front().q};  // from the last rest outward
  std::vector<JointVector> grasp_arrive, grasp_leave;
  result_.duration_s = trajectory.duration();
  result_.bound_s = result_.zone_bound_s = 0.0;
  for (std::size_t i = 0; i < motions_.size(); ++i) {
    const PlannedMotion& m = motions_[i];
    const MotionKind kind = m.record.kind;
    if (kind == MotionKind::Descend) grasp_arrive = m.zone;
    if (kind == MotionKind::Lift) grasp_leave = m.zone;
    if (kind != MotionKind::Lower) continue;
    const std::vector<JointVector>& release_arrive = m.zone;
    const double bound = restToRestBound(leave.front(), grasp_arrive.front(), limits) +
                         restToRestBound(grasp_leave.front(), release_arrive.front(), limits);
    const double zoned = zonedRestToRestBound(leave, grasp_arrive, limits) +
                         zonedRestToRestBound(grasp_leave, release_arrive, limits);
    for (MoveRecord& move : result_.moves)
      if (move.index == motion_move_[i]) {
        move.duration_s = m.record.t_end - t_rest;
        move.bound_s = bound;
        move.zone_bound_s = zoned;
      }
    result_.bound_s += bound;
    result_.zone_bound_s += zoned;
    t_rest = m.record.t_end;
    leave = i + 1 < motions_.size() && motions_[i + 1].record.kind == MotionKind::Retreat ? motions_[i + 1].zone
                                                                                 : release_arrive;
  }
  const std::vector<JointVector> end{trajectory.points.back().q};
  result_.home_duration_s = trajectory.duration() - t_rest;
  result_.home_bound_s = restToRestBound(leave.front(), end.front(), limits);
  result_.home_zone_bound_s = zonedRestToRestBound(leave, end, limits);
  result_.bound_s += result_.home_bound_s;
  result_.zone_bound_s += result_.home_zone_bound_s;
}

void TaskRun::checkGoal() {
  const double h = scenario_.block_height;
  const double z0 = scenario_.tableTop() + 0.5 * h;
  const auto& tower = scenario_.goal->tower;
  for (std::size_t k = 0; k < tower.size(); ++k) {
    const Eigen::Vector3d want(scenario_.goal->at.x(), scenario_.goal->at.y(), z0 + h * k);
    const Eigen::Vector3d& got = result_.final_positions[static_cast<std::size_t>(scenario_.blockIndex(tower[k]))];
    if ((got - want).norm() > 1e-6) {
      result_.failure = "final check: block '" + tower[k] + "' ends at " + formatPoint(got) + ", expected " +
                        formatPoint(want);
      return;
    }
  }
}

}  // namespace

TaskResult solveTask(std::shared_ptr<const RobotModel> robot, const Scenario& scenario,
                     const SelfCollisionMatrix& self_collision, const TaskOptions& options) {
  const Clock::time_point t0 = Clock::now();
  TaskOptions solved_with;
  // With the arm search the tries are compared unpolished, and only the arms it keeps are polished.
  TaskOptions first = options;
  if (options.arm_search > 0) first.polish = 0;
  const TaskRunner runOnce = [&](const TaskOptions& o) { return TaskRun(robot, scenario, self_collision, o).run(); };
  TaskResult r = solveWithRecovery(runOnce, scenario, first, solved_with, t0);
  if (r.solved && options.arm_search > 0 && !cancelRequested()) {
    r = searchArms(robot, scenario, self_collision, solved_with, std::move(r));
    if (options.polish > 0 && !cancelRequested())
      r = polishSearchedArms(robot, scenario, self_collision, solved_with, options.polish, std::move(r));
  }
  r.timing.total_s = secondsSince(t0);
  return r;
}

}  // namespace puma_blocks
