#pragma once
// Benchmarking planners on a scenario's queries through OMPL's own ompl::tools::Benchmark, one seeded run at a
// time, on several threads or as one slice (shard) of a larger sweep, with results that depend on the seeds only.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <ompl/tools/benchmark/Benchmark.h>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/planning/motion_query.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks {

/// \brief Settings of a benchmark sweep. Plain struct with defaults.
struct BenchmarkSettings {
  std::vector<std::string> planners{"rrt", "rrtconnect"};  ///< names from plannerNames()
  unsigned int runs = 10;           ///< runs of every planner on every query, in the whole sweep (all shards)
  double time_limit = 5.0;          ///< s per run
  double memory_limit_mb = 4096.0;  ///< OMPL's per-run memory limit (MB)
  std::uint64_t seed = 1;           ///< run r of every planner on every query uses the seed runSeed(seed, r)
  double max_step = 0.005;          ///< m, motion checking resolution (PlanOptions::max_step)
  bool simplify = true;             ///< let OMPL simplify each solution ("simplified solution ..." properties)
  StateChecker checker = StateChecker::Fcl;  ///< how the planners check states (PlanOptions::checker)
  unsigned int threads = 1;         ///< runs made at once
  unsigned int shard_index = 0;     ///< this process runs slice shard_index (0-based) ...
  unsigned int shard_count = 1;     ///< ... of shard_count disjoint slices
  std::string scenario_name;        ///< the "scenario" experiment parameter
  /// Called after every run with the runs done and the runs of this shard (from the worker threads, one call at
  /// a time). May be empty.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// \brief The seed of run `run` (0-based) of a sweep seeded with `seed`: deriveSeed(seed, run).
std::uint64_t runSeed(std::uint64_t seed, unsigned int run);

/// \brief Whether run `run` of query `query` (indices into the sweep) belongs to the settings' shard. The
/// (query, run) pairs are dealt round-robin, so every shard gets every planner's runs of the pairs it holds.
bool inShard(std::size_t query, unsigned int run, const BenchmarkSettings& settings);

/// \brief Runs every planner `settings.runs` times on every query (the runs of this shard only) and returns one
/// OMPL experiment per query that has runs in this shard, in query order.
///
/// Each run is its own ompl::tools::Benchmark over a SimpleSetup built by makePlanningSetup() with the run's seed,
/// so a run's results depend on (query, planner, run index, seed) only, whatever the thread count or shard.
/// Besides OMPL's properties, every run records "valid checks INTEGER" and "motion checks INTEGER" (made by the
/// planner's solve(), not by OMPL's checks and simplification afterwards), "run index INTEGER", "run seed
/// INTEGER" and, where OMPL leaves it out (no path at all), "solution difference REAL" = remainingDistance().
/// Experiment parameters: scenario, query, seed, shard ("I/N", 1-based). The planners keep the order given, the
/// runs their index order. "time", "memory" (process-wide, as OMPL measures it) and "simplification time" are
/// wall-clock values and vary between repetitions.
/// After requestCancel() (Ctrl-C) the runs in progress stop at their planner's next check and are dropped, no new
/// run starts, and the runs completed before it are returned (queries and planners without one left out; each
/// planner's runs keep their indices, so the log says which were made). \throws InputError for an unknown planner name; std::invalid_argument for runs, threads
/// or shard out of range.
std::vector<ompl::tools::Benchmark::CompleteExperiment> runBenchmark(std::shared_ptr<const RobotModel> robot,
                                                                    const Scenario& scenario,
                                                                    const SelfCollisionMatrix& self_collision,
                                                                    const std::vector<MotionQuery>& queries,
                                                                    const BenchmarkSettings& settings);

/// \brief Writes an experiment in OMPL's benchmark log format (what `ompl_benchmark_statistics` reads), through
/// ompl::tools::Benchmark::saveResultsToStream. \returns false when it has no planners or the stream fails.
bool writeBenchmarkLog(const ompl::tools::Benchmark::CompleteExperiment& experiment, std::ostream& out);

/// \brief The installed OMPL's version, "major.minor.patch" (the log's "OMPL version" line).
std::string omplVersion();

}  // namespace puma_blocks
