// The collision checker on the seed's 5-block scene: known free and colliding configurations (each explained
// by its geometry), an FCL-free cross-check on random configurations, clearance against brute force, reports,
// held blocks, allowed contacts, joint reach, and thread safety.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <thread>

#include "../src/collision/primitive_collision.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "test_collision_support.h"

namespace puma_blocks {
namespace {

using test::degrees;
using test::puma;
using test::shippedMatrix;

using test::PairSet;
using test::pairsOf;

CollisionChecker sceneChecker(const WorldState* world = nullptr) {
  const Scenario s = test::seedFiveBlockScene();
  return CollisionChecker(puma(), s, world ? *world : WorldState::initial(s), shippedMatrix());
}

// Grasp of the red block (top of the yellow-red column at (0.15, 0.6)): tool point at the block centre,
// approach straight down; the fingers straddle the 60 mm block 1 mm clear on each side (solved numerically).
const JointVector kGraspRed = {1.570880, 0.613891, -3.100223, 0.0, -0.655261, 0.0};
// The same approach 40 mm lower: the palm (60 mm above the tool point) sinks into the red block's top.
const JointVector kBelowGraspRed = {1.570880, 0.536542, -3.073220, 0.0, -0.604915, 0.0};
// Tool point 20 mm short of the wall's near end face (y = 0.5) at x = 0, z = 0.6, approach +y: the finger
// tips stop 10 mm short of the wall, a held block (30 mm beyond the tool point) pokes 10 mm into it.
const JointVector kToolAtWallEnd = {2.085144, 1.865835, -3.829701, 0.975109, 0.636437, 0.0};

TEST(CollisionChecker, NamedPosesHighAboveTheTableAreFree) {
  const CollisionChecker c = sceneChecker();
  // qr: arm straight up at the shoulder, 0.41 m from the wall; qz: upper arm horizontal, forearm up.
  for (const JointVector& q : {degrees(0, 90, -90, 0, 0, 0), degrees(0, 0, 0, 0, 0, 0), degrees(0, 0, -90, 0, 0, 0)}) {
    EXPECT_TRUE(c.isValid(q));
    const CollisionReport r = c.report(q);
    EXPECT_TRUE(r.valid);
    EXPECT_TRUE(r.pairs.empty());
    // Nearest: the trunk (radius 0.09 about the shoulder axis) to the wall's near end at y = 0.5.
    EXPECT_NEAR(r.clearance, 0.41, 1e-4);
    EXPECT_EQ(r.nearest_robot, "link1");
    EXPECT_EQ(r.nearest_world, "wall");
  }
}

TEST(CollisionChecker, GraspAroundABlockIsFreeWithTheFingersOneMillimetreClear) {
  const CollisionChecker c = sceneChecker();
  EXPECT_TRUE(c.isValid(kGraspRed));
  const CollisionReport r = c.report(kGraspRed);
  EXPECT_TRUE(r.valid);
  // Finger inner faces 31 mm from the block axis, block radius 30 mm.
  EXPECT_NEAR(r.clearance, 0.001, 1e-4);
  EXPECT_EQ(r.nearest_world, "block:red");
  EXPECT_TRUE(r.nearest_robot == "finger_left" || r.nearest_robot == "finger_right");
}

struct KnownCollision {
  const char* what;
  JointVector q;
  PairSet pairs;
};

// Each configuration, and why it collides:
const std::vector<KnownCollision>& knownCollisions() {
  static const std::vector<KnownCollision> cases = {
      // Straight arm (q3 = -90) facing the table (q1 = 60), pitched 30 degrees down: the forearm and wrist
      // housing reach z < 0 over the table; the tool itself ends beyond the table's x = 0.5 edge.
      {"arm through the table", degrees(60, -30, -90, 0, 0, 0), {{"link3", "table"}, {"link4", "table"}}},
      // Straight horizontal arm at q1 = 100: its plane (offset 0.15 m from the shoulder) crosses x = 0 at
      // y = 0.86, 0.37 m above the table: forearm, wrist housing and wrist pass through the wall.
      {"arm through the wall", degrees(100, 0, -90, 0, 0, 0), {{"link3", "wall"}, {"link4", "wall"}, {"link5", "wall"}}},
      // Upper arm 10 degrees up toward the table, forearm 80 degrees up: the forearm crosses z = 0.8 at
      // y = 0.5..0.55, inside the shelf slab.
      {"arm through the shelf", degrees(90, 10, -20, 0, 0, 0), {{"link3", "shelf"}, {"link4", "shelf"}}},
      // The grasp of the red block, 40 mm lower: the palm enters the block.
      {"gripper through a block", kBelowGraspRed, {{"gripper", "block:red"}}},
      // Wrist bent 99 degrees (the limit is 100): the flange rotor (link6, 40..60 mm out, radius 30 mm) swings
      // back past the wrist housing's end face (link4, radius 45 mm, ending 32 mm behind the wrist centre); its
      // rim enters the housing about 4 mm. Not disabled: it depends on q5 (free up to |q5| ~ 95 degrees).
      {"wrist folded onto the wrist housing", degrees(0, 90, -90, 0, 99, 0), {{"link4", "link6"}}},
      // The same fold with the wrist turned 45 degrees and the gripper 90: the palm's 110 mm side now lies in
      // the fold plane and its corner reaches back into the side of the forearm box (link3).
      {"gripper folded into the forearm", degrees(0, 90, -90, 45, 99, 90), {{"link3", "gripper"}, {"link4", "link6"}}},
      // Upper arm 25 degrees below horizontal behind the robot, forearm folded forward and down: the wrist
      // ends beside the pedestal at z = 0.04 and the wrist cylinder (link5, reaching 0.095 m towards the
      // column axis) cuts into the column (radius 0.1).
      {"wrist into the pedestal", degrees(0, 205, 40, 0, 0, 0), {{"base_link", "link5"}}},
  };
  return cases;
}

TEST(CollisionChecker, KnownCollisionsAreInvalidAndReportTheirPairs) {
  const CollisionChecker c = sceneChecker();
  for (const KnownCollision& k : knownCollisions()) {
    SCOPED_TRACE(k.what);
    ASSERT_TRUE(puma()->withinLimits(k.q));
    EXPECT_FALSE(c.isValid(k.q));
    const CollisionReport r = c.report(k.q);
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(r.within_limits);
    EXPECT_EQ(pairsOf(r), k.pairs);
    EXPECT_EQ(r.clearance, 0.0);
    EXPECT_EQ(c.clearance(k.q), 0.0);
  }
}

// The same configurations through the FCL-free check: each reported pair really overlaps.
TEST(CollisionChecker, KnownCollisionsOverlapByTheIndependentPointCheck) {
  const Scenario s = test::seedFiveBlockScene();
  const WorldState w = WorldState::initial(s);
  std::vector<test::Solid> all = test::worldSolids(s, w);
  for (const KnownCollision& k : knownCollisions()) {
    SCOPED_TRACE(k.what);
    std::vector<test::Solid> solids = test::robotSolids(*puma(), s, w, k.q);
    solids.insert(solids.end(), all.begin(), all.end());
    for (const auto& [a, b] : k.pairs) {
      double deepest = -1.0;
      for (const test::Solid& sa : solids)
        for (const test::Solid& sb : solids)
          if (sa.name == a && sb.name == b) deepest = std::max(deepest, test::deepestPenetration(sa, sb, 0.002));
      EXPECT_GT(deepest, 0.0) << a << " - " << b;
    }
  }
}

TEST(CollisionChecker, HeldBlockHitsTheWallWhereTheEmptyGripperDoesNot) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  const CollisionChecker empty(puma(), s, w, shippedMatrix());
  EXPECT_TRUE(empty.isValid(kToolAtWallEnd));
  EXPECT_NEAR(empty.clearance(kToolAtWallEnd), 0.01, 1e-3);  // finger tips 10 mm from the end face

