// Validity checking on the seed's 5-block scene: CollisionChecker::isValid on sets of free and of colliding
// configurations, beside the bare FCL calls it is made of (the same primitive pairs, the same FCL routine,
// without forward kinematics, broad phase or bookkeeping), so that the checker's overhead is visible.
//
//   build/benchmarks/bench_validity --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
//
// Each iteration checks the next configuration of a set of 64 (cycling), so the times are per configuration.

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/convexity_based_algorithm/gjk_libccd.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include "../tests/seed_scene.h"
#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/forward_kinematics.h"

namespace {

using namespace puma_blocks;

using test::seedFiveBlockScene;

struct Fixture {
  std::shared_ptr<const RobotModel> robot;
  std::unique_ptr<CollisionChecker> checker;
  std::vector<JointVector> free, colliding;

  Fixture() {
    robot = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(defaultUrdfPath()));
    const Scenario s = seedFiveBlockScene();
    checker = std::make_unique<CollisionChecker>(
        robot, s, WorldState::initial(s), SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath(), *robot));
    std::mt19937_64 rng(42);
    while (free.size() < 64 || colliding.size() < 64) {
      JointVector q{};
      for (std::size_t j = 0; j < kDof; ++j)
        q[j] = std::uniform_real_distribution<double>(robot->joints()[j].lower, robot->joints()[j].upper)(rng);
      auto& set = checker->isValid(q) ? free : colliding;
      if (set.size() < 64) set.push_back(q);
    }
  }
  const std::vector<JointVector>& states(bool colliding_set) const { return colliding_set ? colliding : free; }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// One primitive pair as bare FCL sees it: FCL shapes and transforms, prepared outside the timed loop.
struct BarePair {
  Geometry::Type type_a, type_b;
  fcl::Boxd box_a{1, 1, 1}, box_b{1, 1, 1};
  fcl::Cylinderd cyl_a{1, 1}, cyl_b{1, 1};
  fcl::Sphered sph_a{1}, sph_b{1};
  fcl::Transform3d tf_a, tf_b;
};

void setShape(const Geometry& g, Geometry::Type& type, fcl::Boxd& box, fcl::Cylinderd& cyl, fcl::Sphered& sph,
              fcl::Transform3d& tf) {
  type = g.type;
  box = fcl::Boxd(g.size.x(), g.size.y(), g.size.z());
  cyl = fcl::Cylinderd(std::max(g.size.x(), 1e-9), std::max(g.size.y(), 1e-9));
  sph = fcl::Sphered(std::max(g.size.x(), 1e-9));
  tf.linear() = g.origin.linear();
  tf.translation() = g.origin.translation();
}

std::vector<std::vector<BarePair>> barePairs(bool colliding_set, CollisionChecker::PairSelection selection) {
  std::vector<std::vector<BarePair>> out;
  for (const JointVector& q : fixture().states(colliding_set)) {
    std::vector<BarePair> pairs;
    for (const PrimitivePair& p : fixture().checker->narrowPhasePairs(q, selection)) {
      BarePair b;
      setShape(p.first, b.type_a, b.box_a, b.cyl_a, b.sph_a, b.tf_a);
      setShape(p.second, b.type_b, b.box_b, b.cyl_b, b.sph_b, b.tf_b);
      pairs.push_back(b);
    }
    out.push_back(std::move(pairs));
  }
  return out;
}

// The libccd object of one shape, on the stack, as GJKSolver_libccd would build it on the heap.
union CcdObject {
  fcl::detail::ccd_box_t box;
  fcl::detail::ccd_cyl_t cyl;
  fcl::detail::ccd_sphere_t sph;
};

template <typename Shape>
using Init = fcl::detail::GJKInitializer<double, Shape>;

void toCcd(Geometry::Type type, const fcl::Boxd& box, const fcl::Cylinderd& cyl, const fcl::Sphered& sph,
           const fcl::Transform3d& tf, CcdObject& o, ccd_support_fn& support, ccd_center_fn& center) {
  switch (type) {
    case Geometry::Type::Box:
      fcl::detail::boxToGJK(box, tf, &o.box);
      support = Init<fcl::Boxd>::getSupportFunction();
      center = Init<fcl::Boxd>::getCenterFunction();
      break;
    case Geometry::Type::Cylinder:
      fcl::detail::cylToGJK(cyl, tf, &o.cyl);
      support = Init<fcl::Cylinderd>::getSupportFunction();
      center = Init<fcl::Cylinderd>::getCenterFunction();
      break;
    case Geometry::Type::Sphere:
      fcl::detail::sphereToGJK(sph, tf, &o.sph);
      support = Init<fcl::Sphered>::getSupportFunction();
      center = Init<fcl::Sphered>::getCenterFunction();
      break;
  }
}

// The FCL routine isValid uses: libccd's MPR intersection test on libccd objects built from FCL shapes.
bool bareMpr(const BarePair& p) {
  static const fcl::detail::GJKSolver_libccd<double> solver;
  CcdObject a, b;
  ccd_support_fn sa = nullptr, sb = nullptr;
  ccd_center_fn ca = nullptr, cb = nullptr;
  toCcd(p.type_a, p.box_a, p.cyl_a, p.sph_a, p.tf_a, a, sa, ca);
  toCcd(p.type_b, p.box_b, p.cyl_b, p.sph_b, p.tf_b, b, sb, cb);
  return fcl::detail::GJKCollide<double>(&a, sa, ca, &b, sb, cb, solver.max_collision_iterations,
                                         solver.collision_tolerance, nullptr, nullptr, nullptr);
}

