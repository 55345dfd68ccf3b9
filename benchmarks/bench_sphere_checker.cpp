// The sphere checker (issue 15) on the seed's 5-block scene (scenarios/seed-5-two-stacks.yaml): amortised time a
// configuration of SphereChecker::isValidBatch and of single isValid calls, scalar, AVX2 and AVX-512 kernels, beside
// CollisionChecker::isValid on the same states, and the search for a colliding state among eight.
//
//   build/benchmarks/bench_sphere_checker --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Sets of 4096 states (uniform in the joint limits, seed 42): `free` (FCL-free), `colliding` (FCL-colliding),
// `random` (as drawn, about 80 % free), and `edges`: 256 free motions as a planner asks for them (from an FCL-free
// state, a random direction, a length uniform up to RRTConnect's default range, free at 64 states by FCL), each
// sampled at 16 states spread evenly along it, the coarsest batch a motion check sends (lanes 1/16 of the motion
// apart; later batches are closer still). Every benchmark reports ns_per_config, the time of one configuration
// (Google Benchmark prints it in seconds with an SI prefix: "25.1n" = 25.1 ns).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/collision/sphere_checker.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"

namespace {

using namespace puma_blocks;

constexpr std::size_t kSetSize = 4096;

struct Fixture {
  std::shared_ptr<const RobotModel> robot;
  std::unique_ptr<CollisionChecker> checker;
  std::unique_ptr<SphereChecker> scalar, avx2, avx512;
  std::vector<JointVector> sets[4];  // free, colliding, random, edges

