// SphereChecker: its spheres cover every collision shape (padded too), it never calls free what the FCL checker
// calls colliding (over a million random states of the seed scenes, with and without a held block and padding),
// and its kernels and its single and batched calls agree bit for bit (that it allocates nothing is in
// test_collision_allocation.cpp).

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "../src/collision/robot_shapes.h"
#include "../src/collision/sphere_model.h"
#include "puma_blocks/collision/sphere_checker.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "test_collision_support.h"


namespace puma_blocks {
namespace {

using collision_detail::CoverSphere;
using collision_detail::Primitive;

// A random point of the primitive (frame: its own): on its surface when `surface`, else uniform inside.
Eigen::Vector3d pointOf(const Primitive& p, bool surface, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  switch (p.type) {
    case Geometry::Type::Box: {
      Eigen::Vector3d x(u(rng), u(rng), u(rng));
      if (surface) x[static_cast<int>(rng() % 3)] = (rng() & 1) ? 1.0 : -1.0;
      return x.cwiseProduct(0.5 * p.size);
    }
    case Geometry::Type::Cylinder: {
      const double r = p.size.x(), h = 0.5 * p.size.y();
      double x, y;
      do {
        x = u(rng);
        y = u(rng);
      } while (x * x + y * y > 1.0);
      double z = u(rng);
      if (surface) {
        if (rng() & 1) {
          const double n = std::hypot(x, y);
          if (n > 0) x /= n, y /= n;
        } else {
          z = (rng() & 1) ? 1.0 : -1.0;
        }
      }
      return Eigen::Vector3d(r * x, r * y, h * z);
    }
    case Geometry::Type::Sphere: {
      Eigen::Vector3d x;
      do x = Eigen::Vector3d(u(rng), u(rng), u(rng)); while (x.squaredNorm() > 1.0 || x.squaredNorm() == 0.0);
      if (surface) x.normalize();
      return p.size.x() * x;
    }
  }
  return Eigen::Vector3d::Zero();
}

// How far `x` is outside the union of the spheres grown by `margin` (<= 0: inside).
double outside(const std::vector<CoverSphere>& cover, const Eigen::Vector3d& x, double margin) {
  double best = std::numeric_limits<double>::infinity();
  for (const CoverSphere& s : cover) best = std::min(best, (x - s.centre).norm() - (s.radius + margin));
  return best;
}

TEST(SphereModel, CoversEveryShapeAndTheHeldBlock) {
  std::vector<std::pair<std::string, Primitive>> shapes;
  for (const auto& r : collision_detail::robotShapes(*test::puma()))
    shapes.emplace_back(test::puma()->links()[static_cast<std::size_t>(r.link)].name, r.primitive);
  const Scenario s = loadScenario(dataPath("scenarios/seed-5-two-stacks.yaml"));
  shapes.emplace_back("held block", Primitive{Geometry::Type::Cylinder, Eigen::Vector3d(s.block_radius, s.block_height, 0)});
  ASSERT_GE(shapes.size(), 13u);
  std::mt19937_64 rng(7);
  std::size_t total = 0;
  for (const auto& [name, p] : shapes) {
    const std::vector<CoverSphere> cover = collision_detail::sphereCover(p);
    ASSERT_FALSE(cover.empty()) << name;
    ASSERT_LE(cover.size(), collision_detail::kMaxSpheresPerShape) << name;
    total += cover.size();
    for (const double pad : {0.0, 0.005}) {
      double worst = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < 20000; ++i) {
        Eigen::Vector3d x = pointOf(p, i % 2 == 0, rng);
        // A point of the shape inflated by `pad` (every point within pad of it): pushed up to pad away,
        // half of them exactly pad.
        Eigen::Vector3d d;
        do d = Eigen::Vector3d::Random(); while (d.squaredNorm() > 1.0 || d.squaredNorm() == 0.0);
        x += pad * (i % 4 < 2 ? d.normalized() : d);
        worst = std::max(worst, outside(cover, x, pad));
      }
      EXPECT_LE(worst, 1e-12) << name << " pad " << pad << ": a point " << worst << " m outside the spheres";
    }
    // The spheres hold the cover bound's ball too.
    EXPECT_GE(collision_detail::coverBound(cover), collision_detail::boundingRadius(p) - 1e-12) << name;
  }
  std::printf("sphere model: %zu spheres over %zu shapes\n", total, shapes.size());
}

struct Case {
  std::string scene;
  bool holding;
  double padding;
};

std::string describe(const Case& c) {
  return c.scene + (c.holding ? " holding" : "") + " padding " + std::to_string(c.padding);
}

CollisionChecker checkerFor(const Case& c) {
  const Scenario s = loadScenario(dataPath("scenarios/" + c.scene + ".yaml"));
  WorldState w = WorldState::initial(s);
  if (c.holding) w.held_block = 0;
  CollisionOptions o;
  o.padding = c.padding;
  return CollisionChecker(test::puma(), s, w, test::shippedMatrix(), o);
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = [] {
    std::vector<Case> v;
    for (const char* scene : {"seed-3-scattered", "seed-4-one-stack", "seed-5-two-stacks"})
      for (const bool holding : {false, true})
        for (const double padding : {0.0, 0.005}) v.push_back({scene, holding, padding});
    return v;
  }();
  return all;
}

std::vector<JointVector> randomStates(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<JointVector> qs(n);
  for (JointVector& q : qs) q = test::randomConfiguration(*test::puma(), rng);
  return qs;
}

// The vector kernels this CPU runs, narrowest first.
std::vector<SphereChecker::Kernel> vectorKernels() {
  std::vector<SphereChecker::Kernel> kernels;
  if (SphereChecker::avx2Supported()) kernels.push_back(SphereChecker::Kernel::Avx2);
  if (SphereChecker::avx512Supported()) kernels.push_back(SphereChecker::Kernel::Avx512);
  return kernels;
}

// The scalar kernel, then the vector ones.
std::vector<SphereChecker::Kernel> allKernels() {
  std::vector<SphereChecker::Kernel> kernels{SphereChecker::Kernel::Scalar};
  for (const SphereChecker::Kernel k : vectorKernels()) kernels.push_back(k);
  return kernels;
}

// Also findCollision's `certain` on each state alone: certain must mean FCL collides (the other way round from
// the spheres' guarantee); the rate at which it spares the exact check of a colliding state is reported.
TEST(SphereChecker, NeverFreeWhereTheExactCheckerCollides) {
  constexpr std::size_t kTotal = 1'000'000;
  const std::size_t per_case = kTotal / cases().size() + 1;
  std::size_t checked = 0, violations = 0, fcl_free = 0, false_alarms = 0, certain_total = 0, wrong_certain = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < cases().size(); ++k) {
    const Case& c = cases()[k];
    const CollisionChecker exact = checkerFor(c);
    const SphereChecker spheres(exact);
    const std::vector<JointVector> qs = randomStates(per_case, 1000 + k);
    std::unique_ptr<bool[]> valid(new bool[qs.size()]);
    spheres.isValidBatch(qs.data(), qs.size(), valid.get());
    std::size_t case_free = 0, case_alarms = 0, case_violations = 0, case_certain = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) {
      const bool free = exact.isValid(qs[i]);
      case_free += free;
      case_alarms += free && !valid[i];
      if (valid[i] && !free) {
        ++case_violations;
        ADD_FAILURE() << describe(c) << ": spheres free, FCL colliding at state " << i;
      }
      bool flagged = false, certain = false;
      const bool found = spheres.findCollision(&qs[i], 1, &flagged, &certain) == 0;
      if (found != !valid[i]) ADD_FAILURE() << describe(c) << ": findCollision and isValidBatch differ at " << i;
      case_certain += found && certain;
      if (found && certain && free) {
        ++wrong_certain;
        ADD_FAILURE() << describe(c) << ": certain contact where FCL finds none at state " << i;
      }
    }
    std::printf("%-40s states %zu  FCL-free %5.1f%%  sphere false alarms %5.2f%% of FCL-free  certain %5.1f%% of "
                "FCL-colliding  violations %zu\n",
                describe(c).c_str(), qs.size(), 100.0 * case_free / qs.size(),
                case_free ? 100.0 * case_alarms / case_free : 0.0,
                100.0 * case_certain / std::max<std::size_t>(1, qs.size() - case_free), case_violations);
    checked += qs.size();
    fcl_free += case_free;
    false_alarms += case_alarms;
    violations += case_violations;
    certain_total += case_certain;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("total: %zu states, %zu FCL-free, false-alarm rate %.3f%% of FCL-free, %zu violations, certain %.1f%% "
              "of FCL-colliding, %.1f s\n",
              checked, fcl_free, 100.0 * false_alarms / fcl_free, violations,
              100.0 * certain_total / (checked - fcl_free), seconds);
  EXPECT_GE(checked, kTotal);
  EXPECT_EQ(violations, 0u);
  EXPECT_EQ(wrong_certain, 0u);
  // Not a bound on quality, a sign the test has teeth: most random collisions are deep.
  EXPECT_GT(certain_total, (checked - fcl_free) / 4);
}

