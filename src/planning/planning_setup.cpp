#include "puma_blocks/planning/planning_setup.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "puma_blocks/planning/joint_space.h"
#include "puma_blocks/planning/ompl_logging.h"
#include "puma_blocks/planning/planner_registry.h"
#include "puma_blocks/planning/seed_sequence.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace puma_blocks {

namespace {

// SpaceInformation::printProperties() estimates the probability of a valid state and the length of a valid
// motion from a thousand samples each: a benchmark of many short runs wants that once, not per run. When it is
// printed, its samplers come from a sequence of their own, so that a run plans the same whether it was printed.
class DescribedSpaceInformation : public ob::SpaceInformation {
 public:
  // The default projection's set-up samples the space with the first sampler of the planning sequence; without
  // it, the sequence starts at the second, so that the planner samples what it did with the projection.
  DescribedSpaceInformation(const ob::StateSpacePtr& space, SetupDescription description, std::uint64_t seed,
                            Projection projection)
      : ob::SpaceInformation(space),
        description_(description),
        planning_(seededSamplers(deriveSeed(seed, 0), projection == Projection::Default ? 0 : 1)),
        statistics_(seededSamplers(deriveSeed(seed, 3))) {
    space->setStateSamplerAllocator(planning_);
  }
  void printProperties(std::ostream& out) const override {
    if (description_ == SetupDescription::Sampled) {
      getStateSpace()->setStateSamplerAllocator(statistics_);
      ob::SpaceInformation::printProperties(out);
      getStateSpace()->setStateSamplerAllocator(planning_);
      return;
    }
    out << "Properties of the state space '" << getStateSpace()->getName() << "'\n"
        << "  - dimension: " << getStateDimension() << "\n  - extent: " << getMaximumExtent() << "\n"
        << "  - sampled statistics: left out (see this experiment's first run)\n";
  }

 private:
  SetupDescription description_;
  ob::StateSamplerAllocator planning_, statistics_;
};

}  // namespace

PlanningSetup makePlanningSetup(std::shared_ptr<const CollisionChecker> checker, const JointVector& from,
                                const JointVector& to, const PlanOptions& options, SetupDescription description) {
  configureOmplLogging();
  PlanningSetup setup;
  const Projection projection = plannerUsesProjection(options.planner) ? Projection::Default : Projection::None;
  auto space = makeJointSpace(checker->robot(), projection);
  auto si = std::make_shared<DescribedSpaceInformation>(space, description, options.seed, projection);
  // Single states go to FCL either way: one sphere check costs about as much as FCL's (benchmarks/README.md); the
  // spheres pay in batches, along the motions.
  std::shared_ptr<const SphereChecker> spheres;
  if (options.checker == StateChecker::Spheres) spheres = std::make_shared<const SphereChecker>(*checker);
  setup.validity = std::make_shared<ArmValidityChecker>(si, checker);
  setup.motion = spheres ? std::make_shared<ArmMotionValidator>(si, checker, spheres, options.max_step)
                         : std::make_shared<ArmMotionValidator>(si, checker, options.max_step);
  si->setStateValidityChecker(setup.validity);
  si->setMotionValidator(setup.motion);

  ob::ScopedState<> start(space), goal(space);
  fromJointVector(from, start.get());
  fromJointVector(to, goal.get());

  std::lock_guard<std::recursive_mutex> lock(omplSeedMutex());
  // SimpleSetup makes a path simplifier (one draw) when given its start and goal; that one is replaced below.
  setup.simple = std::make_shared<og::SimpleSetup>(si);
  setup.simple->setStartAndGoalStates(start, goal);
  // The space's default projection (used by KPIECE, SBL, ...) is a random matrix drawn at set-up. The sequence
  // is set again for the planner, so a space without the projection plans the same.
  ompl::RNG::setSeed(deriveSeed(options.seed, 2));
  si->setup();
  ompl::RNG::setSeed(deriveSeed(options.seed, 1));
  setup.planner = makePlanner(options.planner, si);
  setPlannerParams(*setup.planner, options.params);
  setup.simple->setPlanner(setup.planner);
  setup.simple->setup();  // sets the planner up on the problem
  setup.simple->getPathSimplifier() = std::make_shared<og::PathSimplifier>(si, setup.simple->getGoal());
  return setup;
}

}  // namespace puma_blocks