  w.held_block = s.blockIndex("white");
  w.held_in_tool = Pose::Identity();
  const CollisionChecker holding(puma(), s, w, shippedMatrix());
  EXPECT_FALSE(holding.isValid(kToolAtWallEnd));
  EXPECT_EQ(pairsOf(holding.report(kToolAtWallEnd)), (PairSet{{"held:white", "wall"}}));

  // Independent: the held cylinder's surface reaches 10 mm into the wall.
  const auto robot = test::robotSolids(*puma(), s, w, kToolAtWallEnd);
  const auto world = test::worldSolids(s, w);
  const auto held = std::find_if(robot.begin(), robot.end(), [](const test::Solid& x) { return x.name == "held:white"; });
  const auto wall = std::find_if(world.begin(), world.end(), [](const test::Solid& x) { return x.name == "wall"; });
  EXPECT_NEAR(test::deepestPenetration(*held, *wall, 0.001), 0.01, 1e-3);
}

TEST(CollisionChecker, HeldBlockIsNotCheckedAgainstTheGripperHoldingIt) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  w.held_block = s.blockIndex("white");
  // Held 5 mm off centre: the block (radius 30 mm) overlaps the left finger (inner face at 31 mm).
  w.held_in_tool = Pose::Identity();
  w.held_in_tool.translation() = Eigen::Vector3d(0.0, 0.005, 0.0);
  const CollisionChecker c(puma(), s, w, shippedMatrix());
  const JointVector high = degrees(0, 90, -90, 0, 0, 0);
  EXPECT_TRUE(c.isValid(high));
  const auto robot = test::robotSolids(*puma(), s, w, high);
  const auto finger = std::find_if(robot.begin(), robot.end(), [](const test::Solid& x) { return x.name == "finger_left"; });
  EXPECT_GT(test::deepestPenetration(robot.back(), *finger, 0.001), 0.003);
  // ... but it is checked against the rest of the arm: reaching down beside the pedestal, the empty hand is
  // 9 cm from everything, the held block meets the column.
  const JointVector beside_pedestal = degrees(90, -20, -190, 70, -20, -195);
  EXPECT_TRUE(sceneChecker().isValid(beside_pedestal));
  EXPECT_EQ(pairsOf(c.report(beside_pedestal)), (PairSet{{"base_link", "held:white"}}));
}

