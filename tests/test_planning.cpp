// The OMPL layer on the seed's 5-block scene: the joint space, planners by name and their parameters, the
// geometry-derived motion resolution, and RRTConnect on the across-the-wall query over 50 fixed seeds with every
// path re-checked at 10x finer resolution than the planner used.

#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include "planning_queries.h"
#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "puma_blocks/planning/arm_motion_validator.h"
#include "puma_blocks/planning/joint_space.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/planning/planner_registry.h"
#include "puma_blocks/planning/planning_setup.h"

namespace puma_blocks {
namespace {

using testing_support::aboveBlocks;
using testing_support::aboveDestination;

struct Scene {
  Scenario scenario = loadScenario(dataPath("scenarios/seed-5-two-stacks.yaml"));
  std::shared_ptr<const RobotModel> robot = std::make_shared<const RobotModel>(RobotModel::fromUrdfFile(scenario.urdf));
  SelfCollisionMatrix matrix = SelfCollisionMatrix::load(SelfCollisionMatrix::defaultPath());
  std::shared_ptr<const CollisionChecker> checker =
      std::make_shared<const CollisionChecker>(robot, scenario, WorldState::initial(scenario), matrix);
};

const Scene& scene() {
  static const Scene s;
  return s;
}

// Largest displacement of any point of the robot's link frames between two configurations (an independent,
// sampled measure: link origins and the tool point, in metres).
double frameDisplacement(const RobotModel& robot, const JointVector& a, const JointVector& b) {
  LinkPoses pa, pb;
  computeLinkPoses(robot, a, pa);
  computeLinkPoses(robot, b, pb);
  double d = 0.0;
  for (std::size_t i = 0; i < robot.links().size(); ++i)
    d = std::max(d, (pa.pose[i].translation() - pb.pose[i].translation()).norm());
  return d;
}

TEST(JointSpace, HasTheUrdfBoundsAndJointNames) {
  const auto space = makeJointSpace(*scene().robot);
  ASSERT_EQ(space->getDimension(), 6u);
  for (unsigned j = 0; j < 6; ++j) {
    EXPECT_EQ(space->getDimensionName(j), "j" + std::to_string(j + 1));
    EXPECT_DOUBLE_EQ(space->getBounds().low[j], scene().robot->joints()[j].lower);
    EXPECT_DOUBLE_EQ(space->getBounds().high[j], scene().robot->joints()[j].upper);
  }
}

TEST(PlannerRegistry, KnowsOmplPlannersAndRejectsUnknownNamesAndParameters) {
  auto si = std::make_shared<ompl::base::SpaceInformation>(makeJointSpace(*scene().robot));
  for (const char* name : {"rrt", "rrtconnect", "prm", "rrtstar", "bitstar", "kpiece", "lbkpiece", "est", "sbl"})
    EXPECT_NE(makePlanner(name, si), nullptr) << name;
  EXPECT_THROW(makePlanner("nosuch", si), InputError);
  auto planner = makePlanner("rrtconnect", si);
  EXPECT_NO_THROW(setPlannerParams(*planner, {{"range", "0.3"}}));
  EXPECT_EQ(planner->params().getParams().at("range")->getValue(), "0.3");
  EXPECT_THROW(setPlannerParams(*planner, {{"no_such_parameter", "1"}}), InputError);
}

// OMPL's own names for the planners (each class's getName(), as its benchmark logs write them with a "geometric_"
// prefix) name the same planner as the keys; anything else is left as given, for the error to quote.
TEST(PlannerRegistry, TakesOmplsOwnNamesForEachPlanner) {
  auto si = std::make_shared<ompl::base::SpaceInformation>(makeJointSpace(*scene().robot));
  for (const std::string& key : plannerNames()) {
    const std::string ompl_name = makePlanner(key, si)->getName();
    EXPECT_EQ(canonicalPlannerName(ompl_name), key) << ompl_name;
    EXPECT_EQ(canonicalPlannerName("geometric_" + ompl_name), key) << ompl_name;
    EXPECT_EQ(canonicalPlannerName(key), key);
  }
  EXPECT_EQ(canonicalPlannerName("LazyLBTRRT"), "lazylbtrrt");  // withheld: its reason, not "unknown"
  EXPECT_EQ(canonicalPlannerName("RRTConnect2"), "RRTConnect2");
  EXPECT_EQ(canonicalPlannerName(""), "");
  EXPECT_EQ(makePlanner("KPIECE1", si)->getName(), "KPIECE1");
  EXPECT_TRUE(plannerUsesProjection("KPIECE1"));
}

// Every planner offered runs on the arm's problem without crashing (OMPL 1.5.2's LazyLBTRRT aborted the process
// here, so it is withheld with a reason), and whatever it returns is a valid path or a reported failure.
TEST(PlannerRegistry, EveryPlannerOfferedRunsAShortQueryAndWithheldOnesSayWhy) {
  PlanOptions options;
  options.time_limit = 0.05;
  const JointVector from = testing_support::degrees(0, 90, -90, 0, 0, 0);
  for (const std::string& name : plannerNames()) {
    options.planner = name;
    const PlanResult r = planMotion(scene().checker, from, aboveBlocks(), options);
    EXPECT_TRUE(r.status == PlanResult::Status::Exact || r.status == PlanResult::Status::Approximate ||
                r.status == PlanResult::Status::Failed)
        << name << ": " << toString(r.status);
    if (!r.solved()) continue;
    for (std::size_t j = 0; j < kDof; ++j) {
      EXPECT_NEAR(r.dense.front()[j], from[j], 1e-9) << name;
      EXPECT_NEAR(r.dense.back()[j], aboveBlocks()[j], 1e-9) << name;  // within OMPL's goal threshold
    }
    for (const JointVector& q : r.dense) EXPECT_TRUE(scene().checker->isValid(q)) << name;
  }
  auto si = std::make_shared<ompl::base::SpaceInformation>(makeJointSpace(*scene().robot));
  try {
    makePlanner("lazylbtrrt", si);
    ADD_FAILURE() << "lazylbtrrt is withheld";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not available: OMPL 1.5.2's LazyLBTRRT aborts"), std::string::npos)
        << e.what();
  }
}

// plannerUsesProjection against what each planner does: set up on a space without the default projection, the
// planners listed fail (SelfConfig finds no projection) and the others set up; on the space with it, all do.
TEST(PlannerRegistry, ThePlannersThatUseTheProjectionAreThoseListed) {
  for (const std::string& name : plannerNames()) {
    for (const Projection projection : {Projection::None, Projection::Default}) {
      auto si = std::make_shared<ompl::base::SpaceInformation>(makeJointSpace(*scene().robot, projection));
      si->setStateValidityChecker([](const ompl::base::State*) { return true; });
      si->setup();
      auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
      ompl::base::ScopedState<> start(si), goal(si);
      fromJointVector(aboveBlocks(), start.get());
      fromJointVector(aboveDestination(), goal.get());
      pdef->setStartAndGoalStates(start, goal);
      auto planner = makePlanner(name, si);
      planner->setProblemDefinition(pdef);
      bool failed = false;
      try {
        planner->setup();
      } catch (const ompl::Exception&) {
        failed = true;
      }
      EXPECT_EQ(failed, projection == Projection::None && plannerUsesProjection(name))
          << name << (projection == Projection::None ? " without" : " with") << " the default projection";
    }
  }
}

TEST(ArmMotionValidator, NoPointMovesMoreThanTheStepBetweenInterpolatedStates) {
  auto si = std::make_shared<ompl::base::SpaceInformation>(makeJointSpace(*scene().robot));
  const ArmMotionValidator validator(si, scene().checker->jointReach(), 0.005);
  std::vector<JointVector> states;
  interpolateSegment(validator, aboveBlocks(), aboveDestination(), states, true);
  ASSERT_GT(states.size(), 10u);
  for (std::size_t i = 1; i < states.size(); ++i)
    EXPECT_LE(frameDisplacement(*scene().robot, states[i - 1], states[i]), 0.005 + 1e-12);
}

TEST(MotionPlanner, InvalidEndpointsAreReportedNotPlanned) {
  PlanOptions options;
  const JointVector through_table = testing_support::degrees(70, 10, -150, 0, 0, 0);  // gripper in the table
  const PlanResult r = planMotion(scene().checker, aboveBlocks(), through_table, options);
  EXPECT_EQ(r.status, PlanResult::Status::InvalidGoal);
  EXPECT_NE(r.message.find("collision"), std::string::npos) << r.message;
  JointVector outside = aboveBlocks();
  outside[1] = 10.0;
  EXPECT_EQ(planMotion(scene().checker, outside, aboveDestination(), options).status,
            PlanResult::Status::InvalidStart);
}

// RRTConnect leaves its goal tree's new states to the motion validator (ArmValidityChecker::Deferral), under which
// isValid() answers true; it checks the start and the goal first, so an invalid one is still refused as OMPL
// refuses it, not planned from. Called on the planner directly: planMotion refuses such endpoints before.
TEST(MotionPlanner, RrtConnectLeavingStatesToTheValidatorStillRefusesInvalidEndpoints) {
  const JointVector through_table = testing_support::degrees(70, 10, -150, 0, 0, 0);
  ASSERT_FALSE(scene().checker->isValid(through_table));
  PlanOptions options;
  for (const bool bad_start : {true, false}) {
    const PlanningSetup setup = makePlanningSetup(scene().checker, bad_start ? through_table : aboveBlocks(),
                                                  bad_start ? aboveDestination() : through_table, options);
    const ompl::base::PlannerStatus status = setup.planner->solve(0.5);
    EXPECT_FALSE(setup.simple->getProblemDefinition()->hasExactSolution()) << (bad_start ? "start" : "goal");
    if (bad_start) {
      EXPECT_EQ(status, ompl::base::PlannerStatus::INVALID_START);
    }
  }
  const PlanningSetup good = makePlanningSetup(scene().checker, aboveBlocks(), aboveDestination(), options);
  EXPECT_EQ(good.planner->solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
}

// The two checkers answer every state and motion alike (the spheres only screen, FCL decides), so RRTConnect plans
// the same paths with either, and every state of them is valid: across the wall, seeds 1 to 10.
TEST(MotionPlanner, SpheresAndFclPlanTheSamePaths) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    PlanOptions options;
    options.seed = seed;
    options.checker = StateChecker::Spheres;
    const PlanResult spheres = planMotion(scene().checker, aboveBlocks(), aboveDestination(), options);
    options.checker = StateChecker::Fcl;
    const PlanResult fcl = planMotion(scene().checker, aboveBlocks(), aboveDestination(), options);
    ASSERT_TRUE(spheres.solved() && fcl.solved()) << "seed " << seed;
    EXPECT_EQ(spheres.waypoints, fcl.waypoints) << "seed " << seed;
    for (const JointVector& q : fcl.dense) ASSERT_TRUE(scene().checker->isValid(q)) << "seed " << seed;
  }
}

TEST(MotionPlanner, SameSeedSamePath) {
  PlanOptions options;
  options.seed = 11;
  const PlanResult a = planMotion(scene().checker, aboveBlocks(), aboveDestination(), options);
  const PlanResult b = planMotion(scene().checker, aboveBlocks(), aboveDestination(), options);
  ASSERT_TRUE(a.solved()) << a.message;
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) EXPECT_EQ(a.waypoints[i], b.waypoints[i]);
}

