// ArmMotionValidator with conservative advancement (built with the collision checker) against the validator
// that checks every state (built with the reach bounds only) and against a check 10 times finer: same answers
// on random motions, never accepting one with a colliding state, and far fewer validity checks. Checking with
// the sphere model (the validator built with a SphereChecker) gives the same answers too, and so does each of them
// checking a first state the validity checker left to it (ArmValidityChecker::Deferral).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <thread>

#include <ompl/base/ScopedState.h>

#include "puma_blocks/planning/arm_motion_validator.h"
#include "puma_blocks/planning/arm_validity_checker.h"
#include "puma_blocks/planning/joint_space.h"
#include "test_collision_support.h"

namespace ob = ompl::base;

namespace puma_blocks {
namespace {

using test::puma;

constexpr double kMaxStep = 0.005;

struct ValidatorSetup {
  std::shared_ptr<const CollisionChecker> checker;
  ob::SpaceInformationPtr si;
  std::shared_ptr<ArmValidityChecker> validity;
  std::shared_ptr<ArmMotionValidator> every_state, advancing, finer, raked;

  explicit ValidatorSetup(double padding, bool holding) {
    checker = std::make_shared<const CollisionChecker>(test::seedSceneChecker(padding, holding));
    si = std::make_shared<ob::SpaceInformation>(makeJointSpace(*puma()));
    validity = std::make_shared<ArmValidityChecker>(si, checker);
    si->setStateValidityChecker(validity);
    si->setup();
    every_state = std::make_shared<ArmMotionValidator>(si, checker->jointReach(), kMaxStep);
    advancing = std::make_shared<ArmMotionValidator>(si, checker, kMaxStep);
    finer = std::make_shared<ArmMotionValidator>(si, checker->jointReach(), kMaxStep / 10.0);
    raked = std::make_shared<ArmMotionValidator>(si, checker, std::make_shared<const SphereChecker>(*checker), kMaxStep);
  }
};

// Random motions from valid states: long ones (mostly blocked), short ones, and ones ending near the start.
std::vector<std::pair<JointVector, JointVector>> randomMotions(const CollisionChecker& c, int count,
                                                               std::mt19937_64& rng) {
  std::vector<std::pair<JointVector, JointVector>> out;
  while (static_cast<int>(out.size()) < count) {
    const JointVector a = test::randomConfiguration(*puma(), rng);
    if (!c.isValid(a)) continue;
    JointVector b = test::randomConfiguration(*puma(), rng);
    const double f = std::vector<double>{1.0, 0.3, 0.1}[out.size() % 3];
    for (std::size_t j = 0; j < kDof; ++j) b[j] = a[j] + f * (b[j] - a[j]);
    out.emplace_back(a, b);
  }
  return out;
}

// Runs `check` on the seed scene padded by 0 and 2.5 mm, each without and with a held block.
template <class Check>
void onSeedScenes(Check check) {
  for (const double padding : {0.0, 0.0025}) {
    for (const bool holding : {false, true}) {
      SCOPED_TRACE(testing::Message() << "padding " << padding << (holding ? ", holding" : ""));
      check(ValidatorSetup(padding, holding));
    }
  }
}

TEST(ConservativeAdvancement, SameAnswersAsCheckingEveryStateAndNeverAcceptsACollision) {
  for (const double padding : {0.0, 0.0025}) {
    for (const bool holding : {false, true}) {
      SCOPED_TRACE(testing::Message() << "padding " << padding << (holding ? ", holding" : ""));
      const ValidatorSetup setup(padding, holding);
      std::mt19937_64 rng(7);
      ob::ScopedState<> s1(setup.si), s2(setup.si), last(setup.si);
      int valid = 0, agreeing = 0;
      std::uint64_t checks_every = 0, checks_advancing = 0;
      for (const auto& [a, b] : randomMotions(*setup.checker, 240, rng)) {
        fromJointVector(a, s1.get());
        fromJointVector(b, s2.get());
        const bool fine = setup.finer->checkMotion(s1.get(), s2.get());
        std::uint64_t before = setup.validity->checks();
        const bool every = setup.every_state->checkMotion(s1.get(), s2.get());
        checks_every += setup.validity->checks() - before;
        before = setup.validity->checks();
        const bool advancing = setup.advancing->checkMotion(s1.get(), s2.get());
        checks_advancing += setup.validity->checks() - before;
        // The finer check finding a collision: neither may accept.
        if (!fine) {
          EXPECT_FALSE(advancing);
        }
        if (every == fine) {
          ++agreeing;
          EXPECT_EQ(advancing, every);
        }
        // Same states, so the same answer in any case (the skipped ones are proven free).
        EXPECT_EQ(advancing, every);
        valid += every;

        // The sequential form: the same last valid fraction.
        std::pair<ob::State*, double> last_every{nullptr, -1.0}, last_advancing{last.get(), -1.0};
        const bool seq_every = setup.every_state->checkMotion(s1.get(), s2.get(), last_every);
        const bool seq_advancing = setup.advancing->checkMotion(s1.get(), s2.get(), last_advancing);
        EXPECT_EQ(seq_advancing, seq_every);
        EXPECT_EQ(seq_advancing, every);
        if (!seq_every) {
          EXPECT_EQ(last_advancing.second, last_every.second);
          setup.si->getStateSpace()->interpolate(s1.get(), s2.get(), last_every.second, s2.get());
          EXPECT_TRUE(setup.si->getStateSpace()->equalStates(s2.get(), last.get()));
        }
      }
      EXPECT_GT(valid, 40);
      EXPECT_LT(valid, 200);
      EXPECT_GT(agreeing, 200);
      // Advancement skips most states of long free motions.
      EXPECT_LT(checks_advancing, checks_every);
      EXPECT_GT(setup.advancing->skippedStates(), 0u);
    }
  }
}

TEST(SphereMotionChecking, SameAnswersAsCheckingEveryStateWithFcl) {
  onSeedScenes([](const ValidatorSetup& setup) {
    std::mt19937_64 rng(11);
    ob::ScopedState<> s1(setup.si), s2(setup.si);
    int valid = 0;
    for (const auto& [a, b] : randomMotions(*setup.checker, 240, rng)) {
      fromJointVector(a, s1.get());
      fromJointVector(b, s2.get());
      const bool every = setup.every_state->checkMotion(s1.get(), s2.get());
      EXPECT_EQ(setup.raked->checkMotion(s1.get(), s2.get()), every);
      valid += every;
    }
    EXPECT_GT(valid, 40);
    EXPECT_LT(valid, 200);
    // The spheres answered most states; FCL only those they called colliding.
    EXPECT_GT(setup.raked->rakedStates(), 0u);
    EXPECT_LT(setup.raked->rakedExactChecks(), setup.raked->rakedStates() / 2);
  });
}

// Motions from valid states within 2 cm of the world to the ends `end(a)` draws (none: draw again): the validator
// with spheres answers as the one checking every state with FCL. Returns how many were valid and how many not.
template <class End>
std::pair<int, int> nearContactMotions(const ValidatorSetup& setup, std::mt19937_64& rng, int count, End end) {
  ob::ScopedState<> s1(setup.si), s2(setup.si);
  int valid = 0, invalid = 0;
  for (int k = 0; k < count;) {
    const JointVector a = test::randomConfiguration(*puma(), rng);
    if (!setup.checker->isValid(a) || setup.checker->clearance(a) > 0.02) continue;
    const std::optional<JointVector> b = end(a);
    if (!b) continue;
    ++k;
    fromJointVector(a, s1.get());
    fromJointVector(*b, s2.get());
    const bool every = setup.every_state->checkMotion(s1.get(), s2.get());
    EXPECT_EQ(setup.raked->checkMotion(s1.get(), s2.get()), every) << "motion " << k;
    valid += every;
    invalid += !every;
  }
  return {valid, invalid};
}

// Motions of up to a few hundred states, many of them brushing the world: the sphere checking (stretches proven
// free by the model grown over them, the middles of the others checked, the last few states in sphere windows)
// answers as checking every state with FCL.
TEST(SphereMotionChecking, MotionsNearContactAnswerAsEveryState) {
  onSeedScenes([](const ValidatorSetup& setup) {
    std::mt19937_64 rng(23);
    std::normal_distribution<double> normal(0.0, 1.0);
    const auto [valid, invalid] = nearContactMotions(setup, rng, 400, [&](const JointVector& a) {
      JointVector b = a;
      for (std::size_t j = 0; j < kDof; ++j) b[j] += 0.3 * normal(rng);
      return std::optional<JointVector>(b);
    });
    EXPECT_GT(valid, 100);
    EXPECT_GT(invalid, 40);
  });
}

// Motions of more than 300 states: between the sphere probes, stretches proven free by the sphere model grown over
// them, the middles of the others checked, and the last few states by conservative advancement or sphere windows.
// The answers stay those of checking every state with FCL. It fails when no motion reached the spheres beyond its
// probes.
TEST(SphereMotionChecking, LongMotionsNearContactAnswerAsEveryState) {
  onSeedScenes([](const ValidatorSetup& setup) {
    std::mt19937_64 rng(29);
    std::normal_distribution<double> normal(0.0, 1.0);
    const auto& reach = setup.checker->jointReach();
    const std::uint64_t raked_before = setup.raked->rakedStates();
    const auto [valid, invalid] = nearContactMotions(setup, rng, 150, [&](const JointVector& a) {
      JointVector b = a;
      double sweep = 0.0;
      for (std::size_t j = 0; j < kDof; ++j) {  // within the limits: every motion reaches the probes
        const Joint& joint = puma()->joints()[j];
        b[j] = std::clamp(b[j] + 0.8 * normal(rng), joint.lower, joint.upper);
        sweep += std::abs(b[j] - a[j]) * reach[j];
      }
      return sweep < 300 * kMaxStep ? std::nullopt : std::optional<JointVector>(b);
    });
    EXPECT_GT(valid, 10);
    EXPECT_GT(invalid, 40);
    // Eight probes a motion (a motion this long has no two at one state): more states checked by the spheres
    // were the middles of stretches or in windows.
    EXPECT_GT(setup.raked->rakedStates() - raked_before, 8u * 150u);
  });
}

// screenPolyline rejects a polyline only where checking its interior points and its motions state by state
// would: over random three-edge polylines from valid states (some free, most blocked), never a free one, and it
// rejects some of the blocked ones (the screening is worth running). Without spheres it accepts everything.
TEST(ScreenPolyline, RejectsOnlyWhatTheMotionChecksRejectAndCatchesSome) {
  onSeedScenes([](const ValidatorSetup& setup) {
    std::mt19937_64 rng(12);
    ob::ScopedState<> s1(setup.si), s2(setup.si);
    const auto motions = randomMotions(*setup.checker, 180, rng);
    int rejected = 0, blocked = 0;
    for (std::size_t m = 0; m < motions.size(); ++m) {
      const auto& [a, b] = motions[m];
      // a -> two points off the line -> b, the offsets growing with m.
      std::array<JointVector, 4> polyline{a, a, b, b};
      const double off = 0.05 + 0.5 * static_cast<double>(m % 6) / 6.0;
      for (std::size_t j = 0; j < kDof; ++j) {
        polyline[1][j] = a[j] + (b[j] - a[j]) / 3.0 + off * std::normal_distribution<double>(0.0, 1.0)(rng);
        polyline[2][j] = a[j] + 2.0 * (b[j] - a[j]) / 3.0 + off * std::normal_distribution<double>(0.0, 1.0)(rng);
      }
      bool exact = true;
      for (std::size_t k = 1; exact && k < polyline.size(); ++k) {
        fromJointVector(polyline[k - 1], s1.get());
        fromJointVector(polyline[k], s2.get());
        exact = setup.si->satisfiesBounds(s2.get()) && setup.every_state->checkMotion(s1.get(), s2.get());
      }
      const bool screened = setup.raked->screenPolyline(polyline.data(), polyline.size());
      if (exact) {
        EXPECT_TRUE(screened) << "polyline " << m << " is free but was screened out";
      }
      blocked += !exact;
      rejected += !screened;
      EXPECT_TRUE(setup.advancing->screenPolyline(polyline.data(), polyline.size())) << "no spheres, no screening";
    }
    EXPECT_GT(blocked, 40);
    EXPECT_GT(rejected, blocked / 3) << "the screening caught too few of the blocked polylines";
  });
}

// OMPL's RRTConnect asks `isValid(s) && checkMotion(s, tree state)` of each new goal-tree state. Under a Deferral
// the first answers true and the motion validator checks s itself: for each validator the pair must answer as
// checking s first. The motions start from random states (a third of them colliding) and from states just past
// the boundary of a collision, whose motion back is free but for them: there the pair is false only because the
// validator checked the state it was left, which this test fails without.
TEST(DeferredFirstState, ThePairAnswersAsCheckingTheStateFirst) {
  onSeedScenes([](const ValidatorSetup& setup) {
    std::mt19937_64 rng(31);
    ob::ScopedState<> s1(setup.si), s2(setup.si), last(setup.si);
    const auto pairAnswers = [&](const ArmMotionValidator& v) {
      const ArmValidityChecker::Deferral deferral(*setup.validity);
      return setup.validity->isValid(s1.get()) && v.checkMotion(s1.get(), s2.get());
    };
    int colliding = 0, only_the_first = 0;
    for (int k = 0; k < 300; ++k) {
      JointVector a = test::randomConfiguration(*puma(), rng), b = test::randomConfiguration(*puma(), rng);
      if (k % 2 == 1) {
        // From a free state towards b: the first colliding state at 1/1000 of the way, back to the free one.
        if (!setup.checker->isValid(a)) continue;
        JointVector hit = a;
        bool found = false;
        for (int i = 1; !found && i <= 1000; ++i) {
          for (std::size_t j = 0; j < kDof; ++j) hit[j] = a[j] + (b[j] - a[j]) * i / 1000.0;
          found = !setup.checker->isValid(hit);
        }
        if (!found) continue;
        b = a;
        a = hit;
      } else {
        for (std::size_t j = 0; j < kDof; ++j) b[j] = a[j] + 0.1 * (b[j] - a[j]);
      }
      fromJointVector(a, s1.get());
      fromJointVector(b, s2.get());
      const bool first = setup.validity->validNow(s1.get());
      const bool rest = setup.every_state->checkMotion(s1.get(), s2.get());
      colliding += !first;
      only_the_first += !first && rest;
      for (const ArmMotionValidator* v : {setup.every_state.get(), setup.advancing.get(), setup.raked.get()})
        EXPECT_EQ(pairAnswers(*v), first && rest) << "motion " << k;
      // The sequential form too: a first state left unchecked and colliding ends the motion at its start.
      const ArmValidityChecker::Deferral deferral(*setup.validity);
      ASSERT_TRUE(setup.validity->isValid(s1.get()));
      std::pair<ob::State*, double> last_valid{last.get(), -1.0};
      const bool sequential = setup.advancing->checkMotion(s1.get(), s2.get(), last_valid);
      EXPECT_EQ(sequential, first && rest) << "motion " << k;
      if (!first) {
        EXPECT_EQ(last_valid.second, 0.0);
      }
    }
    EXPECT_GT(colliding, 60);
    EXPECT_GT(only_the_first, 20);
  });
}

// A Deferral holds on the thread that made it only, and not while a motion is checked (Suspension), where the
// validators check their states through the same validity checker.
TEST(DeferredFirstState, OtherThreadsAndTheValidatorsOwnChecksAreNotDeferred) {
  const ValidatorSetup setup(0.0, false);
  const JointVector through_table = test::degrees(70, 10, -150, 0, 0, 0);
  ob::ScopedState<> s(setup.si);
  fromJointVector(through_table, s.get());
  ASSERT_FALSE(setup.validity->isValid(s.get()));
  const ArmValidityChecker::Deferral deferral(*setup.validity);
  EXPECT_TRUE(setup.validity->isValid(s.get()));
  bool elsewhere = true;
  std::thread([&] { elsewhere = setup.validity->isValid(s.get()); }).join();
  EXPECT_FALSE(elsewhere);
  {
    const ArmValidityChecker::Suspension suspension;
    EXPECT_FALSE(setup.validity->isValid(s.get()));
  }
  EXPECT_TRUE(setup.validity->isValid(s.get()));
}

TEST(ConservativeAdvancement, AFreeMotionFarFromEverythingNeedsFewChecks) {
  const ValidatorSetup setup(0.0025, false);
  // Arm straight up, turning joint 1 by 60 degrees and the wrist: 0.4 m from the wall all the way.
  const JointVector a = test::degrees(-60, 90, -90, 0, 0, 0), b = test::degrees(0, 90, -90, 60, 30, 90);
  ob::ScopedState<> s1(setup.si), s2(setup.si);
  fromJointVector(a, s1.get());
  fromJointVector(b, s2.get());
  const unsigned int n = setup.every_state->stepCount(a, b);
  ASSERT_GT(n, 50u);
  std::uint64_t before = setup.validity->checks();
  ASSERT_TRUE(setup.every_state->checkMotion(s1.get(), s2.get()));
  EXPECT_EQ(setup.validity->checks() - before, n);
  before = setup.validity->checks();
  ASSERT_TRUE(setup.advancing->checkMotion(s1.get(), s2.get()));
  EXPECT_LT(setup.validity->checks() - before, n / 4);
}

}  // namespace
}  // namespace puma_blocks