TEST(CollisionChecker, HeldBlockLeavesTheWorldAtItsOldPlace) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  // Holding red: the lowered grasp no longer meets block:red (it is in the gripper, 40 mm lower with it).
  w.held_block = s.blockIndex("red");
  const CollisionChecker c(puma(), s, w, shippedMatrix());
  const CollisionReport r = c.report(kBelowGraspRed);
  for (const CollisionPair& p : r.pairs) EXPECT_NE(p.second, "block:red");
  // The held block goes down with the gripper: its bottom at z = 0.02, 40 mm into the yellow block below.
  EXPECT_EQ(pairsOf(r), (PairSet{{"held:red", "block:yellow"}}));
}

TEST(CollisionChecker, AllowedContactsAreNotCollisions) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  const auto link = [](const char* name) { return ObjectId{ObjectId::Kind::Link, puma()->linkIndex(name)}; };
  const ObjectId red{ObjectId::Kind::Block, s.blockIndex("red")};
  w.allowed_contacts = {{red, link("gripper")}};  // either order
  EXPECT_TRUE(CollisionChecker(puma(), s, w, shippedMatrix()).isValid(kBelowGraspRed));
  // Allowing the fingers does not excuse the palm.
  w.allowed_contacts = {{link("finger_left"), red}, {link("finger_right"), red}};
  EXPECT_FALSE(CollisionChecker(puma(), s, w, shippedMatrix()).isValid(kBelowGraspRed));

  // Setting the held red block down on yellow: allowed held-block contact with the block below.
  w.held_block = s.blockIndex("red");
  w.allowed_contacts = {{ObjectId{ObjectId::Kind::HeldBlock, 0}, ObjectId{ObjectId::Kind::Block, s.blockIndex("yellow")}}};
  const CollisionChecker placing(puma(), s, w, shippedMatrix());
  EXPECT_TRUE(placing.isValid(kBelowGraspRed));
  // Allowed pairs are not measured by the clearance either.
  EXPECT_GT(placing.clearance(kBelowGraspRed), 0.0);
  w.allowed_contacts = {{ObjectId{ObjectId::Kind::HeldBlock, 0}, ObjectId{ObjectId::Kind::Table, 0}}};
  EXPECT_FALSE(CollisionChecker(puma(), s, w, shippedMatrix()).isValid(kBelowGraspRed));
}

TEST(CollisionChecker, WithoutTheMatrixThePedestalAlwaysTouchesTheUpperArm) {
  const Scenario s = test::seedFiveBlockScene();
  const CollisionChecker c(puma(), s, WorldState::initial(s), SelfCollisionMatrix{});
  const CollisionReport r = c.report(degrees(0, 90, -90, 0, 0, 0));
  EXPECT_FALSE(r.valid);
  // Adjacent links (joined by a joint or rigidly) are in contact too; base_link-link2 is the "always" pair.
  EXPECT_TRUE(pairsOf(r).count({"base_link", "link2"}));
}

