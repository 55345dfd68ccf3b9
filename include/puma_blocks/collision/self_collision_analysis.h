#pragma once
// Deriving the self-collision matrix from the robot's geometry: which link pairs are adjacent, never in
// contact, or always in contact over uniform samples of the joint space.

#include <cstdint>
#include <string>
#include <vector>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/robot_model.h"

namespace puma_blocks {

/// \brief Settings of the sampling (plain struct with defaults).
struct SelfCollisionSampling {
  std::size_t samples = 200000;  ///< uniform configurations within the joint limits
  std::uint64_t seed = 1;        ///< seed of the std::mt19937_64 drawing them
  /// A pair counts as "near" when its primitives grown by this much (metres) touch. A pair is only called
  /// "never in contact" if it was never near, which keeps pairs that come close (and may touch between
  /// samples) checked.
  double padding = 0.01;
};

/// \brief What the sampling found for one pair of links that both carry collision geometry.
struct SelfCollisionPairResult {
  enum class Reason { Checked, Adjacent, Never, Always };
  std::string first, second;   ///< link names, in link order
  Reason reason = Reason::Checked;
  std::uint64_t contacts = 0;  ///< samples in contact (0 for adjacent pairs, which are not sampled)
  std::uint64_t near = 0;      ///< samples within the padding
};

/// \brief The result for every link pair, and the matrix it implies.
struct SelfCollisionAnalysis {
  SelfCollisionSampling sampling;
  std::vector<SelfCollisionPairResult> pairs;
  /// The pairs with reason Adjacent, Never or Always.
  SelfCollisionMatrix matrix() const;
  /// The matrix as an SRDF for `robot_name` (what SelfCollisionMatrix::load reads, and MoveIt): one
  /// `<disable_collisions link1= link2= reason=/>` a pair, reason Adjacent, Never or Always, after `header` as an
  /// XML comment (a "--" in it is written "- -", which a comment may not hold).
  std::string toSrdf(const std::string& robot_name, const std::string& header) const;
};

/// "adjacent", "never", "always" or "checked".
const char* reasonName(SelfCollisionPairResult::Reason reason);

/// \brief Samples `sampling.samples` configurations of `robot` uniformly within its joint limits and classifies
/// every pair of links with geometry: adjacent (same rigid body, or bodies joined by one joint), never (not even
/// near in any sample), always (in contact in every sample), else checked. Uses the checker's FCL narrow phase.
/// Deterministic for a given seed. \throws InputError if samples is 0 or padding negative.
SelfCollisionAnalysis analyzeSelfCollision(const RobotModel& robot, const SelfCollisionSampling& sampling);

}  // namespace puma_blocks
