#include "puma_blocks/bench/benchmark_runner.h"

#include <algorithm>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/config.h>
#include <ompl/util/Console.h>
#include <ompl/util/String.h>
#include <ompl/util/Time.h>

#include "puma_blocks/bench/benchmark_convergence.h"
#include "puma_blocks/common/cancellation.h"
#include "puma_blocks/common/parallel_for.h"
#include "puma_blocks/planning/planner_registry.h"
#include "puma_blocks/planning/planning_setup.h"
#include "puma_blocks/planning/seed_sequence.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace puma_blocks {

namespace {

using Experiment = ot::Benchmark::CompleteExperiment;
using PlannerExperiment = ot::Benchmark::PlannerExperiment;

// Runs a planner unchanged and counts the checks its solve() makes. OMPL's Benchmark checks the solution path
// (twice) and simplifies it on the same checkers before its post-run event, so the checkers' totals would mix
// those checks in; the counts are taken around solve() instead. So is the time of solve() alone: Benchmark's own
// `time` also holds the start and the join of the thread that evaluates its time limit, which sleeps in 1 ms
// steps, so a run waits 0 to ~1.4 ms for it to end: most of `time` for a planner that solves in 0.2 ms.
class CheckCountingPlanner : public ob::Planner {
 public:
  explicit CheckCountingPlanner(const PlanningSetup& setup)
      : ob::Planner(setup.planner->getSpaceInformation(), setup.planner->getName()),
        inner_(setup.planner),
        validity_(setup.validity),
        motion_(setup.motion) {
    specs_ = inner_->getSpecs();
    params_.include(inner_->params());
    plannerProgressProperties_ = inner_->getPlannerProgressProperties();
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    const std::uint64_t v0 = validity_->checks(), m0 = motion_->motionChecks(), r0 = motion_->rakedStates();
    const ompl::time::point t0 = ompl::time::now();
    // Ctrl-C (requestCancel) ends the run at the planner's next check, like Benchmark's time limit.
    const ob::PlannerStatus status = inner_->solve(
        ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition([] { return cancelRequested(); })));
    valid_checks_ = validity_->checks() - v0;
    motion_checks_ = motion_->motionChecks() - m0;
    raked_states_ = motion_->rakedStates() - r0;
    solve_s_ = ompl::time::seconds(ompl::time::now() - t0);
    return status;
  }
  void setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) override {
    ob::Planner::setProblemDefinition(pdef);
    inner_->setProblemDefinition(pdef);
  }
  void setup() override {
    ob::Planner::setup();
    if (!inner_->isSetup()) inner_->setup();
  }
  void clear() override {
    ob::Planner::clear();
    inner_->clear();
  }
  void getPlannerData(ob::PlannerData& data) const override { inner_->getPlannerData(data); }
  void printProperties(std::ostream& out) const override { inner_->printProperties(out); }
  void printSettings(std::ostream& out) const override { inner_->printSettings(out); }

  std::uint64_t validChecks() const { return valid_checks_; }
  std::uint64_t motionChecks() const { return motion_checks_; }
  /// States the motion validator checked with the sphere model, in batches (0 with the fcl checker).
  std::uint64_t rakedStates() const { return raked_states_; }
  /// Wall-clock seconds of the last solve(), the planner's search alone.
  double solveSeconds() const { return solve_s_; }

 private:
  ob::PlannerPtr inner_;
  std::shared_ptr<const ArmValidityChecker> validity_;
  std::shared_ptr<const ArmMotionValidator> motion_;
  std::uint64_t valid_checks_ = 0, motion_checks_ = 0, raked_states_ = 0;
  double solve_s_ = 0.0;
};

// Benchmark keeps its results in a protected member; this gives a merged experiment to its log writer.
class ExperimentLog : public ot::Benchmark {
 public:
  ExperimentLog(og::SimpleSetup& setup, const Experiment& experiment) : ot::Benchmark(setup) { exp_ = experiment; }
};

struct Unit {
  std::size_t query = 0;
  std::size_t planner = 0;
  unsigned int run = 0;
  bool first = false;  // the first run of this planner on this query here: its log entry describes the setup
};

