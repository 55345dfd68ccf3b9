#include "puma_blocks/planning/joint_space.h"

#include <memory>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "puma_blocks/planning/seeded_sampler.h"

namespace ob = ompl::base;

namespace puma_blocks {

namespace {

// RealVectorStateSpace without the default projection, for the planners that never ask for it.
class UnprojectedSpace final : public ob::RealVectorStateSpace {
 public:
  using ob::RealVectorStateSpace::RealVectorStateSpace;
  void registerProjections() override {}
};

}  // namespace

std::shared_ptr<ob::RealVectorStateSpace> makeJointSpace(const RobotModel& model, Projection projection) {
  const auto dimension = static_cast<unsigned int>(kDof);
  auto space = projection == Projection::Default ? std::make_shared<ob::RealVectorStateSpace>(dimension)
                                                 : std::make_shared<UnprojectedSpace>(dimension);
  ob::RealVectorBounds bounds(static_cast<unsigned int>(kDof));
  for (std::size_t j = 0; j < kDof; ++j) {
    bounds.setLow(static_cast<unsigned int>(j), model.joints()[j].lower);
    bounds.setHigh(static_cast<unsigned int>(j), model.joints()[j].upper);
    space->setDimensionName(static_cast<unsigned int>(j), model.joints()[j].name);
  }
  space->setBounds(bounds);
  space->setName("puma560_joints");
  setSamplerSeed(*space, 1);
  return space;
}

void setSamplerSeed(ob::StateSpace& space, std::uint64_t seed) { space.setStateSamplerAllocator(seededSamplers(seed)); }

JointVector toJointVector(const ob::State* state) {
  const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  JointVector q{};
  for (std::size_t j = 0; j < kDof; ++j) q[j] = v[j];
  return q;
}

void fromJointVector(const JointVector& q, ob::State* state) {
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (std::size_t j = 0; j < kDof; ++j) v[j] = q[j];
}

}  // namespace puma_blocks
