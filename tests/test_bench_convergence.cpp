// Remaining distance of a tree planner to its goal (benchmark_convergence.h): against hand-computed values, the
// incremental tracker against the brute force on growing random trees, and traces of OMPL's RRT and RRTConnect
// against fresh runs stopped after k iterations (the same seed grows the same tree prefix).

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "planning_queries.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/bench/benchmark_convergence.h"
#include "puma_blocks/planning/planning_setup.h"

namespace ob = ompl::base;

namespace puma_blocks {
namespace {

// A 2-D plane with an always-valid checker and a goal state, for hand-made planner data.
struct Plane {
  std::shared_ptr<ob::RealVectorStateSpace> space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::SpaceInformationPtr si;
  std::vector<ob::State*> states;
  std::unique_ptr<ob::GoalState> goal;

  explicit Plane(double gx, double gy) {
    space->setBounds(-100.0, 100.0);
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    goal = std::make_unique<ob::GoalState>(si);
    ob::ScopedState<> g(space);
    g[0] = gx;
    g[1] = gy;
    goal->setState(g);
  }
  ~Plane() {
    for (ob::State* s : states) si->freeState(s);
  }
  const ob::State* at(double x, double y) {
    ob::State* s = si->allocState();
    s->as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
    s->as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
    states.push_back(s);
    return s;
  }
};

TEST(RemainingDistance, IsTheGapBetweenTheStartSideAndTheGoalSideOrTheGoal) {
  Plane plane(5.0, 0.0);
  ob::PlannerData data(plane.si);
  const ob::State* a = plane.at(0, 0);
  const ob::State* b = plane.at(1, 0);
  const ob::State* g = plane.at(5, 0);
  const ob::State* h = plane.at(3, 0);
  data.addStartVertex(ob::PlannerDataVertex(a, 1));
  data.addEdge(ob::PlannerDataVertex(a, 1), ob::PlannerDataVertex(b, 1));
  // RRT tags the end of an approximate path as a goal vertex: not the goal, so not a goal side.
  data.markGoalState(b);
  // Only the start side counts: a stray vertex near the goal side is on neither.
  data.addVertex(ob::PlannerDataVertex(plane.at(2.9, 0.0), 3));
  EXPECT_DOUBLE_EQ(remainingDistance(data, *plane.goal), 4.0);  // b to the goal state

  data.addGoalVertex(ob::PlannerDataVertex(g, 2));
  data.addEdge(ob::PlannerDataVertex(h, 2), ob::PlannerDataVertex(g, 2));  // edge into the goal, as RRTConnect
  EXPECT_DOUBLE_EQ(remainingDistance(data, *plane.goal), 2.0);  // b to h

  data.addEdge(ob::PlannerDataVertex(b, 1), ob::PlannerDataVertex(h, 2));
  EXPECT_DOUBLE_EQ(remainingDistance(data, *plane.goal), 0.0);  // connected
}

TEST(RemainingDistanceTracker, MatchesTheBruteForceAsTwoTreesGrow) {
  Plane plane(40.0, 30.0);
  ob::PlannerData data(plane.si);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-50.0, 50.0);
  std::vector<const ob::State*> start_tree{plane.at(-40, -30)}, goal_tree{plane.at(40, 30)};
  data.addStartVertex(ob::PlannerDataVertex(start_tree[0], 1));
  RemainingDistanceTracker tracker(*plane.goal);
  EXPECT_DOUBLE_EQ(tracker.update(data), 100.0);  // the start to the goal: a 60-80-100 triangle
  data.addGoalVertex(ob::PlannerDataVertex(goal_tree[0], 2));
  for (int step = 0; step < 300; ++step) {
    // One to three vertices a step, on either tree, each hung on a random vertex of its tree.
    const int added = 1 + step % 3;
    for (int i = 0; i < added; ++i) {
      const bool on_start = rng() % 2 == 0;
      auto& tree = on_start ? start_tree : goal_tree;
      const ob::State* parent = tree[rng() % tree.size()];
      const ob::State* child = plane.at(coordinate(rng), coordinate(rng));
      const int tag = on_start ? 1 : 2;
      data.addEdge(ob::PlannerDataVertex(parent, tag), ob::PlannerDataVertex(child, tag));
      tree.push_back(child);
    }
    ASSERT_DOUBLE_EQ(tracker.update(data), remainingDistance(data, *plane.goal)) << "step " << step;
  }
}

double jointDistance(const JointVector& a, const JointVector& b) {
  double s = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) s += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(s);
}