TEST(CollisionChecker, PedestalStandingInTheTableMakesEveryConfigurationInvalid) {
  Scenario s = test::seedFiveBlockScene();
  s.table.center = Eigen::Vector3d(0.0, 0.15, -0.01);  // table now covers y -0.05..0.35, through the column
  const CollisionChecker c(puma(), s, WorldState::initial(s), shippedMatrix());
  EXPECT_FALSE(c.isValid(degrees(0, 90, -90, 0, 0, 0)));
  EXPECT_TRUE(pairsOf(c.report(degrees(0, 90, -90, 0, 0, 0))).count({"base_link", "table"}));
}

TEST(CollisionChecker, NonFiniteAndOutOfLimitConfigurations) {
  const CollisionChecker c = sceneChecker();
  JointVector q = degrees(0, 90, -90, 0, 0, 0);
  q[2] = std::nan("");
  EXPECT_FALSE(c.isValid(q));
  EXPECT_FALSE(c.report(q).valid);
  // Out of limits: free of collisions, but report() says invalid.
  const JointVector beyond = degrees(170, 90, -90, 0, 0, 0);
  EXPECT_TRUE(c.isValid(beyond));
  const CollisionReport r = c.report(beyond);
  EXPECT_FALSE(r.within_limits);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.pairs.empty());
}

TEST(CollisionChecker, RejectsInconsistentWorldStates) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  w.held_block = 7;
  EXPECT_THROW(CollisionChecker(puma(), s, w, shippedMatrix()), InputError);
  w = WorldState::initial(s);
  w.block_positions.pop_back();
  EXPECT_THROW(CollisionChecker(puma(), s, w, shippedMatrix()), InputError);
  SelfCollisionMatrix bad;
  bad.disabled = {{"link1", "elbow"}};
  EXPECT_THROW(CollisionChecker(puma(), s, WorldState::initial(s), bad), InputError);
}

TEST(CollisionChecker, InitialWorldStateHasTheScenarioBlocks) {
  const Scenario s = test::seedFiveBlockScene();
  const WorldState w = WorldState::initial(s);
  ASSERT_EQ(w.block_positions.size(), s.blocks.size());
  for (std::size_t i = 0; i < s.blocks.size(); ++i) EXPECT_EQ(w.block_positions[i], s.blocks[i].position);
  EXPECT_EQ(w.held_block, -1);
  EXPECT_TRUE(w.allowed_contacts.empty());
}

// Enabled self pairs of the shipped matrix, by link name.
bool selfPairChecked(const std::string& a, const std::string& b) {
  if (a == b) return false;
  for (const auto& d : shippedMatrix().disabled)
    if ((d.first == a && d.second == b) || (d.first == b && d.second == a)) return false;
  return true;
}

// Whenever surface points of one solid lie more than 1 mm inside another (a world object, or a link it is
// checked against), isValid must say so. Points 1 cm apart, 1000 uniform configurations.
TEST(CollisionChecker, AgreesWithAnIndependentPointCheckOnRandomConfigurations) {
  const Scenario s = test::seedFiveBlockScene();
  const WorldState w = WorldState::initial(s);
  const CollisionChecker c(puma(), s, w, shippedMatrix());
  const std::vector<test::Solid> world = test::worldSolids(s, w);
  std::vector<test::Solid> local = test::robotSolids(*puma(), s, w, JointVector{});
  // Surface points in each primitive's own frame, moved per configuration.
  std::vector<std::vector<Eigen::Vector3d>> points;
  for (test::Solid& solid : local) {
    solid.pose = Pose::Identity();
    points.push_back(test::surfacePoints(solid, 0.01));
  }
  std::mt19937_64 rng(2024);
  int penetrating = 0, invalid = 0;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const JointVector q = test::randomConfiguration(*puma(), rng);
    std::vector<test::Solid> robot = test::robotSolids(*puma(), s, w, q);
    // Everything a robot primitive is checked against, with the transform into its frame.
    std::vector<std::vector<std::pair<const test::Solid*, Pose>>> against(robot.size());
    for (std::size_t a = 0; a < robot.size(); ++a) {
      for (const test::Solid& o : world) against[a].emplace_back(&o, o.pose.inverse() * robot[a].pose);
      for (const test::Solid& o : robot)
        if (selfPairChecked(robot[a].name, o.name)) against[a].emplace_back(&o, o.pose.inverse() * robot[a].pose);
    }
    double deepest = -1.0;
    std::string which;
    for (std::size_t a = 0; a < robot.size() && deepest <= 0.001; ++a) {
      for (const auto& [o, to_o] : against[a]) {
        for (const Eigen::Vector3d& pl : points[a]) {
          const double d = test::penetrationLocal(*o, to_o * pl);
          if (d > deepest) deepest = d, which = robot[a].name + " in " + o->name;
        }
      }
    }
    const bool valid = c.isValid(q);
    invalid += !valid;
    if (deepest > 0.001) {
      ++penetrating;
      EXPECT_FALSE(valid) << which << " by " << deepest << " m at q = " << q[0] << " " << q[1] << " " << q[2] << " "
                          << q[3] << " " << q[4] << " " << q[5];
    }
  }
  // The check must have had something to find: with the trimmed wrist about a fifth of the configurations
  // penetrate by more than 1 mm (180 of these 1000).
  EXPECT_GT(penetrating, n / 8);
  EXPECT_GE(invalid, penetrating);
}

