#pragma once
// Straight joint-space motions checked by an OMPL SpaceInformation's motion validator, from joint vectors: the
// path-shortening code checks many edges and keeps two scratch states for them instead of allocating per edge.

#include <ompl/base/SpaceInformation.h>

#include "puma_blocks/common/types.h"

namespace puma_blocks {

/// \brief Checks straight motions between joint vectors with si's motion validator (si.checkMotion). Not copyable;
/// one per thread.
class EdgeChecker {
 public:
  explicit EdgeChecker(const ompl::base::SpaceInformation& si);
  ~EdgeChecker();
  EdgeChecker(const EdgeChecker&) = delete;
  EdgeChecker& operator=(const EdgeChecker&) = delete;

  /// Whether the straight motion from `from` to `to` is valid.
  bool valid(const JointVector& from, const JointVector& to);

 private:
  const ompl::base::SpaceInformation& si_;
  ompl::base::State* a_;
  ompl::base::State* b_;
};

}  // namespace puma_blocks
