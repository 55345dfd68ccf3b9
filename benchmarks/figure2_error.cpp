// The seed report's Figure 2 with OMPL's planners: the joint-space distance still separating RRT's tree from the
// goal, and RRTConnect's start tree from its goal tree, after k iterations, averaged over seeded trials, on the
// seed's across-the-wall query (tests/planning_queries.h: tool 0.2 m above the block stacks of
// seed-5-two-stacks to 0.2 m above the destination, on the far side of the wall).
//
// The planners run unchanged: traceConvergence() reads each run's planner data when its termination condition
// is evaluated, once per iteration (see include/puma_blocks/bench/benchmark_convergence.h).
//
// Run: build/benchmarks/figure2_error [--trials 100] [--max-iterations 10000] [--seed 1] [--threads 2]
//        [--range R] [--scenario scenarios/seed-5-two-stacks.yaml] [--out figure2_error.csv]
// --range: both planners' step size (OMPL's "range" parameter, rad); absent, OMPL's default (a fifth of the
// space's extent for RRT and RRTConnect). The report's planners took short steps; compare both.
// Writes OUT (per iteration count: mean, median, quartiles and solved fraction per planner) and, beside it,
// OUT with "_solved" before ".csv" (per trial: iterations to an exact solution, 0 when none).

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "../tests/planning_queries.h"
#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/bench/benchmark_convergence.h"
#include "puma_blocks/bench/benchmark_runner.h"

namespace {

using namespace puma_blocks;

struct Settings {
  std::string scenario = dataPath("scenarios/seed-5-two-stacks.yaml");
  std::string out = "figure2_error.csv";
  unsigned int trials = 100;
  unsigned int max_iterations = 10000;
  std::uint64_t seed = 1;
  unsigned int threads = 2;
  std::string range;  // OMPL's "range" parameter as given; empty: OMPL's default
};

Settings parse(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument("missing value after " + key);
    const std::string value = argv[++i];
    if (key == "--scenario") s.scenario = value;
    else if (key == "--out") s.out = value;
    else if (key == "--trials") s.trials = static_cast<unsigned int>(std::stoul(value));
    else if (key == "--max-iterations") s.max_iterations = static_cast<unsigned int>(std::stoul(value));
    else if (key == "--seed") s.seed = std::stoull(value);
    else if (key == "--threads") s.threads = static_cast<unsigned int>(std::stoul(value));
    else if (key == "--range") s.range = value;
    else throw std::invalid_argument("unknown option " + key);
  }
  if (s.trials == 0 || s.max_iterations == 0 || s.threads == 0)
    throw std::invalid_argument("--trials, --max-iterations and --threads must be positive");
  if (!s.range.empty() && !(std::stod(s.range) > 0.0)) throw std::invalid_argument("--range must be positive (rad)");
  return s;
}

// Every count from 1 to 100, then 20 a decade (log-spaced), up to the maximum.
std::vector<unsigned int> probePoints(unsigned int max_iterations) {
  std::vector<unsigned int> k;
  for (unsigned int i = 1; i <= std::min(100u, max_iterations); ++i) k.push_back(i);
  for (double e = 2.0 + 1.0 / 20.0; std::pow(10.0, e) < max_iterations + 0.5; e += 1.0 / 20.0) {
    const auto v = static_cast<unsigned int>(std::lround(std::pow(10.0, e)));
    if (v > k.back()) k.push_back(v);
  }
  if (k.back() != max_iterations) k.push_back(max_iterations);
  return k;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Settings settings = parse(argc, argv);
    const Scenario scenario = loadScenario(settings.scenario);
    const auto robot = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(scenario.urdf));
    const auto checker = std::make_shared<const CollisionChecker>(
        robot, scenario, WorldState::initial(scenario), SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath()));
    const JointVector from = testing_support::aboveBlocks(), to = testing_support::aboveDestination();
    const std::vector<std::string> planners{"rrt", "rrtconnect"};
    const std::vector<unsigned int> probes = probePoints(settings.max_iterations);

    // traces[p][t]: planner p, trial t (seeded runSeed(seed, t), as bench's run t).
    std::vector<std::vector<ConvergenceTrace>> traces(planners.size(), std::vector<ConvergenceTrace>(settings.trials));
    std::atomic<std::size_t> next{0};
    std::mutex print;
    std::size_t done = 0;
    const std::size_t total = planners.size() * settings.trials;
    auto work = [&] {
      for (std::size_t i; (i = next++) < total;) {
        const std::size_t p = i % planners.size(), t = i / planners.size();
        PlanOptions options;
        options.planner = planners[p];
        options.seed = runSeed(settings.seed, static_cast<unsigned int>(t));
        if (!settings.range.empty()) options.params["range"] = settings.range;
        traces[p][t] = traceConvergence(checker, from, to, options, probes);
        std::lock_guard<std::mutex> lock(print);
        if (++done % 20 == 0 || done == total) std::fprintf(stderr, "figure2: %zu/%zu trials done\n", done, total);
      }
    };
    std::vector<std::thread> pool;
    for (unsigned int t = 1; t < settings.threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();

    std::ofstream csv(settings.out);
    csv << "iterations";
    for (const std::string& p : planners)
      for (const char* col : {"mean", "median", "q1", "q3", "solved_fraction", "ompl_estimate_mean"})
        csv << "," << p << "_" << col;
    csv << "\n";
    csv.precision(9);
    for (std::size_t k = 0; k < probes.size(); ++k) {
      csv << probes[k];
      for (std::size_t p = 0; p < planners.size(); ++p) {
        std::vector<double> errors, estimates;
        double solved = 0.0;
        for (const ConvergenceTrace& tr : traces[p]) {
          errors.push_back(tr.error[k]);
          if (std::isfinite(tr.reported[k])) estimates.push_back(tr.reported[k]);
          if (tr.solved_after != 0 && tr.solved_after <= probes[k]) solved += 1.0;
        }
        csv << "," << mean(errors) << "," << quantile(errors, 0.5) << "," << quantile(errors, 0.25) << ","
            << quantile(errors, 0.75) << "," << solved / static_cast<double>(settings.trials) << ",";
        if (estimates.size() == errors.size()) csv << mean(estimates);
      }
      csv << "\n";
    }
    std::string solved_path = settings.out;
    const std::size_t dot = solved_path.rfind(".csv");
    solved_path = (dot == std::string::npos ? solved_path : solved_path.substr(0, dot)) + "_solved.csv";
    std::ofstream per_trial(solved_path);
    per_trial << "planner,trial,seed,solved_after\n";
    for (std::size_t p = 0; p < planners.size(); ++p)
      for (unsigned int t = 0; t < settings.trials; ++t)
        per_trial << planners[p] << "," << t << "," << runSeed(settings.seed, t) << "," << traces[p][t].solved_after
                  << "\n";
    if (!csv || !per_trial) throw std::runtime_error("could not write " + settings.out + " or " + solved_path);
    std::fprintf(stderr, "figure2: wrote %s and %s\n", settings.out.c_str(), solved_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "figure2_error: %s\n", e.what());
    return 2;
  }
}
