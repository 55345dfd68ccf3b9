// puma-blocks bench: OMPL planners compared on the motions of a scenario's task, through OMPL's Benchmark.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bench_progress.h"
#include "command.h"
#include "options.h"
#include "puma_blocks/common/cancellation.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/io/atomic_file.h"
#include "puma_blocks/bench/benchmark_queries.h"
#include "puma_blocks/bench/benchmark_runner.h"
#include "puma_blocks/planning/planner_registry.h"
#include "scene_loading.h"

namespace puma_blocks::cli {

namespace {

using Experiment = ompl::tools::Benchmark::CompleteExperiment;

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<std::string> plannersFrom(const po::variables_map& vm) {
  std::vector<std::string> planners = splitList(vm["planners"].as<std::string>());
  for (std::string& p : planners) p = canonicalPlannerName(p);
  if (planners.empty()) throw UsageError("--planners: expected a comma-separated list, e.g. rrt,rrtconnect");
  const std::vector<std::string> known = plannerNames();
  for (std::size_t i = 0; i < planners.size(); ++i) {
    if (std::find(known.begin(), known.end(), planners[i]) == known.end())
      throw UsageError("--planners: unknown planner '" + planners[i] + "'; expected some of: " + joinedPlannerNames());
    if (std::find(planners.begin(), planners.begin() + static_cast<long>(i), planners[i]) != planners.begin() + static_cast<long>(i))
      throw UsageError("--planners: '" + planners[i] + "' is named twice");
  }
  return planners;
}

unsigned int positive(const po::variables_map& vm, const std::string& key) {
  const long value = vm[key].as<long>();
  if (value < 1 || value > 10'000'000) throw UsageError("--" + key + ": expected a positive whole number, got " + std::to_string(value));
  return static_cast<unsigned int>(value);
}

// "--shard I/N", 1 <= I <= N, into the 0-based index and the count.
void shardFrom(const po::variables_map& vm, BenchmarkSettings& settings) {
  if (!vm.count("shard")) return;
  const std::string text = vm["shard"].as<std::string>();
  unsigned long i = 0, n = 0;
  char slash = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> i >> slash >> n) || slash != '/' || (in >> extra) || n < 1 || i < 1 || i > n || n > 1'000'000)
    throw UsageError("--shard: expected I/N with 1 <= I <= N (the I-th of N slices), got '" + text + "'");
  settings.shard_index = static_cast<unsigned int>(i - 1);
  settings.shard_count = static_cast<unsigned int>(n);
}

std::vector<MotionQuery> selectQueries(const BenchmarkQuerySet& set, const std::string& wanted) {
  if (set.queries.empty())
    throw UsageError("the scenario gives no queries: " + set.task_failure +
                     " (bench measures the transfers of its solved task and the scenario's 'queries')");
  if (wanted == "all") return set.queries;
  for (const MotionQuery& q : set.queries)
    if (q.name == wanted) return {q};
  throw UsageError("--query: no query '" + wanted + "'; this scenario has: all, " + queryNames(set.queries));
}

// FILE.log for one query; FILE.QUERY.log for each of several.
std::string logPath(const std::string& out, const std::string& query, bool several) {
  if (!several) return out;
  const std::string suffix = ".log";
  const bool has_suffix = out.size() > suffix.size() && out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0;
  return (has_suffix ? out.substr(0, out.size() - suffix.size()) : out) + "." + query + suffix;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double number(const ompl::tools::Benchmark::RunProperties& run, const std::string& key) {
  const auto it = run.find(key);
  if (it == run.end() || it->second.empty()) return std::nan("");
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return std::nan("");
  }
}