// `certain` claims a contact kCertainDepth deep: with the objects' padding 0.9 mm thinner FCL must still find one.
TEST(SphereChecker, CertainContactsAreDeep) {
  for (const bool holding : {false, true}) {
    const Case c{"seed-5-two-stacks", holding, 0.005};
    const CollisionChecker exact = checkerFor(c);
    const CollisionChecker thinner = checkerFor({c.scene, c.holding, c.padding - 0.9 * SphereChecker::kCertainDepth});
    const SphereChecker spheres(exact);
    const std::vector<JointVector> qs = randomStates(100'000, 555 + holding);
    std::size_t certain_count = 0, shallow = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) {
      bool flagged = false, certain = false;
      if (spheres.findCollision(&qs[i], 1, &flagged, &certain) != 0 || !certain) continue;
      ++certain_count;
      if (thinner.isValid(qs[i])) {
        ++shallow;
        ADD_FAILURE() << describe(c) << ": certain, but free with the padding 0.9 mm thinner, state " << i;
      }
    }
    EXPECT_EQ(shallow, 0u);
    EXPECT_GT(certain_count, 5'000u) << describe(c);
  }
}

// inflated(delta) free at q means free wherever no point has moved more than delta: checked at configurations
// moved exactly that far by the joints' reach bound, in random directions, on both kernels.
TEST(SphereChecker, InflatedFreeHoldsWithinItsDelta) {
  std::size_t checked = 0, violations = 0;
  for (const Case& c : {Case{"seed-5-two-stacks", true, 0.005}, Case{"seed-4-one-stack", false, 0.0}}) {
    const CollisionChecker exact = checkerFor(c);
    const std::array<double, kDof>& reach = exact.jointReach();
    for (const double delta : {0.005, 0.02}) {
      for (const SphereChecker::Kernel kernel : {SphereChecker::Kernel::Scalar, SphereChecker::Kernel::Auto}) {
        const SphereChecker inflated = SphereChecker(exact, kernel).inflated(delta);
        std::mt19937_64 rng(99);
        std::normal_distribution<double> normal(0.0, 1.0);
        const std::vector<JointVector> qs = randomStates(kernel == SphereChecker::Kernel::Scalar ? 20'000 : 60'000, 31);
        std::unique_ptr<bool[]> free(new bool[qs.size()]);
        inflated.isValidBatch(qs.data(), qs.size(), free.get());
        for (std::size_t i = 0; i < qs.size(); ++i) {
          if (!free[i]) {
            // Its contacts are grown ones, never certain.
            bool flagged = false, certain = true;
            EXPECT_EQ(inflated.findCollision(&qs[i], 1, &flagged, &certain), 0u);
            EXPECT_FALSE(certain);
            continue;
          }
          JointVector step{};
          double sweep = 0.0;
          for (std::size_t j = 0; j < kDof; ++j) {
            step[j] = normal(rng);
            sweep += std::abs(step[j]) * reach[j];
          }
          JointVector moved = qs[i];
          for (std::size_t j = 0; j < kDof; ++j) moved[j] += step[j] * delta / sweep;
          ++checked;
          if (!exact.isValid(moved)) {
            ++violations;
            ADD_FAILURE() << describe(c) << " delta " << delta << ": inflated free, FCL colliding " << delta
                          << " m away, state " << i;
          }
          bool flagged = false, certain = true;
          const bool found = inflated.findCollision(&qs[i], 1, &flagged, &certain) == 0;
          EXPECT_FALSE(found) << "isValidBatch called it free";
        }
      }
    }
  }
  EXPECT_EQ(violations, 0u);
  EXPECT_GT(checked, 100'000u);
}

// coverBatch on random stretches: where it calls one free, FCL calls free every state of it, sampled every
// twentieth of the stretch and at its ends; with fraction 0 it answers as isValidBatch; the kernels agree; and it
// calls free a good share of the stretches (it would be worth nothing otherwise). Held block and padding, and
// stretches where the tool disc turns against the wrist (joint 5, the pair its table decides) or not.
TEST(SphereChecker, CoverBatchFreeHoldsOverItsWholeStretch) {
  std::size_t checked = 0, violations = 0, free_count = 0, total = 0;
  for (const Case& c : {Case{"seed-5-two-stacks", true, 0.005}, Case{"seed-4-one-stack", false, 0.0}}) {
    const CollisionChecker exact = checkerFor(c);
    const SphereChecker scalar(exact, SphereChecker::Kernel::Scalar), spheres(exact);
    std::mt19937_64 rng(41);
    std::normal_distribution<double> normal(0.0, 1.0);
    const std::vector<JointVector> qs = randomStates(4'000, 43);
    std::unique_ptr<bool[]> plain(new bool[qs.size()]), zero(new bool[qs.size()]);
    spheres.isValidBatch(qs.data(), qs.size(), plain.get());
    const JointVector unit{0.3, -0.2, 0.4, 0.5, 0.7, 1.0};
    spheres.coverBatch(qs.data(), qs.size(), unit, 0.0, zero.get());
    for (std::size_t i = 0; i < qs.size(); ++i) ASSERT_EQ(zero[i], plain[i]) << describe(c) << " state " << i;
    for (const double fraction : {0.01, 0.05, 0.2}) {
      // Batches of 24: on AVX-512, one of 16 lanes and a rest of 8 on AVX2.
      constexpr std::size_t kBatch = 24;
      for (std::size_t i = 0; i + kBatch <= qs.size(); i += kBatch) {
        JointVector dq{};
        const bool wrist = (i / kBatch) % 2 == 0;  // every other batch turns joint 5 a lot
        for (std::size_t j = 0; j < kDof; ++j) dq[j] = 0.5 * normal(rng) + (wrist && j == 4 ? 2.0 : 0.0);
        bool free[kBatch], free_scalar[kBatch];
        spheres.coverBatch(&qs[i], kBatch, dq, fraction, free);
        scalar.coverBatch(&qs[i], kBatch, dq, fraction, free_scalar);
        for (std::size_t l = 0; l < kBatch; ++l) {
          ASSERT_EQ(free[l], free_scalar[l]) << describe(c) << " state " << i + l;
          ++total;
          if (!free[l]) continue;
          ++free_count;
          for (int k = -20; k <= 20; ++k) {
            JointVector q = qs[i + l];
            for (std::size_t j = 0; j < kDof; ++j) q[j] += dq[j] * fraction * k / 20.0;
            ++checked;
            if (!exact.isValid(q)) {
              ++violations;
              ADD_FAILURE() << describe(c) << " fraction " << fraction << ": stretch free, FCL colliding at "
                            << k << "/20, state " << i + l;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(violations, 0u);
  EXPECT_GT(free_count, total / 5) << free_count << " of " << total << " stretches free";
  std::printf("coverBatch: %zu of %zu stretches free, %zu states checked\n", free_count, total, checked);
  // Bad input: nothing is free.
  const CollisionChecker exact = checkerFor({"seed-5-two-stacks", false, 0.0});
  const SphereChecker spheres(exact);
  const JointVector q{0.0, 1.2, -1.5, 0.0, 0.5, 0.0};
  bool free = true;
  spheres.coverBatch(&q, 1, JointVector{std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0, 0}, 0.1, &free);
  EXPECT_FALSE(free);
  free = true;
  spheres.coverBatch(&q, 1, JointVector{}, -0.1, &free);
  EXPECT_FALSE(free);
}

TEST(SphereChecker, InflatedRejectsABadDelta) {
  const CollisionChecker exact = checkerFor({"seed-5-two-stacks", false, 0.0});
  const SphereChecker spheres(exact);
  EXPECT_THROW(spheres.inflated(-0.001), InputError);
  EXPECT_THROW(spheres.inflated(std::numeric_limits<double>::quiet_NaN()), InputError);
}

// Every kernel gives the scalar kernel's answers, alone and in batches of any start and length (for AVX-512,
// lengths on both sides of its 16-lane batches and of the 8-state rest it leaves to AVX2).
TEST(SphereChecker, KernelsSingleAndBatchedCallsAgree) {
  const std::vector<SphereChecker::Kernel> vector_kernels = vectorKernels();
  if (vector_kernels.empty()) GTEST_SKIP() << "this CPU has no AVX2";
  EXPECT_EQ(SphereChecker::autoKernel(), vector_kernels.back());
  for (std::size_t k = 0; k < cases().size(); ++k) {
    const Case& c = cases()[k];
    const CollisionChecker exact = checkerFor(c);
    const SphereChecker scalar(exact, SphereChecker::Kernel::Scalar);
    EXPECT_EQ(scalar.lanes(), 1u);
    EXPECT_EQ(SphereChecker(exact).kernel(), SphereChecker::autoKernel());
    std::vector<JointVector> qs = randomStates(40'003, 77 + k);
    qs[5][2] = std::numeric_limits<double>::quiet_NaN();
    qs[6][0] = std::numeric_limits<double>::infinity();
    qs[7][4] = 1e6;
    std::unique_ptr<bool[]> a(new bool[qs.size()]), b(new bool[qs.size()]);
    scalar.isValidBatch(qs.data(), qs.size(), a.get());
    std::size_t free = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) free += a[i];
    EXPECT_GT(free, 0u) << describe(c);
    EXPECT_FALSE(a[5] || a[6] || a[7]);
    for (const SphereChecker::Kernel kernel : vector_kernels) {
      const SphereChecker vec(exact, kernel);
      EXPECT_EQ(vec.kernel(), kernel);
      EXPECT_EQ(vec.lanes(), 8u);
      vec.isValidBatch(qs.data(), qs.size(), b.get());
      std::size_t differ = 0, single = 0;
      for (std::size_t i = 0; i < qs.size(); ++i) {
        differ += a[i] != b[i];
        single += scalar.isValid(qs[i]) != a[i];
        single += vec.isValid(qs[i]) != a[i];
      }
      EXPECT_EQ(differ, 0u) << describe(c);
      EXPECT_EQ(single, 0u) << describe(c);
      // A search of one state is decided in full by either kernel (a vector kernel fills its lanes with copies
      // of it), so the two agree on it, `certain` too.
      std::size_t search_differ = 0, certain_found = 0;
      for (std::size_t i = 0; i < qs.size(); ++i) {
        bool fa = false, ca = false, fb = false, cb = false;
        const bool found_a = scalar.findCollision(&qs[i], 1, &fa, &ca) == 0;
        const bool found_b = vec.findCollision(&qs[i], 1, &fb, &cb) == 0;
        search_differ += found_a != found_b || found_a != !a[i] || (found_a && (fa != fb || ca != cb));
        certain_found += found_a && ca;
      }
      EXPECT_EQ(search_differ, 0u) << describe(c);
      EXPECT_GT(certain_found, 0u) << describe(c);
      // Batches that start and end anywhere (the tail batch padded) give the same answers.
      for (std::size_t begin : {1u, 3u, 9u}) {
        for (std::size_t n : {7u, 8u, 9u, 16u, 17u, 21u, 24u, 25u, 40u}) {
          bool out[40];
          vec.isValidBatch(qs.data() + begin, n, out);
          for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], a[begin + i]) << describe(c) << " " << begin + i;
        }
      }
    }
  }
}

// findCollision against the full answers: qs[0 .. b) free, the batch at b holds a colliding state, and every
// state it flags collides; runs of every length and start, so the search crosses batches and ends in a padded one.
TEST(SphereChecker, FindCollisionStopsAtTheFirstCollidingBatchAndFlagsOnlyCollisions) {
  const std::vector<SphereChecker::Kernel> kernels = allKernels();
  const Case c{"seed-5-two-stacks", true, 0.005};
  const CollisionChecker exact = checkerFor(c);
  std::vector<JointVector> qs = randomStates(4'000, 4242);
  qs[1500][3] = std::numeric_limits<double>::quiet_NaN();
  for (const SphereChecker::Kernel kernel : kernels) {
    const SphereChecker spheres(exact, kernel);
    std::unique_ptr<bool[]> valid(new bool[qs.size()]);
    spheres.isValidBatch(qs.data(), qs.size(), valid.get());
    std::size_t searches = 0, found = 0, partial = 0;
    for (std::size_t begin = 0; begin + 40 <= qs.size(); begin += 7) {
      const std::size_t count = 1 + (begin / 7) % 40;
      bool flags[40];
      std::fill(flags, flags + 40, false);
      const std::size_t b = spheres.findCollision(qs.data() + begin, count, flags);
      ++searches;
      ASSERT_LE(b, count);
      for (std::size_t i = 0; i < b; ++i) EXPECT_TRUE(valid[begin + i]) << begin + i;
      if (b == count) {
        for (std::size_t i = 0; i < count; ++i) EXPECT_TRUE(valid[begin + i]) << begin + i;
        continue;
      }
      ++found;
      EXPECT_EQ(b % spheres.lanes(), 0u);
      const std::size_t end = std::min(b + spheres.lanes(), count);
      std::size_t flagged = 0, colliding = 0;
      for (std::size_t i = b; i < end; ++i) {
        flagged += flags[i];
        colliding += !valid[begin + i];
        EXPECT_FALSE(flags[i] && valid[begin + i]) << begin + i;
      }
      for (std::size_t i = end; i < count; ++i) EXPECT_FALSE(flags[i]) << "written past the batch";
      EXPECT_GE(flagged, 1u);
      const bool holds_nan = begin + b <= 1500 && 1500 < begin + end;  // decided without the kernel
      EXPECT_TRUE(!holds_nan || flags[1500 - begin]);
      partial += !holds_nan && flagged < colliding;
    }
    EXPECT_GT(found, searches / 4);
    EXPECT_LT(found, searches);
    // With eight lanes the search stops before deciding every lane of some batches: that is its point.
    EXPECT_TRUE(kernel == SphereChecker::Kernel::Scalar || partial > 0);
  }
}

// certainBatch: every state's certain contacts, the same on both kernels and in any batch as a search of that state
// alone finds them, and each one a collision for FCL.
TEST(SphereChecker, CertainBatchAnswersAsOneStateSearchesAndOnlyWhereFclCollides) {
  const std::vector<SphereChecker::Kernel> kernels = allKernels();
  for (std::size_t k = 0; k < cases().size(); ++k) {
    const Case& c = cases()[k];
    const CollisionChecker exact = checkerFor(c);
    std::vector<JointVector> qs = randomStates(6'001, 301 + k);
    qs[3][1] = std::numeric_limits<double>::quiet_NaN();
    qs[4][5] = 1e6;
    std::vector<std::unique_ptr<bool[]>> answers;
    for (const SphereChecker::Kernel kernel : kernels) {
      const SphereChecker spheres(exact, kernel);
      std::unique_ptr<bool[]> certain(new bool[qs.size()]);
      spheres.certainBatch(qs.data(), qs.size(), certain.get());
      std::size_t differ = 0, wrong = 0, found = 0;
      for (std::size_t i = 0; i < qs.size(); ++i) {
        bool flagged = false, alone = false;
        if (spheres.findCollision(&qs[i], 1, &flagged, &alone) != 0) alone = false;
        differ += certain[i] != alone;
        found += certain[i];
        if (certain[i] && exact.isValid(qs[i])) ++wrong;
      }
      EXPECT_EQ(differ, 0u) << describe(c);
      EXPECT_EQ(wrong, 0u) << describe(c);
      EXPECT_GT(found, qs.size() / 50) << describe(c);
      EXPECT_FALSE(certain[3] || certain[4]);
      // A batch that starts anywhere gives the same answers, whatever its length.
      for (const std::size_t n : {13u, 16u, 25u}) {
        bool part[25];
        spheres.certainBatch(qs.data() + 5, n, part);
        for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(part[i], certain[5 + i]) << describe(c);
      }
      answers.push_back(std::move(certain));
    }
    for (std::size_t k = 1; k < answers.size(); ++k)
      for (std::size_t i = 0; i < qs.size(); ++i)
        ASSERT_EQ(answers[0][i], answers[k][i]) << describe(c) << " kernel " << k << ", state " << i;
  }
}

TEST(SphereChecker, FixedLinksInCollisionMakeEverythingColliding) {
  Case c{"seed-5-two-stacks", false, 0.0};
  Scenario s = loadScenario(dataPath("scenarios/seed-5-two-stacks.yaml"));
  // An obstacle through the pedestal.
  Obstacle o;
  o.name = "post";
  o.shape = Obstacle::Shape::Box;
  o.size = Eigen::Vector3d(0.05, 0.05, 0.05);
  o.center = s.basePose().translation() + Eigen::Vector3d(0, 0, -0.4);
  s.obstacles.push_back(o);
  const CollisionChecker exact(test::puma(), s, WorldState::initial(s), test::shippedMatrix());
  const SphereChecker spheres(exact);
  EXPECT_FALSE(exact.isValid(test::degrees(0, 90, -90, 0, 0, 0)));
  EXPECT_FALSE(spheres.isValid(test::degrees(0, 90, -90, 0, 0, 0)));
  bool certain = false;
  const JointVector upright = test::degrees(0, 90, -90, 0, 0, 0);
  spheres.certainBatch(&upright, 1, &certain);
  EXPECT_TRUE(certain);
}

}  // namespace
}  // namespace puma_blocks
