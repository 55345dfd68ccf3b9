// CollisionOptions::padding on the seed's 5-block scene: configurations at a measured distance from the wall
// and between two links flip from valid to invalid as the padding passes that distance; allowed contacts stay
// allowed; the broad phase never drops a pair the padded narrow phase would hit; clearance is net of it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "../src/collision/primitive_collision.h"
#include "puma_blocks/common/input_error.h"
#include "test_collision_support.h"

namespace puma_blocks {
namespace {

using test::degrees;
using test::puma;
using test::shippedMatrix;

using test::PairSet;
using test::pairsOf;

CollisionChecker padded(double padding, const WorldState* world = nullptr) {
  const Scenario s = test::seedFiveBlockScene();
  CollisionOptions options;
  options.padding = padding;
  return CollisionChecker(puma(), s, world ? *world : WorldState::initial(s), shippedMatrix(), options);
}

// Tool point 20 mm short of the wall's near end face, approach +y (as in test_collision_checker.cpp): the
// finger tips face the end face squarely, about 10 mm from it.
const JointVector kToolAtWallEnd = {2.085144, 1.865835, -3.829701, 0.975109, 0.636437, 0.0};
// The grasp of the red block: the finger inner faces 1 mm from the block.
const JointVector kGraspRed = {1.570880, 0.613891, -3.100223, 0.0, -0.655261, 0.0};

// On the straight joint path from kToolAtWallEnd with joint 1 turned 0.3 rad away, through kToolAtWallEnd
// and on 30% further (into the wall): a state whose unpadded clearance is 3..6 mm, by bisection. (Padding
// must stay below the 6.8 mm the forearm box always keeps from the wrist cylinder, link3-link5.)
JointVector nearTheWall(const CollisionChecker& plain) {
  JointVector far = kToolAtWallEnd;
  far[0] -= 0.3;
  const auto at = [&](double t) {
    JointVector q{};
    for (std::size_t j = 0; j < kDof; ++j) q[j] = far[j] + t * (kToolAtWallEnd[j] - far[j]);
    return q;
  };
  double lo = 0.0, hi = 1.3;
  JointVector q = at(1.0);
  for (int i = 0; i < 60; ++i) {
    q = at(0.5 * (lo + hi));
    const double c = plain.clearance(q);
    if (c > 0.006) lo = 0.5 * (lo + hi);
    else if (c < 0.003) hi = 0.5 * (lo + hi);
    else break;
  }
  return q;
}

TEST(CollisionPadding, GraspTurnsInvalidWhenThePaddingPassesTheFingersDistance) {
  const CollisionChecker plain = padded(0.0);
  const CollisionReport r = plain.report(kGraspRed);
  ASSERT_TRUE(r.valid);
  ASSERT_EQ(r.nearest_world, "block:red");
  const double d = r.clearance;  // about 1 mm: finger inner faces to the block's side
  ASSERT_GT(d, 0.0005);
  ASSERT_LT(d, 0.002);
  // A cylinder inflated by p holds everything within p of it and nothing farther than sqrt(2) p.
  for (const double below : {d / std::sqrt(2.0) - 1e-5, 0.5 * d}) {
    const CollisionChecker c = padded(below);
    EXPECT_TRUE(c.isValid(kGraspRed)) << below;
    EXPECT_NEAR(c.clearance(kGraspRed), d - below, 1e-6);
  }
  const CollisionChecker beyond = padded(d + 1e-4);
  EXPECT_FALSE(beyond.isValid(kGraspRed));
  EXPECT_EQ(beyond.clearance(kGraspRed), 0.0);
  EXPECT_EQ(pairsOf(beyond.report(kGraspRed)), (PairSet{{"finger_left", "block:red"}, {"finger_right", "block:red"}}));
}

TEST(CollisionPadding, SelfPairTurnsInvalidWhenThePaddingPassesItsGap) {
  // Wrist bent 90 degrees: the flange rotor (link6) is near the wrist housing (link4) but clear of it.
  const JointVector q = degrees(0, 90, -90, 0, 90, 0);
  const Scenario s = test::seedFiveBlockScene();
  const WorldState w = WorldState::initial(s);
  const std::vector<test::Solid> solids = test::robotSolids(*puma(), s, w, q);
  const auto find = [&](const char* name) {
    return *std::find_if(solids.begin(), solids.end(), [&](const test::Solid& x) { return x.name == name; });
  };
  const test::Solid housing = find("link4"), rotor = find("link6");
  const double gap = collision_detail::distance({housing.type, housing.size}, housing.pose, {rotor.type, rotor.size},
                                                rotor.pose);
  ASSERT_GT(gap, 0.001);
  ASSERT_LT(gap, 0.02);
  // One side is inflated as a cylinder (radius + p, length + 2 p): a superset of everything within p, at most
  // sqrt(2) p out at its rims, so below gap / sqrt(2) the pair is surely free.
  EXPECT_TRUE(padded(0.7 * gap).isValid(q));
  const CollisionChecker beyond = padded(gap + 2e-4);
  EXPECT_FALSE(beyond.isValid(q));
  EXPECT_TRUE(pairsOf(beyond.report(q)).count({"link4", "link6"}));
}

TEST(CollisionPadding, AllowedContactsStayAllowed) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  EXPECT_TRUE(padded(0.0).isValid(kGraspRed));
  // 1 mm from the fingers: within a 2.5 mm padding.
  EXPECT_EQ(pairsOf(padded(0.0025).report(kGraspRed)),
            (PairSet{{"finger_left", "block:red"}, {"finger_right", "block:red"}}));
  const ObjectId red{ObjectId::Kind::Block, s.blockIndex("red")};
  for (const char* finger : {"finger_left", "finger_right"})
    w.allowed_contacts.push_back({ObjectId{ObjectId::Kind::Link, puma()->linkIndex(finger)}, red});
  EXPECT_TRUE(padded(0.0025, &w).isValid(kGraspRed));
}

TEST(CollisionPadding, HeldBlockNearTheWallTurnsInvalidWhenThePaddingPassesItsDistance) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  w.held_block = s.blockIndex("white");
  const JointVector high = degrees(0, 90, -90, 0, 0, 0);
  // Straight up: the held block is far from everything but the gripper holding it (never checked).
  EXPECT_TRUE(padded(0.005, &w).isValid(high));
  // Near the wall's end face (see nearTheWall), the held block, 20 mm ahead of the finger tips, nearest.
  const CollisionChecker plain(puma(), s, w, shippedMatrix());
  const JointVector q = nearTheWall(plain);
  const CollisionReport r = plain.report(q);
  ASSERT_TRUE(r.valid);
  ASSERT_EQ(r.nearest_robot, "held:white");
  ASSERT_EQ(r.nearest_world, "wall");
  const double d = r.clearance;
  ASSERT_GT(d, 0.003);
  ASSERT_LT(d, 0.006);
  // Inflating the wall (a box) by p holds everything within p of it and nothing farther than sqrt(3) p.
  EXPECT_TRUE(padded(d / std::sqrt(3.0) - 1e-5, &w).isValid(q));
  EXPECT_TRUE(padded(0.5 * d, &w).isValid(q));
  const CollisionChecker beyond = padded(d + 2e-4, &w);
  EXPECT_FALSE(beyond.isValid(q));
  EXPECT_TRUE(pairsOf(beyond.report(q)).count({"held:white", "wall"}));
}

