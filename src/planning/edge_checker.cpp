#include "puma_blocks/planning/edge_checker.h"

#include "puma_blocks/planning/joint_space.h"

namespace puma_blocks {

EdgeChecker::EdgeChecker(const ompl::base::SpaceInformation& si)
    : si_(si), a_(si.allocState()), b_(si.allocState()) {}

EdgeChecker::~EdgeChecker() {
  si_.freeState(a_);
  si_.freeState(b_);
}

bool EdgeChecker::valid(const JointVector& from, const JointVector& to) {
  fromJointVector(from, a_);
  fromJointVector(to, b_);
  return si_.checkMotion(a_, b_);
}

}  // namespace puma_blocks