// clearance() against the smallest distance from surface points (4 mm apart) of the moving geometry to the
// world objects: the true distance is at most that, and at most half a grid diagonal less.
TEST(CollisionChecker, ClearanceMatchesBruteForceDistance) {
  const Scenario s = test::seedFiveBlockScene();
  const WorldState w = WorldState::initial(s);
  const CollisionChecker c(puma(), s, w, shippedMatrix());
  const std::vector<test::Solid> world = test::worldSolids(s, w);
  std::vector<int> links;
  std::vector<test::Solid> local = test::robotSolids(*puma(), s, w, JointVector{}, &links);
  std::vector<std::vector<Eigen::Vector3d>> points;
  const double spacing = 0.004;
  for (test::Solid& solid : local) {
    solid.pose = Pose::Identity();
    points.push_back(test::surfacePoints(solid, spacing));
  }
  std::vector<JointVector> configurations = {kGraspRed, degrees(0, 90, -90, 0, 0, 0), kToolAtWallEnd};
  std::mt19937_64 rng(11);
  while (configurations.size() < 30) {
    const JointVector q = test::randomConfiguration(*puma(), rng);
    if (c.isValid(q) && c.clearance(q) < 0.15) configurations.push_back(q);
  }
  for (const JointVector& q : configurations) {
    const std::vector<test::Solid> robot = test::robotSolids(*puma(), s, w, q);
    double brute = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < robot.size(); ++a) {
      if (puma()->drivingJoint(links[a]) < 0) continue;  // the pedestal does not count
      for (const Eigen::Vector3d& pl : points[a]) {
        const Eigen::Vector3d p = robot[a].pose * pl;
        for (const test::Solid& o : world) brute = std::min(brute, test::pointDistance(o, p));
      }
    }
    const double d = c.clearance(q);
    EXPECT_LE(d, brute + 1e-5);
    EXPECT_GE(d, brute - spacing * M_SQRT1_2 - 1e-5);
    EXPECT_EQ(c.report(q).clearance, d);
  }
}

// The narrow phase (libccd MPR on caller-owned objects) gives fcl::collide's answers on every pair the checker
// tests, except within FCL's tolerance of touching. With the hand empty, and holding a block tilted in the
// grip (a shape whose pose is turned from its link's frame).
TEST(CollisionChecker, NarrowPhaseAgreesWithFclCollide) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState tilted = WorldState::initial(s);
  tilted.held_block = s.blockIndex("white");
  tilted.held_in_tool = Pose::Identity();
  tilted.held_in_tool.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  tilted.held_in_tool.translation() = Eigen::Vector3d(0.0, 0.0, 0.02);
  const CollisionChecker empty = sceneChecker(), holding = sceneChecker(&tilted);
  for (const CollisionChecker* c : {&empty, &holding}) {
    std::mt19937_64 rng(5);
    int hits = 0, compared = 0, held = 0;
    for (int i = 0; i < 300; ++i) {
      const JointVector q = test::randomConfiguration(*puma(), rng);
      for (const PrimitivePair& p : c->narrowPhasePairs(q, CollisionChecker::PairSelection::All)) {
        const collision_detail::Primitive a{p.first.type, p.first.size}, b{p.second.type, p.second.size};
        const double gap = collision_detail::distance(a, p.first.origin, b, p.second.origin);
        if (std::abs(gap) < 1e-4 && gap != -1.0) continue;  // touching, within tolerance
        EXPECT_EQ(p.intersecting, collision_detail::collideReference(a, p.first.origin, b, p.second.origin))
            << p.first_name << " - " << p.second_name;
        ++compared;
        hits += p.intersecting;
        held += p.first_name == "held:white" || p.second_name == "held:white";
      }
    }
    EXPECT_GT(compared, 10000);
    EXPECT_GT(hits, 100);
    if (c == &holding) {
      EXPECT_GT(held, 1000);
    }
  }
}