  Fixture() {
    robot = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(defaultUrdfPath()));
    const Scenario s = loadScenario(dataPath("scenarios/seed-5-two-stacks.yaml"));
    checker = std::make_unique<CollisionChecker>(
        robot, s, WorldState::initial(s), SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath(), *robot));
    scalar = std::make_unique<SphereChecker>(*checker, SphereChecker::Kernel::Scalar);
    if (SphereChecker::avx2Supported()) avx2 = std::make_unique<SphereChecker>(*checker, SphereChecker::Kernel::Avx2);
    if (SphereChecker::avx512Supported())
      avx512 = std::make_unique<SphereChecker>(*checker, SphereChecker::Kernel::Avx512);
    std::mt19937_64 rng(42);
    while (sets[0].size() < kSetSize || sets[1].size() < kSetSize || sets[2].size() < kSetSize) {
      JointVector q{};
      for (std::size_t j = 0; j < kDof; ++j)
        q[j] = std::uniform_real_distribution<double>(robot->joints()[j].lower, robot->joints()[j].upper)(rng);
      if (sets[2].size() < kSetSize) sets[2].push_back(q);
      auto& set = checker->isValid(q) ? sets[0] : sets[1];
      if (set.size() < kSetSize) set.push_back(q);
    }
    makeEdges(rng);
  }

  // sets[3]: kSetSize / 16 free motions, 16 states along each (see the top of the file).
  void makeEdges(std::mt19937_64& rng) {
    constexpr std::size_t kLanes = 16, kProbe = 64;
    double extent = 0.0;  // OMPL's RealVectorStateSpace::getMaximumExtent: the diagonal of the bounds
    for (const auto& joint : robot->joints()) extent += (joint.upper - joint.lower) * (joint.upper - joint.lower);
    const double range = 0.2 * std::sqrt(extent);  // RRTConnect's default range
    std::size_t next = 0;
    while (sets[3].size() < kSetSize) {
      const JointVector& a = sets[0][next++ % sets[0].size()];
      JointVector dir{}, b{};
      double norm = 0.0;
      for (double& d : dir) norm += (d = std::normal_distribution<double>()(rng)) * d;
      const double length = std::uniform_real_distribution<double>(0.0, range)(rng);
      bool inside = true;
      for (std::size_t j = 0; j < kDof; ++j) {
        b[j] = a[j] + dir[j] / std::sqrt(norm) * length;
        inside &= b[j] >= robot->joints()[j].lower && b[j] <= robot->joints()[j].upper;
      }
      const auto at = [&](double t) {
        JointVector q{};
        for (std::size_t j = 0; j < kDof; ++j) q[j] = a[j] + (b[j] - a[j]) * t;
        return q;
      };
      bool free = inside;
      for (std::size_t i = 0; free && i <= kProbe; ++i) free = checker->isValid(at(static_cast<double>(i) / kProbe));
      if (!free) continue;
      for (std::size_t i = 0; i < kLanes; ++i) sets[3].push_back(at((static_cast<double>(i) + 0.5) / kLanes));
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

const char* const kSetNames[] = {"free", "colliding", "random", "edges"};
const char* const kKernelNames[] = {" scalar", " avx2", " avx512"};

void perConfig(benchmark::State& state, std::size_t configs) {
  state.counters["ns_per_config"] = benchmark::Counter(static_cast<double>(configs),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(static_cast<std::int64_t>(configs));
}

const SphereChecker* kernel(benchmark::State& state) {
  const Fixture& f = fixture();
  const SphereChecker* const kernels[] = {f.scalar.get(), f.avx2.get(), f.avx512.get()};
  const SphereChecker* c = kernels[state.range(0)];
  if (!c) state.SkipWithError(state.range(0) == 1 ? "no AVX2 on this CPU" : "no AVX-512 on this CPU");
  return c;
}

// range(0): 0 scalar, 1 AVX2, 2 AVX-512; range(1): the set.
void BM_SphereBatch(benchmark::State& state) {
  const SphereChecker* c = kernel(state);
  if (!c) return;
  const auto& qs = fixture().sets[state.range(1)];
  std::unique_ptr<bool[]> out(new bool[qs.size()]);
  std::size_t n = 0, free = 0;
  for (auto _ : state) {
    c->isValidBatch(qs.data(), qs.size(), out.get());
    benchmark::DoNotOptimize(out.get());
    benchmark::ClobberMemory();
    n += qs.size();
  }
  for (std::size_t i = 0; i < qs.size(); ++i) free += out[i];
  state.SetLabel(std::string(kSetNames[state.range(1)]) + kKernelNames[state.range(0)]);
  state.counters["sphere_free"] = static_cast<double>(free) / static_cast<double>(qs.size());
  perConfig(state, n);
}

void BM_SphereSingle(benchmark::State& state) {
  const SphereChecker* c = kernel(state);
  if (!c) return;
  const auto& qs = fixture().sets[state.range(1)];
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->isValid(qs[i]));
    i = (i + 1) % qs.size();
    ++n;
  }
  state.SetLabel(std::string(kSetNames[state.range(1)]) + kKernelNames[state.range(0)]);
  perConfig(state, n);
}

// A search for one colliding state among eight (SphereChecker::findCollision with `certain`, as the motion
// validator's probes and the via-point screen send them): ns a configuration searched, to set beside
// BM_SphereBatch; `certain`: the share of searches that found a contact no exact check need confirm.
void BM_SphereFind(benchmark::State& state) {
  const SphereChecker* c = kernel(state);
  if (!c) return;
  const auto& qs = fixture().sets[state.range(1)];
  constexpr std::size_t kSearch = 8;
  bool flags[kSearch], certain[kSearch];
  std::size_t i = 0, n = 0, found = 0, sure = 0, searches = 0;
  for (auto _ : state) {
    const std::size_t b = c->findCollision(qs.data() + i, kSearch, flags, certain);
    benchmark::DoNotOptimize(flags);
    benchmark::DoNotOptimize(certain);
    found += b < kSearch;
    if (b < kSearch) sure += std::count(certain + b, certain + std::min(b + c->lanes(), kSearch), true) > 0;
    ++searches;
    i = (i + kSearch) % qs.size();
    n += kSearch;
  }
  state.SetLabel(std::string(kSetNames[state.range(1)]) + kKernelNames[state.range(0)]);
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(searches);
  state.counters["certain"] = static_cast<double>(sure) / static_cast<double>(searches);
  perConfig(state, n);
}

// The model grown by range(0) mm (SphereChecker::inflated, as the motion validator's coarse pass uses it) on the
// FCL-free states: `sphere_free`, the share it still calls free, says how much of a motion one of its checks can
// vouch for.
void BM_SphereInflated(benchmark::State& state) {
  const Fixture& f = fixture();
  const SphereChecker base(*f.checker);
  const SphereChecker c = base.inflated(static_cast<double>(state.range(0)) * 1e-3);
  const auto& qs = f.sets[0];
  std::unique_ptr<bool[]> out(new bool[qs.size()]);
  std::size_t n = 0, free = 0;
  for (auto _ : state) {
    c.isValidBatch(qs.data(), qs.size(), out.get());
    benchmark::DoNotOptimize(out.get());
    benchmark::ClobberMemory();
    n += qs.size();
  }
  for (std::size_t i = 0; i < qs.size(); ++i) free += out[i];
  state.SetLabel("free, grown by " + std::to_string(state.range(0)) + " mm");
  state.counters["sphere_free"] = static_cast<double>(free) / static_cast<double>(qs.size());
  perConfig(state, n);
}

void BM_FclIsValid(benchmark::State& state) {
  const auto& qs = fixture().sets[state.range(0)];
  const CollisionChecker& c = *fixture().checker;
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.isValid(qs[i]));
    i = (i + 1) % qs.size();
    ++n;
  }
  state.SetLabel(kSetNames[state.range(0)]);
  perConfig(state, n);
}

BENCHMARK(BM_SphereBatch)->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3}});
BENCHMARK(BM_SphereSingle)->ArgsProduct({{0, 1, 2}, {0, 1, 2}});
BENCHMARK(BM_SphereFind)->ArgsProduct({{0, 1, 2}, {1, 2}});
BENCHMARK(BM_SphereInflated)->Arg(0)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Arg(80);
BENCHMARK(BM_FclIsValid)->DenseRange(0, 3);

}  // namespace

BENCHMARK_MAIN();