void printSummary(const std::vector<Experiment>& experiments) {
  // OMPL's time, then the planner's solve() alone (OMPL's also waits for its time-limit thread: up to ~1.4 ms).
  std::printf("%-28s %-22s %5s %7s %30s %15s %14s %12s\n", "query", "planner", "runs", "solved",
              "time s: median [q1, q3]", "solve() s: med", "length rad", "valid checks");
  for (const Experiment& e : experiments) {
    const std::string query = e.parameters.at("query STRING");
    for (const auto& p : e.planners) {
      std::vector<double> times, solves, lengths, checks;
      std::size_t solved = 0;
      for (const auto& run : p.runs) {
        times.push_back(number(run, "time REAL"));
        solves.push_back(number(run, "solve time REAL"));
        checks.push_back(number(run, "valid checks INTEGER"));
        if (number(run, "solved BOOLEAN") == 1.0) {
          ++solved;
          lengths.push_back(number(run, "solution length REAL"));
        }
      }
      char time_text[64];
      std::snprintf(time_text, sizeof time_text, "%.4f [%.4f, %.4f]", quantile(times, 0.5), quantile(times, 0.25),
                    quantile(times, 0.75));
      std::printf("%-28s %-22s %5zu %6.0f%% %30s %15.5f %14.3f %12.0f\n", query.c_str(), p.name.c_str(),
                  p.runs.size(),
                  p.runs.empty() ? 0.0 : 100.0 * static_cast<double>(solved) / static_cast<double>(p.runs.size()),
                  time_text, quantile(solves, 0.5), quantile(lengths, 0.5), quantile(checks, 0.5));
    }
  }
}

// `several`: more than one query was asked for (the names do not change when an interrupted sweep has fewer).
void writeLogs(const std::vector<Experiment>& experiments, const std::string& out, bool several) {
  for (const Experiment& e : experiments) {
    const std::string path = logPath(out, e.parameters.at("query STRING"), several);
    std::ostringstream text;
    if (!writeBenchmarkLog(e, text)) throw InputError(path, "", "could not format the benchmark log");
    writeFileAtomically(path, text.str());
    std::fprintf(stderr, "bench: wrote %s\n", path.c_str());
  }
}

// Ctrl-C before any run: nothing to keep.
int interrupted() {
  std::fprintf(stderr, "puma-blocks bench: interrupted; nothing written\n");
  return kExitInterrupted;
}

std::size_t runCount(const std::vector<Experiment>& experiments) {
  std::size_t n = 0;
  for (const Experiment& e : experiments)
    for (const auto& p : e.planners) n += p.runs.size();
  return n;
}

}  // namespace