// One run of one planner: its own setup, seeded, through its own Benchmark.
Experiment runUnit(const std::shared_ptr<const CollisionChecker>& checker, const MotionQuery& query,
                   const std::string& planner, const Unit& unit, const BenchmarkSettings& settings) {
  const unsigned int run = unit.run;
  PlanOptions options;
  options.planner = planner;
  options.max_step = settings.max_step;
  options.seed = runSeed(settings.seed, run);
  options.checker = settings.checker;
  const PlanningSetup setup = makePlanningSetup(checker, query.from, query.to, options,
                                                unit.first ? SetupDescription::Sampled : SetupDescription::Brief);
  auto counting = std::make_shared<CheckCountingPlanner>(setup);

  ot::Benchmark benchmark(*setup.simple);
  benchmark.addPlanner(counting);
  const ob::SpaceInformationPtr si = setup.simple->getSpaceInformation();
  const ob::GoalPtr goal = setup.simple->getGoal();
  benchmark.setPostRunEvent([&](const ob::PlannerPtr& p, ot::Benchmark::RunProperties& props) {
    props["valid checks INTEGER"] = std::to_string(counting->validChecks());
    props["motion checks INTEGER"] = std::to_string(counting->motionChecks());
    props["raked states INTEGER"] = std::to_string(counting->rakedStates());
    props["solve time REAL"] = ompl::toString(counting->solveSeconds());
    props["run index INTEGER"] = std::to_string(run);
    props["run seed INTEGER"] = std::to_string(options.seed);
    if (props.find("solution difference REAL") == props.end()) {
      ob::PlannerData data(si);
      p->getPlannerData(data);
      props["solution difference REAL"] = ompl::toString(remainingDistance(data, *goal));
    }
  });
  ot::Benchmark::Request request(settings.time_limit, settings.memory_limit_mb, 1);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = settings.simplify;
  benchmark.benchmark(request);
  return benchmark.getRecordedExperimentData();
}

// The first unit's setup description, with the planner properties of the other planners' first units.
std::string mergedSetupInfo(const std::vector<const Experiment*>& firsts) {
  static const std::string marker = "Properties of benchmarked planners:";
  std::string info = firsts.front()->setupInfo;
  for (std::size_t i = 1; i < firsts.size(); ++i) {
    if (firsts[i] == nullptr) continue;
    const std::string& other = firsts[i]->setupInfo;
    const std::size_t at = other.find(marker);
    if (at != std::string::npos) info += other.substr(at + marker.size() + 1);
  }
  return info;
}

// Planners without a run (an interrupted sweep) are dropped; false when none has one.
bool dropPlannersWithoutRuns(Experiment& merged, std::vector<const Experiment*>& firsts) {
  std::size_t kept = 0;
  for (std::size_t p = 0; p < merged.planners.size(); ++p) {
    if (firsts[p] == nullptr) continue;
    if (kept != p) {  // a self move-assignment would empty the vectors
      merged.planners[kept] = std::move(merged.planners[p]);
      firsts[kept] = firsts[p];
    }
    ++kept;
  }
  merged.planners.resize(kept);
  firsts.resize(kept);
  return kept > 0;
}

std::optional<Experiment> mergeQuery(const std::vector<Unit>& units, const std::vector<Experiment>& results,
                                     std::size_t query, const std::string& query_name,
                                     const BenchmarkSettings& settings, ompl::time::point start) {
  Experiment merged;
  merged.name = settings.scenario_name + ":" + query_name;
  merged.planners.resize(settings.planners.size());
  std::vector<const Experiment*> firsts(settings.planners.size(), nullptr);
  merged.totalDuration = 0.0;
  for (std::size_t i = 0; i < units.size(); ++i) {
    if (units[i].query != query) continue;
    const Experiment& unit = results[i];
    PlannerExperiment& into = merged.planners[units[i].planner];
    if (unit.planners.empty()) continue;
    const PlannerExperiment& from = unit.planners.front();
    if (firsts[units[i].planner] == nullptr) {
      firsts[units[i].planner] = &unit;
      into.name = from.name;
      into.common = from.common;
      into.progressPropertyNames = from.progressPropertyNames;
    }
    into.runs.insert(into.runs.end(), from.runs.begin(), from.runs.end());
    into.runsProgressData.insert(into.runsProgressData.end(), from.runsProgressData.begin(),
                                 from.runsProgressData.end());
    merged.totalDuration += unit.totalDuration;
  }
  // Every run records its planner, even one that failed (OMPL catches and logs the error); a planner has no run
  // only when the sweep was interrupted before its first one here.
  if (!dropPlannersWithoutRuns(merged, firsts)) return std::nullopt;
  const Experiment& first = *firsts.front();
  merged.setupInfo = mergedSetupInfo(firsts);
  merged.host = first.host;
  merged.cpuInfo = first.cpuInfo;
  merged.maxTime = settings.time_limit;
  merged.maxMem = settings.memory_limit_mb;
  merged.runCount = static_cast<unsigned int>(merged.planners.front().runs.size());
  merged.startTime = start;
  merged.seed = static_cast<std::uint_fast32_t>(settings.seed);
  merged.parameters["scenario STRING"] = settings.scenario_name;
  merged.parameters["query STRING"] = query_name;
  merged.parameters["seed INTEGER"] = std::to_string(settings.seed);
  merged.parameters["checker STRING"] = toString(settings.checker);
  merged.parameters["shard STRING"] =
      std::to_string(settings.shard_index + 1) + "/" + std::to_string(settings.shard_count);
  return merged;
}

