// Time parameterisation of a task-sized path: two pick-and-place cycles (transfer polylines of 7
// segments, descend and lift as function segments) and a return transfer, 41 segments in all.

#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "puma_blocks/trajectory/limit_check.h"
#include "puma_blocks/trajectory/time_parameterization.h"

namespace puma_blocks {
namespace {

// A polyline of `segments` straight pieces from `from` to `to` through random detours (seeded).
std::vector<JointVector> transfer(const JointVector& from, const JointVector& to, int segments, std::mt19937& rng) {
  std::uniform_real_distribution<double> detour(-0.3, 0.3);
  std::vector<JointVector> waypoints{from};
  for (int k = 1; k < segments; ++k) {
    const double f = static_cast<double>(k) / segments;
    JointVector q{};
    for (std::size_t i = 0; i < kDof; ++i) q[i] = from[i] + f * (to[i] - from[i]) + detour(rng);
    waypoints.push_back(q);
  }
  waypoints.push_back(to);
  return waypoints;
}

// A descend of a few centimetres as joint motion: nearly straight in joint space with some curvature,
// as inverse kinematics of a vertical tool line gives.
PathSegment descend(const JointVector& above, int move) {
  return functionSegment(
      [above](double s) {
        JointVector q = above;
        q[1] += 0.12 * s + 0.01 * std::sin(3.14159265358979 * s);
        q[2] -= 0.08 * s * s;
        q[4] -= 0.04 * s;
        return q;
      },
      "descend", move);
}

PathSegment lift(const JointVector& above, int move) {
  const PathSegment down = descend(above, move);
  return functionSegment([q = down.q](double s) { return q(1.0 - s); }, "lift", move);
}

std::vector<PathSegment> taskPath() {
  std::mt19937 rng(7);
  const JointVector home{0.0, 0.8, -1.6, 0.0, 0.8, 0.0};
  const std::vector<JointVector> picks{{0.9, 0.7, -1.2, 0.1, 0.6, 0.2}, {1.1, 0.9, -1.4, -0.1, 0.7, -0.3}};
  const JointVector place{-0.8, 0.6, -1.1, 0.0, 0.5, 0.4};
  std::vector<PathSegment> path;
  auto append = [&path](const std::vector<PathSegment>& more) { path.insert(path.end(), more.begin(), more.end()); };
  JointVector at = home;
  int move = 0;
  for (const JointVector& pick : picks) {
    append(polylineSegments(transfer(at, pick, 7, rng), "transfer", move++));
    path.push_back(descend(pick, move));
    path.push_back(lift(pick, move++));
    append(polylineSegments(transfer(pick, place, 7, rng), "transfer", move++));
    path.push_back(descend(place, move));
    path.push_back(lift(place, move++));
    at = place;
  }
  append(polylineSegments(transfer(at, home, 5, rng), "transfer", move));
  return path;
}

void timeTask(benchmark::State& state, bool blend, double max_interval_turn = TimingOptions{}.max_interval_turn) {
  const std::vector<PathSegment> path = taskPath();
  const KinematicLimits limits = loadKinematicLimits(defaultLimitsPath());
  TimingOptions options;
  options.blend = blend;
  options.max_interval_turn = max_interval_turn;
  Trajectory trajectory;
  for (auto _ : state) {
    trajectory = timeParameterize(path, limits, options);
    benchmark::DoNotOptimize(trajectory.points.data());
  }
  state.counters["segments"] = static_cast<double>(path.size());
  state.counters["points"] = static_cast<double>(trajectory.points.size());
  state.counters["motion_s"] = trajectory.duration();
}

void BM_TimeParameterizeRestToRest(benchmark::State& state) { timeTask(state, false); }
void BM_TimeParameterizeBlended(benchmark::State& state) { timeTask(state, true); }
// On the arc grid the polish screens its candidates with (TimingOptions::max_interval_turn, polishForTime).
void BM_TimeParameterizeBlendedCoarse(benchmark::State& state) { timeTask(state, true, 0.16); }

void BM_CheckLimits(benchmark::State& state) {
  const KinematicLimits limits = loadKinematicLimits(defaultLimitsPath());
  const Trajectory trajectory = timeParameterize(taskPath(), limits);
  for (auto _ : state) benchmark::DoNotOptimize(checkLimits(trajectory, limits, 1e-6).worst_velocity_ratio);
  state.counters["points"] = static_cast<double>(trajectory.points.size());
}

void BM_SamplePathBlended(benchmark::State& state) {
  const KinematicLimits limits = loadKinematicLimits(defaultLimitsPath());
  TimingOptions options;
  options.blend = true;
  const Trajectory trajectory = timeParameterize(taskPath(), limits, options);
  std::size_t n = 0;
  for (auto _ : state) {
    const std::vector<JointVector> samples = samplePath(trajectory, 0.01);
    n = samples.size();
    benchmark::DoNotOptimize(samples.data());
  }
  state.counters["configurations"] = static_cast<double>(n);
}

BENCHMARK(BM_TimeParameterizeRestToRest)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TimeParameterizeBlended)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TimeParameterizeBlendedCoarse)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CheckLimits)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SamplePathBlended)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace puma_blocks

BENCHMARK_MAIN();