// What a fresh run with the same seed leaves after exactly k iterations (evaluations of its termination
// condition), by brute force over its planner data.
double distanceAfter(const PlanOptions& options, unsigned int k, bool& solved) {
  const PlanningSetup setup = makePlanningSetup(testing_support::seedScenarioChecker(), testing_support::aboveBlocks(),
                                                testing_support::aboveDestination(), options);
  unsigned int evaluations = 0;
  const ob::PlannerStatus status =
      setup.planner->solve(ob::PlannerTerminationCondition([&] { return evaluations++ >= k; }));
  solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  ob::PlannerData data(setup.simple->getSpaceInformation());
  setup.planner->getPlannerData(data);
  return remainingDistance(data, *setup.simple->getGoal());
}

struct TraceCase {
  const char* planner;
  const char* range;  // "" for OMPL's default (a fifth of the space's extent: few, long steps)
};

class ConvergenceTrace : public ::testing::TestWithParam<TraceCase> {};

TEST_P(ConvergenceTrace, AgreesWithFreshRunsStoppedAfterKIterations) {
  const std::vector<unsigned int> probes{0, 1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144, 233};
  int decreases = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    PlanOptions options;
    options.planner = GetParam().planner;
    if (*GetParam().range != '\0') options.params["range"] = GetParam().range;
    options.seed = seed;
    const auto trace = traceConvergence(testing_support::seedScenarioChecker(), testing_support::aboveBlocks(),
                                        testing_support::aboveDestination(), options, probes);
    ASSERT_EQ(trace.error.size(), probes.size());
    // Before any iteration, only the start is grown: the distance is the start-goal distance.
    EXPECT_DOUBLE_EQ(trace.error[0],
                     jointDistance(testing_support::aboveBlocks(), testing_support::aboveDestination()));
    for (std::size_t i = 1; i < probes.size(); ++i) {
      EXPECT_LE(trace.error[i], trace.error[i - 1]) << "trees only grow; k = " << probes[i];
      if (trace.error[i] < trace.error[i - 1]) ++decreases;
      if (trace.solved_after != 0 && probes[i] >= trace.solved_after) {
        EXPECT_EQ(trace.error[i], 0.0);
      } else {
        EXPECT_GT(trace.error[i], 0.0);
      }
    }
    for (std::size_t i : {1u, 4u, 7u, 10u, 12u}) {
      bool solved = false;
      const double fresh = distanceAfter(options, probes[i], solved);
      if (trace.solved_after != 0 && probes[i] >= trace.solved_after) {
        EXPECT_TRUE(solved) << "seed " << seed << ", k = " << probes[i];
        continue;
      }
      EXPECT_FALSE(solved) << "seed " << seed << ", k = " << probes[i];
      EXPECT_DOUBLE_EQ(trace.error[i], fresh) << "seed " << seed << ", k = " << probes[i];
    }
  }
  EXPECT_GT(decreases, 0) << "the distance never changed: nothing was compared";
}

// RRT with OMPL's default range keeps the start as its nearest vertex for thousands of iterations on this query
// (its long steps land far away, and steps towards the goal hit the wall), so nothing would be compared; with short
// steps it creeps towards the goal.
INSTANTIATE_TEST_SUITE_P(TreePlanners, ConvergenceTrace,
                         ::testing::Values(TraceCase{"rrt", "0.3"}, TraceCase{"rrtconnect", ""},
                                           TraceCase{"rrtconnect", "0.3"}));

}  // namespace
}  // namespace puma_blocks