const fcl::CollisionGeometryd& geometryA(const BarePair& p) {
  return p.type_a == Geometry::Type::Box ? static_cast<const fcl::CollisionGeometryd&>(p.box_a)
         : p.type_a == Geometry::Type::Cylinder ? static_cast<const fcl::CollisionGeometryd&>(p.cyl_a)
                                                : static_cast<const fcl::CollisionGeometryd&>(p.sph_a);
}
const fcl::CollisionGeometryd& geometryB(const BarePair& p) {
  return p.type_b == Geometry::Type::Box ? static_cast<const fcl::CollisionGeometryd&>(p.box_b)
         : p.type_b == Geometry::Type::Cylinder ? static_cast<const fcl::CollisionGeometryd&>(p.cyl_b)
                                                : static_cast<const fcl::CollisionGeometryd&>(p.sph_b);
}

// FCL's public entry point (LIBCCD solver, one contact), as a user without our machinery would call it.
bool bareCollide(const BarePair& p) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&geometryA(p), p.tf_a, &geometryB(p), p.tf_b, request, result) > 0;
}

void reportPairs(benchmark::State& state, const std::vector<std::vector<BarePair>>& sets) {
  std::size_t n = 0;
  for (const auto& s : sets) n += s.size();
  state.counters["pairs_per_state"] = static_cast<double>(n) / static_cast<double>(sets.size());
}

void BM_IsValid(benchmark::State& state) {
  const auto& qs = fixture().states(state.range(0) != 0);
  const CollisionChecker& c = *fixture().checker;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.isValid(qs[i]));
    i = (i + 1) % qs.size();
  }
}

// The pairs isValid hands to FCL for each state (after its broad phase, up to its first hit), bare.
template <bool (*Check)(const BarePair&), bool StopAtHit>
void BM_Bare(benchmark::State& state, CollisionChecker::PairSelection selection) {
  const auto sets = barePairs(state.range(0) != 0, selection);
  std::size_t i = 0;
  for (auto _ : state) {
    for (const BarePair& p : sets[i]) {
      const bool hit = Check(p);
      benchmark::DoNotOptimize(hit);
      if (StopAtHit && hit) break;
    }
    i = (i + 1) % sets.size();
  }
  reportPairs(state, sets);
}

void BM_BareMprSamePairs(benchmark::State& state) {
  BM_Bare<bareMpr, true>(state, CollisionChecker::PairSelection::AsIsValid);
}
void BM_BareMprAllPairs(benchmark::State& state) {
  BM_Bare<bareMpr, true>(state, CollisionChecker::PairSelection::All);
}
void BM_FclCollideSamePairs(benchmark::State& state) {
  BM_Bare<bareCollide, true>(state, CollisionChecker::PairSelection::AsIsValid);
}
void BM_FclCollideAllPairs(benchmark::State& state) {
  BM_Bare<bareCollide, true>(state, CollisionChecker::PairSelection::All);
}

void BM_ForwardKinematics(benchmark::State& state) {
  const auto& qs = fixture().free;
  LinkPoses poses;
  std::size_t i = 0;
  for (auto _ : state) {
    computeLinkPoses(*fixture().robot, qs[i], poses);
    benchmark::DoNotOptimize(poses);
    i = (i + 1) % qs.size();
  }
}

void BM_Clearance(benchmark::State& state) {
  const auto& qs = fixture().free;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fixture().checker->clearance(qs[i]));
    i = (i + 1) % qs.size();
  }
}

// The conservative-advancement bound the motion validator and the final re-check use, on the free set, along
// a random joint direction of 0.5 rad (seed 7), with no cap (Arg 0) or capped at 1/16 of the motion (Arg 1, as
// the validator asks for when little of an interval is left to cover).
void BM_SafeMotionFraction(benchmark::State& state) {
  const auto& qs = fixture().free;
  std::mt19937_64 rng(7);
  std::vector<JointVector> directions(qs.size());
  for (JointVector& d : directions) {
    double norm = 0.0;
    for (double& v : d) {
      v = std::normal_distribution<double>(0.0, 1.0)(rng);
      norm += v * v;
    }
    for (double& v : d) v *= 0.5 / std::sqrt(norm);
  }
  const double enough = state.range(0) ? 1.0 / 16.0 : std::numeric_limits<double>::infinity();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fixture().checker->safeMotionFraction(qs[i], directions[i], enough));
    i = (i + 1) % qs.size();
  }
}

// Argument: 0 = the free set, 1 = the colliding set.
BENCHMARK(BM_IsValid)->ArgName("colliding")->Arg(0)->Arg(1);
BENCHMARK(BM_BareMprSamePairs)->ArgName("colliding")->Arg(0)->Arg(1);
BENCHMARK(BM_BareMprAllPairs)->ArgName("colliding")->Arg(0)->Arg(1);
BENCHMARK(BM_FclCollideSamePairs)->ArgName("colliding")->Arg(0)->Arg(1);
BENCHMARK(BM_FclCollideAllPairs)->ArgName("colliding")->Arg(0)->Arg(1);
BENCHMARK(BM_ForwardKinematics);
BENCHMARK(BM_Clearance);
BENCHMARK(BM_SafeMotionFraction)->ArgName("capped")->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
