#pragma once
// Partial shortcuts (Hauser & Ng-Thow-Hing, "Fast smoothing of manipulator trajectories using optimal
// bounded-acceleration shortcuts", ICRA 2010): straighten one joint at a time between two points of a path.
// Around an obstacle a full shortcut collides, while the wrist's wandering, which a sampling planner leaves
// in every joint the obstacle does not constrain, can still be taken out joint by joint.

#include <cstdint>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "puma_blocks/common/types.h"

namespace puma_blocks {

/// \brief Settings of partialShortcut(). Plain values with defaults.
struct PartialShortcutOptions {
  int iterations = 120;       ///< attempts (each: two random points of the path, one random joint)
  double max_segment = 0.5;   ///< rad: the path is first subdivided so that straightened joints have vertices
  std::uint64_t seed = 1;     ///< the attempts are a function of this seed
};

/// \brief Shortens `path` (joint-space waypoints, first and last kept) in place by partial shortcuts: between
/// two points a < b along the path, one joint's values at the vertices in between are replaced by the straight
/// interpolation from its value at a to its value at b (by arc length); kept when every changed edge is valid
/// (si's motion validator) and the path gets shorter. Returns how many were kept. Deterministic.
int partialShortcut(const ompl::base::SpaceInformation& si, std::vector<JointVector>& path,
                    const PartialShortcutOptions& options = PartialShortcutOptions{});

/// \brief Takes out the overshoots of `path`'s interior vertices, joint by joint: where a joint at a vertex lies
/// beyond both its neighbours' values, it is moved back to the nearer of them (or a half or a quarter of the way
/// there) when both edges of the vertex stay valid. Each such move shortens that joint's travel on both edges, so
/// no joint moves further. Returns how many were kept. Deterministic.
int clampOvershoots(const ompl::base::SpaceInformation& si, std::vector<JointVector>& path);

}  // namespace puma_blocks