int runBench(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()
      ("help", "show this help (with SCENARIO: also its query names)")
      ("planners", po::value<std::string>()->default_value("rrt,rrtconnect"), "comma-separated OMPL planner names")
      ("runs", po::value<long>()->default_value(10), "runs of every planner on every query")
      ("time-limit", po::value<double>(), "seconds per run (default: the scenario's planning time limit)")
      ("seed", po::value<std::uint64_t>(), "base seed; run r uses a seed derived from it and r (default: the scenario's)")
      ("query", po::value<std::string>()->default_value("all"), "NAME of one query, or all")
      ("checker", po::value<std::string>()->default_value("spheres"), kCheckerHelp)
      ("threads", po::value<long>()->default_value(1), "runs made at once")
      ("shard", po::value<std::string>(), "I/N: run only the I-th of N disjoint slices of the runs")
      ("out", po::value<std::string>(), "write OMPL's benchmark log to FILE.log (FILE.QUERY.log for each of several)")
      ("list", "print the scenario's query names and exit")
      ("quiet", "no progress on stderr")
      ("scenario", po::value<std::string>(), "scenario file");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const po::variables_map vm = parseArguments(args, options, positional);
  const bool help = vm.count("help") > 0;
  if (help) {
    printCommandHelp(std::cout, "bench",
                     "SCENARIO [--planners rrt,rrtconnect,...] [--runs N] [--time-limit S] [--seed N] [--query NAME|all]\n"
                     "       [--checker spheres|fcl] [--threads K] [--shard I/N] [--out FILE.log] [--list] [--quiet]",
                     "Benchmarks OMPL planners (ompl::tools::Benchmark) on the transfer motions of the scenario's solved\n"
                     "task (solved once with RRTConnect and --seed) and on the queries the scenario names. Prints a\n"
                     "summary; --out writes OMPL's log: `ompl_benchmark_statistics FILE.log -d out.db` reads it.\n"
                     "Results depend on the seeds only: the same with any --threads, and shards merge into the full run\n"
                     "(`ompl_benchmark_statistics -a -d all.db shard*.log`). A run's `time` is OMPL's: it includes 0 to\n"
                     "~1.4 ms of waiting for OMPL's time-limit thread to stop; `solve_time` is the planner's search alone.\n"
                     "Planners: " + joinedPlannerNames(),
                     options);
    if (!vm.count("scenario")) return kExitOk;
  }
  BenchmarkSettings settings;
  settings.planners = plannersFrom(vm);
  settings.runs = positive(vm, "runs");
  settings.threads = positive(vm, "threads");
  shardFrom(vm, settings);
  const Scene scene = loadScene(vm);
  settings.scenario_name = scene.scenario.name;
  const PlanOptions defaults = planOptionsOf(scene.scenario.planning);
  settings.time_limit = vm.count("time-limit") ? vm["time-limit"].as<double>() : defaults.time_limit;
  if (!(std::isfinite(settings.time_limit) && settings.time_limit > 0.0))
    throw UsageError("--time-limit: expected a positive number of seconds, got " + std::to_string(settings.time_limit));
  settings.seed = vm.count("seed") ? vm["seed"].as<std::uint64_t>() : defaults.seed;
  settings.checker = checkerFrom(vm);
  const std::string out = vm.count("out") ? vm["out"].as<std::string>() : "";
  const bool quiet = vm.count("quiet") > 0;
  if (!out.empty()) {
    // Fail on an unwritable destination before the sweep, not after it.
    const std::size_t slash = out.find_last_of('/');
    if (slash != std::string::npos && slash > 0) ensureWritableDirectory(out.substr(0, slash));
  }

  if (!quiet && !help) std::fprintf(stderr, "bench: solving the task once to collect its transfers ...\n");
  const BenchmarkQuerySet set = benchmarkQueries(scene.robot, scene.scenario, scene.self_collision, settings.seed);
  if (cancelRequested()) return interrupted();
  if (help || vm.count("list")) {
    std::cout << (help ? "Queries of " + scene.scenario.name + ": " : "");
    for (const MotionQuery& q : set.queries) std::cout << q.name << (help ? " " : "\n");
    if (help) std::cout << "\n";
    return kExitOk;
  }
  if (!set.task_solved && !quiet)
    std::fprintf(stderr, "bench: note: the task was not solved (%s); its transfers up to the failure are used\n",
                 set.task_failure.c_str());
  const std::vector<MotionQuery> queries = selectQueries(set, vm["query"].as<std::string>());
  if (!quiet)
    std::fprintf(stderr, "bench: %zu quer%s x %zu planner%s x %u runs (seed %llu, shard %u/%u, %u thread%s)\n",
                 queries.size(), queries.size() == 1 ? "y" : "ies", settings.planners.size(),
                 settings.planners.size() == 1 ? "" : "s", settings.runs,
                 static_cast<unsigned long long>(settings.seed), settings.shard_index + 1, settings.shard_count,
                 settings.threads, settings.threads == 1 ? "" : "s");

  BenchProgress progress(stderr, isatty(STDERR_FILENO) == 1);
  if (!quiet) settings.progress = [&progress](std::size_t done, std::size_t total) { progress.update(done, total); };
  const std::vector<Experiment> experiments =
      runBenchmark(scene.robot, scene.scenario, scene.self_collision, queries, settings);
  if (!quiet) progress.finish();
  const bool cancelled = cancelRequested();
  if (cancelled && experiments.empty()) return interrupted();
  if (experiments.empty()) {
    std::fprintf(stderr, "bench: this shard holds no runs (fewer query-run pairs than shards)\n");
    return kExitOk;
  }
  printSummary(experiments);
  // Interrupted: the runs completed are kept (whole log files, written atomically); the one in progress is not.
  if (!out.empty()) writeLogs(experiments, out, queries.size() > 1);
  if (cancelled) {
    std::fprintf(stderr, "puma-blocks bench: interrupted; kept the %zu runs completed\n", runCount(experiments));
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace puma_blocks::cli