TEST(CollisionChecker, IsValidTestsExactlyTheBroadPhaseSurvivorsUpToTheFirstHit) {
  const CollisionChecker c = sceneChecker();
  const auto free = c.narrowPhasePairs(degrees(0, 90, -90, 0, 0, 0), CollisionChecker::PairSelection::AsIsValid);
  for (const PrimitivePair& p : free) EXPECT_FALSE(p.intersecting);
  const auto hit = c.narrowPhasePairs(kBelowGraspRed, CollisionChecker::PairSelection::AsIsValid);
  ASSERT_FALSE(hit.empty());
  EXPECT_TRUE(hit.back().intersecting);
  EXPECT_EQ(std::count_if(hit.begin(), hit.end(), [](const PrimitivePair& p) { return p.intersecting; }), 1);
  EXPECT_LT(free.size(), c.narrowPhasePairs(degrees(0, 90, -90, 0, 0, 0), CollisionChecker::PairSelection::All).size());
}

// Joint reach bounds every surface point's distance from the joint's axis, and is not wildly loose.
TEST(CollisionChecker, JointReachBoundsTheDistanceFromEachAxis) {
  const Scenario s = test::seedFiveBlockScene();
  WorldState w = WorldState::initial(s);
  w.held_block = s.blockIndex("white");
  const CollisionChecker c(puma(), s, w, shippedMatrix());
  const auto& reach = c.jointReach();
  std::vector<int> links;
  std::vector<test::Solid> local = test::robotSolids(*puma(), s, w, JointVector{}, &links);
  std::vector<std::vector<Eigen::Vector3d>> points;
  for (test::Solid& solid : local) {
    solid.pose = Pose::Identity();
    points.push_back(test::surfacePoints(solid, 0.01));
  }
  std::array<double, kDof> seen{};
  std::mt19937_64 rng(3);
  for (int i = 0; i < 400; ++i) {
    const JointVector q = test::randomConfiguration(*puma(), rng);
    LinkPoses poses;
    computeLinkPoses(*puma(), q, poses);
    const std::vector<test::Solid> robot = test::robotSolids(*puma(), s, w, q);
    for (std::size_t j = 0; j < kDof; ++j) {
      const Pose axis_frame = s.basePose() * poses.pose[static_cast<std::size_t>(puma()->joints()[j].link)];
      const Eigen::Vector3d o = axis_frame.translation(), u = axis_frame.linear().col(2);
      for (std::size_t a = 0; a < robot.size(); ++a) {
        if (puma()->drivingJoint(links[a]) < static_cast<int>(j)) continue;  // not moved by joint j
        for (const Eigen::Vector3d& pl : points[a]) {
          const Eigen::Vector3d v = robot[a].pose * pl - o;
          seen[j] = std::max(seen[j], (v - v.dot(u) * u).norm());
        }
      }
    }
  }
  for (std::size_t j = 0; j < kDof; ++j) {
    EXPECT_LE(seen[j], reach[j]) << "joint " << j + 1;
    EXPECT_GE(seen[j], 0.5 * reach[j]) << "joint " << j + 1;
  }
  // Without the held block nothing moved by any joint is farther out.
  for (std::size_t j = 0; j < kDof; ++j) EXPECT_LE(sceneChecker().jointReach()[j], reach[j]);
}