// With padding the bounding-sphere broad phase must still pass every pair the padded narrow phase hits:
// isValid agrees with testing every pair (PairSelection::All) on random configurations.
TEST(CollisionPadding, BroadPhaseKeepsEveryPaddedHit) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  w.held_block = s.blockIndex("white");
  for (const double padding : {0.0025, 0.006}) {
    const CollisionChecker c = padded(padding, &w);
    std::mt19937_64 rng(17);
    int hits = 0;
    for (int i = 0; i < 600; ++i) {
      const JointVector q = test::randomConfiguration(*puma(), rng);
      const auto all = c.narrowPhasePairs(q, CollisionChecker::PairSelection::All);
      const bool any = std::any_of(all.begin(), all.end(), [](const PrimitivePair& p) { return p.intersecting; });
      EXPECT_EQ(c.isValid(q), !any) << padding;
      hits += any;
    }
    EXPECT_GT(hits, 100);
    EXPECT_LT(hits, 550);
  }
}

TEST(CollisionPadding, MorePaddingNeverValidatesMore) {
  const CollisionChecker plain = padded(0.0), some = padded(0.0025), more = padded(0.006);
  std::mt19937_64 rng(23);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const JointVector q = test::randomConfiguration(*puma(), rng);
    if (more.isValid(q)) {
      EXPECT_TRUE(some.isValid(q));
    }
    if (some.isValid(q)) {
      EXPECT_TRUE(plain.isValid(q));
    }
    differ += plain.isValid(q) != more.isValid(q);
  }
  EXPECT_GT(differ, 0);
}

TEST(CollisionPadding, RejectsANegativeOrNonFinitePadding) {
  EXPECT_THROW(padded(-0.001), InputError);
  EXPECT_THROW(padded(std::nan("")), InputError);
  EXPECT_THROW(padded(std::numeric_limits<double>::infinity()), InputError);
  EXPECT_EQ(padded(0.004).padding(), 0.004);
}

}  // namespace
}  // namespace puma_blocks
