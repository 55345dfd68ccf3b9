#include "puma_blocks/planning/arm_validity_checker.h"

#include "puma_blocks/planning/joint_space.h"

namespace puma_blocks {

namespace {

// The checker deferring on this thread, and the last state it left unchecked.
struct ThreadDeferral {
  const ArmValidityChecker* checker = nullptr;
  const ompl::base::State* state = nullptr;
};
thread_local ThreadDeferral deferral;

}  // namespace

ArmValidityChecker::Deferral::Deferral(const ArmValidityChecker& checker) : previous_(deferral.checker) {
  deferral = ThreadDeferral{&checker, nullptr};
}

ArmValidityChecker::Deferral::~Deferral() { deferral = ThreadDeferral{previous_, nullptr}; }

ArmValidityChecker::Suspension::Suspension() : checker_(deferral.checker) { deferral.checker = nullptr; }

ArmValidityChecker::Suspension::~Suspension() { deferral.checker = checker_; }

const ArmValidityChecker* ArmValidityChecker::takeDeferred(const ompl::base::StateValidityChecker* owner,
                                                           const ompl::base::State* state) {
  if (deferral.state != state || deferral.checker != owner || state == nullptr) return nullptr;
  deferral.state = nullptr;
  return deferral.checker;
}

ArmValidityChecker::ArmValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                       std::shared_ptr<const CollisionChecker> checker)
    : ompl::base::StateValidityChecker(si), checker_(std::move(checker)) {
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
}

bool ArmValidityChecker::isValid(const ompl::base::State* state) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  if (deferral.checker == this) {
    deferral.state = state;
    return true;
  }
  return validNow(state);
}

bool ArmValidityChecker::validNow(const ompl::base::State* state) const {
  return si_->satisfiesBounds(state) && checker_->isValid(toJointVector(state));
}

double ArmValidityChecker::clearance(const ompl::base::State* state) const {
  return checker_->clearance(toJointVector(state));
}

}  // namespace puma_blocks
