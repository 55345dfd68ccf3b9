#pragma once
// The Euclidean distance between two joint configurations, rad: the metric of the joint space (OMPL's
// RealVectorStateSpace), of grasp preference and of path lengths.

#include <cmath>

#include "puma_blocks/common/types.h"

namespace puma_blocks {

/// \brief sqrt(sum_j (a_j - b_j)^2), rad.
inline double jointDistance(const JointVector& a, const JointVector& b) {
  double s = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) s += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(s);
}

}  // namespace puma_blocks
