#pragma once
// Random arm configurations for the kinematics and collision tests.

#include <random>

#include "puma_blocks/common/types.h"
#include "puma_blocks/model/robot_model.h"

namespace puma_blocks::test {

/// Uniform inside the model's joint limits.
inline JointVector randomConfiguration(const RobotModel& robot, std::mt19937_64& rng) {
  JointVector q{};
  for (std::size_t j = 0; j < kDof; ++j)
    q[j] = std::uniform_real_distribution<double>(robot.joints()[j].lower, robot.joints()[j].upper)(rng);
  return q;
}

}  // namespace puma_blocks::test
