#pragma once
// OMPL state validity over the FCL collision checker.

#include <atomic>
#include <memory>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "puma_blocks/collision/collision_checker.h"

namespace puma_blocks {

/// \brief A state is valid when it lies inside the joint bounds and the arm (with any held block) is free of
/// self and world collisions.
///
/// Thread safe: isValid() may be called from several planner threads at once; the checker it wraps is immutable
/// and keeps its scratch data on the stack. No allocation per call.
class ArmValidityChecker : public ompl::base::StateValidityChecker {
 public:
  ArmValidityChecker(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const CollisionChecker> checker);

  /// \brief While alive, on the thread that made it, isValid() answers true without checking and leaves the state
  /// to the motion validator, which checks it among the states of the motion it is asked about next from that
  /// state (takeDeferred). OMPL's RRTConnect checks each new state of its goal tree only to check the motion from
  /// it next (`isValid(s) && checkMotion(s, tree state)`); there the state costs a lane of the motion's sphere
  /// batch instead of an FCL check, and the answer of the two together is the same. Only for a planner whose
  /// every isValid() call is either of that kind or about a state known valid (FlatRRTConnect's start and goal,
  /// checked before it makes one).
  class Deferral {
   public:
    explicit Deferral(const ArmValidityChecker& checker);
    ~Deferral();
    Deferral(const Deferral&) = delete;
    Deferral& operator=(const Deferral&) = delete;

   private:
    const ArmValidityChecker* previous_;
  };
  /// \brief While alive, isValid() checks every state on this thread, under a Deferral too: the motion validator
  /// holds one while it checks a motion, whose states it may check through the space's validity checker.
  class Suspension {
   public:
    Suspension();
    ~Suspension();
    Suspension(const Suspension&) = delete;
    Suspension& operator=(const Suspension&) = delete;

   private:
    const ArmValidityChecker* checker_;
  };
  /// The checker of `owner` (a space's validity checker) when it left `state` unchecked on this thread (see
  /// Deferral), which is then no longer left; else null.
  static const ArmValidityChecker* takeDeferred(const ompl::base::StateValidityChecker* owner,
                                                const ompl::base::State* state);

  bool isValid(const ompl::base::State* state) const override;
  /// isValid() as it answers without a Deferral: the state checked now, and not counted.
  bool validNow(const ompl::base::State* state) const;
  /// Distance (m) to the nearest world object; 0 in collision (see CollisionChecker::clearance).
  double clearance(const ompl::base::State* state) const override;

  const CollisionChecker& collisionChecker() const { return *checker_; }
  /// Number of isValid() calls through this object.
  std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<const CollisionChecker> checker_;
  mutable std::atomic<std::uint64_t> checks_{0};
};

}  // namespace puma_blocks
