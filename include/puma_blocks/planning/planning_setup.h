#pragma once
// One planning problem as OMPL sees it, built the same way for `plan`/`solve` (planMotion) and `bench`
// (OMPL's Benchmark): the joint space, the arm's validity checker and motion validator, start and goal, and a
// planner, all seeded so that a run is a function of its seed alone, also when runs share a process.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/types.h"
#include "puma_blocks/planning/arm_motion_validator.h"
#include "puma_blocks/planning/arm_validity_checker.h"
#include "puma_blocks/planning/motion_planner.h"
#include "puma_blocks/planning/seeded_sampler.h"

namespace puma_blocks {

/// \brief Everything one planning run uses. The objects are shared with `simple` (its space information holds
/// `validity` and `motion`), so their check counters count this run's checks.
struct PlanningSetup {
  std::shared_ptr<ompl::geometric::SimpleSetup> simple;  ///< space, checkers, start, goal, planner, simplifier
  std::shared_ptr<ArmValidityChecker> validity;
  std::shared_ptr<ArmMotionValidator> motion;
  ompl::base::PlannerPtr planner;  ///< `options.planner` with `options.params`, set up on `simple`'s problem
};

/// \brief What the setup's print() tells about the space (ompl::tools::Benchmark prints the setup into every log).
enum class SetupDescription {
  Sampled,  ///< OMPL's full description, with statistics it samples from the space (thousands of checks)
  Brief     ///< the same without the sampled statistics (validity probability, valid motion length, speed)
};

/// \brief Builds the problem of moving from `from` to `to` on `checker`'s scene, with the planner named in
/// `options` (its parameters set, set up) and a path simplifier (`simple->getPathSimplifier()`). States are
/// checked as `options.checker` says (with StateChecker::Spheres, a SphereChecker is built from `checker`).
///
/// Seeding, from `options.seed` only: state samplers draw from deriveSeed(seed, 0) (the n-th sampler allocated
/// gets the n-th seed of that sequence), the space's projection is made after RNG::setSeed(deriveSeed(seed, 2))
/// and the planner, its set-up and the simplifier after RNG::setSeed(deriveSeed(seed, 1)), all under
/// omplSeedMutex(). `options.time_limit` and `options.simplify` are not used here.
/// Thread safe: concurrent calls give the same setups as sequential ones.
/// \throws InputError for an unknown planner or parameter (see makePlanner, setPlannerParams).
PlanningSetup makePlanningSetup(std::shared_ptr<const CollisionChecker> checker, const JointVector& from,
                                const JointVector& to, const PlanOptions& options,
                                SetupDescription description = SetupDescription::Sampled);

}  // namespace puma_blocks
