#pragma once
// A motion to plan on its own: two configurations and the scene between them. Benchmarks replay the
// transfers a solve planned as such queries.

#include <string>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/common/types.h"

namespace puma_blocks {

/// \brief A stand-alone motion query: endpoints and the scene (for benchmarks).
struct MotionQuery {
  std::string name;  ///< e.g. "move3-transfer-to-place", "home"
  JointVector from{};  ///< start configuration, rad
  JointVector to{};    ///< goal configuration, rad
  WorldState world;  ///< block positions, held block and allowed contacts during the motion
};

}  // namespace puma_blocks