// Statistical, over fixed seeds: RRTConnect solves the across-the-wall query every time within 1 s, and every
// returned path stays valid when re-checked at 0.5 mm (10x finer than the planner's 5 mm).
// The planner checks states max_step apart, so a corner can graze an edge between two checked states: with the
// scene as it is, 2 of 200 across-the-wall paths (seeds 166 and 200) touch the shelf between two of their states,
// and a path simplified with other seeds touched it over 1.4 mm of a 5 mm step. Padding the world by half a step closes that gap: every point of the arm is within half a step of
// where it was at one of the two states, so free states with that padding make a free motion. Planned so, every
// path must pass FCL at a tenth of the step on the scene as it is.
TEST(MotionPlanner, RrtConnectSolvesAcrossTheWallForFiftySeedsAndPathsSurviveAFinerCheck) {
  const Scene& s = scene();
  CollisionOptions half_step;
  half_step.padding = PlanOptions{}.max_step / 2.0;
  const auto padded = std::make_shared<const CollisionChecker>(s.robot, s.scenario, WorldState::initial(s.scenario),
                                                               s.matrix, half_step);
  int solved = 0, grazing = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    PlanOptions options;
    options.seed = seed;
    options.time_limit = 1.0;
    const PlanResult r = planMotion(padded, aboveBlocks(), aboveDestination(), options);
    if (!r.solved()) continue;
    ++solved;
    EXPECT_EQ(r.waypoints.front(), aboveBlocks());
    EXPECT_EQ(r.waypoints.back(), aboveDestination());
    for (std::size_t i = 1; i < r.dense.size(); ++i)
      ASSERT_TRUE(straightMotionValid(*s.checker, r.dense[i - 1], r.dense[i], options.max_step / 10.0))
          << "seed " << seed << ": the path collides between states " << i - 1 << " and " << i;
    // Without the padding: every state the planner checked is free; a graze between two of them is rare.
    options.seed = seed + 1000;
    const PlanResult bare = planMotion(s.checker, aboveBlocks(), aboveDestination(), options);
    ASSERT_TRUE(bare.solved()) << "seed " << options.seed;
    bool grazes = false;
    for (std::size_t i = 0; i < bare.dense.size(); ++i) {
      ASSERT_TRUE(s.checker->isValid(bare.dense[i])) << "seed " << options.seed << ": state " << i;
      grazes = grazes || (i > 0 && !straightMotionValid(*s.checker, bare.dense[i - 1], bare.dense[i], options.max_step / 10.0));
    }
    grazing += grazes;
  }
  EXPECT_EQ(solved, 50);
  EXPECT_LE(grazing, 3) << "of 50 paths planned on the scene as it is graze it between checked states";
}

}  // namespace
}  // namespace puma_blocks