void checkSettings(const BenchmarkSettings& settings) {
  if (settings.planners.empty()) throw std::invalid_argument("no planner to benchmark");
  if (settings.runs == 0) throw std::invalid_argument("runs must be at least 1");
  if (settings.threads == 0) throw std::invalid_argument("threads must be at least 1");
  if (settings.shard_count == 0 || settings.shard_index >= settings.shard_count)
    throw std::invalid_argument("shard index must be below the shard count");
  const std::vector<std::string> known = plannerNames();
  for (const std::string& p : settings.planners)
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(1));
      makePlanner(p, si);  // throws the InputError that lists the valid names
    }
}

}  // namespace

std::uint64_t runSeed(std::uint64_t seed, unsigned int run) { return deriveSeed(seed, run); }

bool inShard(std::size_t query, unsigned int run, const BenchmarkSettings& settings) {
  const std::size_t pair = query * settings.runs + run;
  return pair % settings.shard_count == settings.shard_index;
}

std::vector<Experiment> runBenchmark(std::shared_ptr<const RobotModel> robot, const Scenario& scenario,
                                     const SelfCollisionMatrix& self_collision,
                                     const std::vector<MotionQuery>& queries, const BenchmarkSettings& settings) {
  checkSettings(settings);
  const ompl::time::point start = ompl::time::now();
  std::vector<std::shared_ptr<const CollisionChecker>> checkers;
  for (const MotionQuery& q : queries)
    checkers.push_back(std::make_shared<const CollisionChecker>(robot, scenario, q.world, self_collision));

  std::vector<Unit> units;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    bool first = true;
    for (unsigned int r = 0; r < settings.runs; ++r) {
      if (!inShard(q, r, settings)) continue;
      for (std::size_t p = 0; p < settings.planners.size(); ++p) units.push_back(Unit{q, p, r, first});
      first = false;
    }
  }

  std::vector<Experiment> results(units.size());
  std::mutex report;
  std::size_t done = 0;
  // Benchmark::benchmark() silences OMPL's console and restores what it found; concurrent runs can leave the
  // wrong handler behind, so the one in place now is put back at the end.
  ompl::msg::OutputHandler* const handler = ompl::msg::getOutputHandler();
  try {
    parallelFor(units.size(), settings.threads, [&](std::size_t i) {
      if (cancelRequested()) return;  // after Ctrl-C the runs not started yet are skipped
      const Unit& u = units[i];
      Experiment run = runUnit(checkers[u.query], queries[u.query], settings.planners[u.planner], u, settings);
      // A run that saw Ctrl-C may have been cut short: its numbers are not a run's, so it is dropped.
      if (!cancelRequested()) results[i] = std::move(run);
      std::lock_guard<std::mutex> lock(report);
      ++done;
      if (settings.progress) settings.progress(done, units.size());
    });
  } catch (...) {
    ompl::msg::useOutputHandler(handler);
    throw;
  }
  ompl::msg::useOutputHandler(handler);

  std::vector<Experiment> experiments;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const bool any = std::any_of(units.begin(), units.end(), [q](const Unit& u) { return u.query == q; });
    if (!any) continue;
    if (std::optional<Experiment> merged = mergeQuery(units, results, q, queries[q].name, settings, start))
      experiments.push_back(std::move(*merged));
  }
  return experiments;
}

bool writeBenchmarkLog(const Experiment& experiment, std::ostream& out) {
  // The writer needs a setup to exist but reads nothing from it.
  og::SimpleSetup placeholder(std::make_shared<ob::RealVectorStateSpace>(1));
  std::ostringstream log;
  if (!ExperimentLog(placeholder, experiment).saveResultsToStream(log)) return false;
  // OMPL writes its version from the OMPL_VERSION string, which Debian's build leaves empty (its numeric parts
  // are set): the line is filled in from those, so ompl_benchmark_statistics records which OMPL ran.
  std::string text = log.str();
  const std::string empty = "OMPL version \n", line = "OMPL version " + omplVersion() + "\n";
  if (const std::size_t at = text.find(empty); at != std::string::npos) text.replace(at, empty.size(), line);
  out << text;
  return static_cast<bool>(out);
}

std::string omplVersion() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

}  // namespace puma_blocks