TEST(CollisionChecker, ManyThreadsGetTheSameAnswersAsOne) {
  const CollisionChecker c = sceneChecker();
  std::mt19937_64 rng(99);
  std::vector<JointVector> qs(4000);
  for (JointVector& q : qs) q = test::randomConfiguration(*puma(), rng);
  std::vector<char> expected(qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) expected[i] = c.isValid(qs[i]);
  const int threads = 6, rounds = 3;
  std::vector<std::vector<char>> got(threads, std::vector<char>(qs.size()));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int r = 0; r < rounds; ++r)
        for (std::size_t i = 0; i < qs.size(); ++i) {
          const std::size_t k = (i + static_cast<std::size_t>(t) * 577) % qs.size();  // different orders
          got[static_cast<std::size_t>(t)][k] = c.isValid(qs[k]);
        }
    });
  }
  for (std::thread& th : pool) th.join();
  for (int t = 0; t < threads; ++t) EXPECT_EQ(got[static_cast<std::size_t>(t)], expected) << "thread " << t;
  const auto free_count = std::count(expected.begin(), expected.end(), 1);
  EXPECT_GT(free_count, 500);
  EXPECT_LT(free_count, 3500);
}

// Checkers share what they hold of the arm alone (its shapes, cover balls, self pairs and their tables) with
// earlier checkers whose arm, held block, self padding and matrix agree. Variants that differ in one of those,
// built one after another for the shared robot (each twice), answer as the same variant built for a robot of its
// own (a new one for each variant), which shares nothing: reports, safe displacements and joint reach.
TEST(CollisionChecker, ShareTheArmSideOnlyWhereWhatItDependsOnAgrees) {
  const Scenario s = test::seedFiveBlockScene();
  const auto make = [&](std::shared_ptr<const RobotModel> robot, double self_padding, int held, double held_z) {
    WorldState w = WorldState::initial(s);
    w.held_block = held;
    w.held_in_tool.translation() = Eigen::Vector3d(0.0, 0.0, held_z);
    CollisionOptions options;
    options.self_padding = self_padding;
    return CollisionChecker(std::move(robot), s, w, shippedMatrix(), options);
  };
  const int white = s.blockIndex("white"), red = s.blockIndex("red");
  struct Variant {
    const char* name;
    double self_padding;
    int held;
    double held_z;
  };
  const Variant variants[] = {{"empty", 0.0, -1, 0.0},
                              {"self padding 1 cm", 0.01, -1, 0.0},
                              {"holding white", 0.0, white, 0.0},
                              {"holding white 3 cm out", 0.0, white, 0.03},
                              {"holding red", 0.0, red, 0.0},
                              {"holding red, self padding 1 cm", 0.01, red, 0.0}};
  std::mt19937_64 rng(31);
  std::vector<JointVector> qs(2000);
  for (JointVector& q : qs) q = test::randomConfiguration(*puma(), rng);
  const auto text = [](const CollisionReport& r) {
    std::string t;
    for (const auto& [a, b] : pairsOf(r)) t += a + "|" + b + ";";
    return t;
  };
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.name);
    const auto own_robot = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(defaultUrdfPath()));
    const CollisionChecker reference = make(own_robot, v.self_padding, v.held, v.held_z);
    for (int copy = 0; copy < 2; ++copy) {
      const CollisionChecker shared = make(puma(), v.self_padding, v.held, v.held_z);
      ASSERT_EQ(shared.jointReach(), reference.jointReach());
      for (const JointVector& q : qs) {
        ASSERT_EQ(text(shared.report(q)), text(reference.report(q)));
        ASSERT_EQ(shared.safeDisplacement(q), reference.safeDisplacement(q));
      }
    }
  }
}

// The shipped scenario file describes the scene these tests build in code.
TEST(CollisionChecker, ShippedSeedScenarioIsTheSceneBuiltInCode) {
  const Scenario file = loadScenario(dataPath("scenarios/seed-5-two-stacks.yaml"));
  const CollisionChecker from_file(puma(), file, WorldState::initial(file), shippedMatrix());
  const CollisionChecker in_code = sceneChecker();
  std::mt19937_64 rng(8);
  for (int i = 0; i < 500; ++i) {
    const JointVector q = test::randomConfiguration(*puma(), rng);
    ASSERT_EQ(from_file.isValid(q), in_code.isValid(q));
    ASSERT_EQ(from_file.clearance(q), in_code.clearance(q));
  }
}

TEST(CollisionChecker, IsMovable) {
  CollisionChecker a = sceneChecker();
  CollisionChecker b = std::move(a);
  EXPECT_TRUE(b.isValid(degrees(0, 90, -90, 0, 0, 0)));
  EXPECT_EQ(b.scene().block_names.size(), 5u);
  EXPECT_TRUE(b.basePose().translation().isApprox(Eigen::Vector3d(0, 0, 0.371)));
}

}  // namespace
}  // namespace puma_blocks
