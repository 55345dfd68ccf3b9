#pragma once
// The arm's joint space as an OMPL state space, and conversions between OMPL states and JointVector.

#include <cstdint>

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "puma_blocks/common/types.h"
#include "puma_blocks/model/robot_model.h"

namespace puma_blocks {

/// \brief Whether a joint space registers OMPL's default projection.
///
/// The planners that discretise a projection of the space (KPIECE, SBL, PDST, ProjEST, STRIDE; see
/// plannerUsesProjection) need it. Its set-up is paid by every space's setup() whether a planner uses it or not: a
/// random 3 x 6 matrix, then the projection's bounds and cells estimated from sampled states (about a twentieth
/// of a seed-5 solve's planning).
enum class Projection {
  Default,  ///< RealVectorStateSpace's own: a random linear projection, set up with the space
  None,     ///< none registered: a planner that asks for one fails in its setup()
};

/// \brief A 6-D RealVectorStateSpace with the URDF's joint limits as bounds and its joint names as
/// dimension names. Its samplers draw from a local seed (see setSamplerSeed) so runs repeat exactly.
std::shared_ptr<ompl::base::RealVectorStateSpace> makeJointSpace(const RobotModel& model,
                                                                 Projection projection = Projection::Default);

/// \brief Makes every state sampler allocated from `space` from now on seeded deterministically from `seed`
/// (the n-th sampler gets a seed derived from `seed` and n), independent of OMPL's global seed generator.
void setSamplerSeed(ompl::base::StateSpace& space, std::uint64_t seed);

/// \brief Copies an OMPL state of a joint space into a JointVector.
JointVector toJointVector(const ompl::base::State* state);
/// \brief Copies a JointVector into an OMPL state of a joint space.
void fromJointVector(const JointVector& q, ompl::base::State* state);

}  // namespace puma_blocks
