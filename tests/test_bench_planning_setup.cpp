// The planning setup shared by planMotion and bench (planning_setup.h): runs are a function of their seed, also
// when they run on several threads at once, for the planners that draw a random projection too; printing the
// setup (as OMPL's Benchmark does) does not change the run.

#include <atomic>
#include <chrono>
#include <mutex>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "planning_queries.h"
#include "puma_blocks/common/data_paths.h"
#include "puma_blocks/common/input_error.h"
#include "puma_blocks/planning/joint_space.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/planning/planning_setup.h"

namespace puma_blocks {
namespace {

// From the arm upright to above the block stacks: quick for every planner used here.
PlanResult plan(const std::string& planner, std::uint64_t seed) {
  PlanOptions options;
  options.planner = planner;
  options.seed = seed;
  options.time_limit = 30.0;  // generous: only runs that finish can be compared
  return planMotion(testing_support::seedScenarioChecker(), defaultStart(), testing_support::aboveBlocks(), options);
}

TEST(PlanningSetup, ConcurrentRunsPlanWhatSequentialRunsPlan) {
  // KPIECE and SBL also draw the space's random projection; every planner allocates its sampler in solve(). Many
  // short runs on four threads, so that one run's set-up often meets another's draws.
  const std::vector<std::string> planners{"rrtconnect", "kpiece", "sbl", "rrt"};
  constexpr std::size_t kRuns = 32;
  std::vector<PlanResult> sequential;
  for (std::size_t i = 0; i < kRuns; ++i) sequential.push_back(plan(planners[i % planners.size()], i + 1));
  std::vector<PlanResult> concurrent(kRuns);
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (std::size_t i; (i = next++) < kRuns;) concurrent[i] = plan(planners[i % planners.size()], i + 1);
    });
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < kRuns; ++i) {
    const std::string what = planners[i % planners.size()] + " seed " + std::to_string(i + 1);
    ASSERT_TRUE(sequential[i].solved()) << what;
    ASSERT_TRUE(concurrent[i].solved()) << what;
    EXPECT_EQ(sequential[i].waypoints, concurrent[i].waypoints) << what;
    EXPECT_EQ(sequential[i].validity_checks, concurrent[i].validity_checks) << what;
  }
}

TEST(PlanningSetup, SamplersAreMadeUnderTheSeedLock) {
  // Planners allocate their samplers inside solve(); the allocation (one draw from OMPL's global seed generator)
  // must wait while another run is seeding, or it would shift that run's seeds.
  const PlanningSetup setup = makePlanningSetup(testing_support::seedScenarioChecker(), defaultStart(), testing_support::aboveBlocks(),
                                                PlanOptions{});
  std::atomic<bool> allocated{false};
  std::unique_lock<std::recursive_mutex> lock(omplSeedMutex());
  std::thread other([&] {
    setup.simple->getSpaceInformation()->allocStateSampler();
    allocated = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(allocated) << "a sampler was made while the seed lock was held elsewhere";
  lock.unlock();
  other.join();
  EXPECT_TRUE(allocated);
}

TEST(PlanningSetup, BuildsTheArmProblemWithThePlannerNamed) {
  PlanOptions options;
  options.planner = "rrt";
  options.max_step = 0.01;
  const JointVector from = testing_support::aboveBlocks(), to = testing_support::aboveDestination();
  const PlanningSetup setup = makePlanningSetup(testing_support::seedScenarioChecker(), from, to, options);
  EXPECT_EQ(setup.planner->getName(), "RRT");
  EXPECT_EQ(setup.simple->getPlanner(), setup.planner);
  EXPECT_TRUE(setup.planner->isSetup());
  EXPECT_EQ(setup.simple->getStateValidityChecker(), setup.validity);
  EXPECT_EQ(setup.simple->getSpaceInformation()->getMotionValidator(), setup.motion);
  EXPECT_DOUBLE_EQ(setup.motion->maxStep(), 0.01);
  const auto& pdef = *setup.simple->getProblemDefinition();
  EXPECT_EQ(toJointVector(pdef.getStartState(0)), from);
  EXPECT_NE(setup.simple->getPathSimplifier(), nullptr);
  options.planner = "nosuch";
  EXPECT_THROW(makePlanningSetup(testing_support::seedScenarioChecker(), from, to, options), InputError);
}

std::vector<JointVector> rawPath(SetupDescription description, std::string* printed) {
  PlanOptions options;
  options.seed = 9;
  const PlanningSetup setup = makePlanningSetup(testing_support::seedScenarioChecker(), testing_support::aboveBlocks(),
                                                testing_support::aboveDestination(), options, description);
  std::ostringstream out;
  setup.simple->print(out);
  *printed = out.str();
  EXPECT_EQ(setup.planner->solve(ompl::base::timedPlannerTerminationCondition(30.0)),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  std::vector<JointVector> path;
  const auto& geometric = *setup.simple->getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  for (std::size_t i = 0; i < geometric.getStateCount(); ++i) path.push_back(toJointVector(geometric.getState(i)));
  return path;
}

TEST(PlanningSetup, PrintingTheSampledStatisticsDoesNotChangeTheRun) {
  std::string sampled_text, brief_text;
  const auto sampled = rawPath(SetupDescription::Sampled, &sampled_text);
  const auto brief = rawPath(SetupDescription::Brief, &brief_text);
  EXPECT_EQ(sampled, brief);
  EXPECT_NE(sampled_text.find("probability of valid states"), std::string::npos) << sampled_text;
  EXPECT_EQ(brief_text.find("probability of valid states"), std::string::npos) << brief_text;
}

}  // namespace
}  // namespace puma_blocks
