#pragma once
// A cheap first try for a motion whose straight line is blocked: straight motions through one or two sampled via
// points, the shortest free path kept. Round an obstacle that a small detour clears (the end
// of the wall, with the elbow drawn in) it finds a path close to the shortest in a fraction of a millisecond,
// which a sampling planner's path, even shortcut, rarely is.

#include <cstdint>
#include <optional>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "puma_blocks/common/types.h"
#include "puma_blocks/planning/arm_motion_validator.h"

namespace puma_blocks {

/// \brief Settings of viaPointPath(). Plain values with defaults.
struct ViaPointOptions {
  int samples_per_spread = 40;               ///< via points drawn at each spread
  std::vector<double> spreads{0.3, 0.6, 1.0, 1.5};  ///< rad: standard deviations per joint, tried in order
  std::uint64_t seed = 1;                    ///< the draws are a function of this seed
  /// s: the search gives up after this long, like a planner at its time limit (only then does the result depend
  /// on the machine's speed).
  double time_limit = 1.0;
  /// si's motion validator, when it has a sphere model: each candidate is then screened before its motions are
  /// checked (viaPointPath). Null: no screening.
  const ArmMotionValidator* screen = nullptr;
  /// Threads that check a spread's candidates side by side, 32 at a time (parallelFor; 0: one a core). The path
  /// is the same with any number: the first valid candidate in the order of length, whichever thread found it.
  unsigned threads = 1;
};

/// \brief The shortest path through one or two via points whose straight motions are valid (si's motion
/// validator). Candidates, with offsets drawn from N(0, spread^2) per joint and clamped into the joint bounds:
/// the midpoint offset in every joint, the midpoint offset in the first three joints, or both ends offset alike
/// in the first three joints (draw in, turn, reach out). The first spread that yields a path ends the search (a
/// wider one would be longer); candidates are checked in order of length, so the first valid one is the
/// shortest drawn. nullopt if none. Deterministic.
///
/// With `options.screen`, each candidate first goes through ArmMotionValidator::screenPolyline (a sphere batch,
/// the exact checker where the spheres call a state colliding), which rejects only what its via points' and
/// motions' checks would: the path found is the same, found sooner.
std::optional<std::vector<JointVector>> viaPointPath(const ompl::base::SpaceInformation& si, const JointVector& from,
                                                     const JointVector& to,
                                                     const ViaPointOptions& options = ViaPointOptions{});

}  // namespace puma_blocks
