#pragma once
// Motion validity with a resolution derived from the arm's geometry, not from a fraction of the space.

#include <array>
#include <atomic>
#include <memory>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/collision/sphere_checker.h"
#include "puma_blocks/common/types.h"
#include "puma_blocks/planning/arm_validity_checker.h"

namespace puma_blocks {

/// \brief Checks a straight joint-space motion at enough intermediate states that no point of the arm (or of a
/// held block) moves more than `max_step` metres between two consecutive checked states.
///
/// A joint step dq moves no point more than sum_j |dq_j| * reach[j] (reach = CollisionChecker::jointReach()), so a
/// motion is split into n = ceil(sum_j |dq_j| reach[j] / max_step) steps, and the motion is valid when all n states
/// (s2 included) are.
///
/// Built with only the reach bounds, every state is checked with the state validity checker, in bisection order
/// (a blocked motion is usually rejected after few checks). Built with the collision checker, the validator
/// uses conservative advancement on the same n states: a few exact checks spread over the motion first (most
/// motions a tree search tries collide, mid-way), then a depth-first bisection of the states still unknown, where
/// at the middle state m of an interval f = CollisionChecker::safeMotionFraction(q_m, s2 - s1) proves the
/// floor(f * n) states on either side of m free (the bound holds both ways), and a state the bound cannot clear
/// is checked exactly. checkMotion(s1, s2, last_valid), which needs the first invalid state, walks from s1
/// instead. Either way the answer is the same as checking all n states (never accepting more), with far fewer
/// checks on long free motions. By OMPL's contract s1 is valid and not checked, except a state the space's
/// ArmValidityChecker left to the motion from it (ArmValidityChecker::Deferral, as RRTConnect's goal tree asks):
/// that one is checked with the motion, in its sphere batch where there is one.
/// Thread safe (counters are atomic).
class ArmMotionValidator : public ompl::base::MotionValidator {
 public:
  /// Checks every state (bisection order). `reach` = CollisionChecker::jointReach() of the scene's checker.
  ArmMotionValidator(const ompl::base::SpaceInformationPtr& si, const std::array<double, kDof>& reach,
                     double max_step);
  /// Conservative advancement with `checker` (the scene's checker, the one the state validity checker wraps:
  /// its jointReach() gives the resolution, its safeMotionFraction() the skips).
  ArmMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const CollisionChecker> checker,
                     double max_step);
  /// With the sphere model (built from `checker`): checkMotion(s1, s2) checks the coarse probes' states in one
  /// sphere search, then clears the intervals between them stretch by stretch, eight at a time: a stretch whose
  /// middle state is free for the model grown over the stretch (SphereChecker::coverBatch) is free; the others
  /// have their middle checked and are halved, down to a few states, checked in sphere windows (conservative
  /// advancement only for motions of more than kMaxCoveredStates states). Every state the spheres call colliding
  /// is confirmed with `checker`, so the answer is again that of checking all n states with `checker`.
  /// checkMotion(s1, s2, last_valid) stays conservative advancement.
  ArmMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const CollisionChecker> checker,
                     std::shared_ptr<const SphereChecker> spheres, double max_step);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

  /// Number of steps the motion a -> b is split into (>= 1).
  unsigned int stepCount(const JointVector& a, const JointVector& b) const;
  double maxStep() const { return max_step_; }
  /// Motions checked through this validator (valid + invalid).
  std::uint64_t motionChecks() const { return checks_.load(std::memory_order_relaxed); }
  /// safeMotionFraction() queries made (conservative advancement only).
  std::uint64_t displacementQueries() const { return displacement_queries_.load(std::memory_order_relaxed); }
  /// Intermediate states proven free by a safe displacement and not checked.
  std::uint64_t skippedStates() const { return skipped_.load(std::memory_order_relaxed); }
  /// States checked by the sphere model in batches (the probes, the stretches' middles and the windows), and
  /// those of them FCL was asked about.
  std::uint64_t rakedStates() const { return raked_.load(std::memory_order_relaxed); }
  std::uint64_t rakedExactChecks() const { return raked_exact_.load(std::memory_order_relaxed); }
  /// The sphere model motions are checked with; null without one.
  const SphereChecker* spheres() const { return spheres_.get(); }

  /// \brief A cheap first look at the polyline through `points` (count >= 2), for searches that try many: its
  /// interior points and the states about a quarter, half and three quarters along each of its motions (states
  /// checkMotion would check), through the sphere model in batches, the exact checker deciding only where the
  /// spheres call one colliding. False only where checking the interior points and the motions would fail (the
  /// spheres never call free what collides); true says nothing about the other states. Always true without a
  /// sphere model. Allocates nothing but a scratch state.
  bool screenPolyline(const JointVector* points, std::size_t count) const;

 private:
  // Walks the n states of s1 -> s2 from s1 with conservative advancement; returns the index (1..n) of the first
  // invalid state, or n + 1 when all are valid. `check_last` false: state n is known valid.
  unsigned int firstInvalid(const ompl::base::State* s1, const ompl::base::State* s2, unsigned int n,
                            bool check_last) const;
  // States i..j (inclusive) of a motion.
  struct Interval {
    unsigned int lo, hi;
  };
  // A state of the space, allocated when first asked for: on the sphere path the stretches and the bisection
  // seldom need one, and allocating and freeing one a motion cost 0.6 % of an across-the-wall RRTConnect plan.
  class ScratchState {
   public:
    explicit ScratchState(const ompl::base::SpaceInformation& si) : si_(si) {}
    ~ScratchState() {
      if (state_) si_.freeState(state_);
    }
    ScratchState(const ScratchState&) = delete;
    ScratchState& operator=(const ScratchState&) = delete;
    ompl::base::State* get() {
      if (!state_) state_ = si_.allocState();
      return state_;
    }

   private:
    const ompl::base::SpaceInformation& si_;
    ompl::base::State* state_ = nullptr;
  };
  // Whether states 1 .. n-1 of s1 -> s2 are all valid: with the sphere model, stretches proven free by the model
  // grown over them (coverStretches); the rest by conservative advancement in bisection order (bisectInterval).
  // With `with_first`, s1 was left unchecked (ArmValidityChecker::Deferral) and took the place of the probe at
  // 0.125 (collidesAtSphereProbes), whose state is then left to the stretches.
  bool intermediateStatesValid(const ompl::base::State* s1, const ompl::base::State* s2, unsigned int n,
                               bool with_first) const;
  // Whether every state of pending[0 .. count) (intervals of the n states of s1 -> s2, a = s1's joints, motion =
  // s2 - s1) is valid: stretches proven free by the sphere model grown over them, the middles of the others
  // checked, down to intervals of kGrownFrom states, which go to bisectInterval. `pending` is its scratch: it
  // needs room for kMaxStretches intervals.
  bool coverStretches(const ompl::base::State* s1, const ompl::base::State* s2, unsigned int n, const JointVector& a,
                      const JointVector& motion, Interval* pending, std::size_t count) const;
  // Whether every state of `start` is valid (a = s1's joints): conservative advancement, bisection order; with
  // the sphere model, the states about a bound that allows next to no skip are checked in one sphere search.
  // `probe` is scratch.
  bool bisectInterval(const ompl::base::State* s1, const ompl::base::State* s2, unsigned int n, const JointVector& a,
                      const JointVector& motion, Interval start, ScratchState& probe) const;
  // Motions of at most this many states are covered by stretches (coverStretches): a round then holds at most
  // kMaxStretches intervals (each of at least kGrownFrom states; 8 at first). kGrownFrom measured on the
  // across-the-wall query (bench_planning, spheres, 200 plans, callgrind), when motions of up to 256 states were
  // still raked: 2, 4, 8, 16, 32, 64, 128 gave 1,740, 1,747, 1,761, 1,807, 1,882, 1,938, 1,944 M instructions
  // (2,347 M with conservative advancement alone). Covering the short motions too, instead of raking them after a
  // coarse pass with the model grown by one step, then took seed-5's solve from 413.7 to 411.9 M and the query to
  // 1,612.6 M (raking up to 16 or 64 states: 413.3 and 414.3 M).
  static constexpr unsigned int kMaxCoveredStates = 4096;
  static constexpr unsigned int kGrownFrom = 4;
  static constexpr std::size_t kMaxStretches = kMaxCoveredStates / kGrownFrom + 8;
  // Intervals reaching fewer states than this from their middle are checked state by state (measured on the
  // across-the-wall query: 1 and 3 were no faster).
  static constexpr unsigned int kBoundFrom = 2;
  // The state at fraction t of s1 -> s2, written into `probe`, checked.
  bool validAt(const ompl::base::State* s1, const ompl::base::State* s2, double t, ompl::base::State* probe) const;
  // True when one of a few exact checks spread over the motion's n states (s2 among them, not s1) finds a
  // collision.
  bool collidesAtCoarseProbes(const ompl::base::State* s1, const ompl::base::State* s2, unsigned int n) const;
  // The coarse probes' states in one sphere batch, those the spheres call colliding confirmed exactly; with
  // `with_first`, s1 in place of the probe at 0.125.
  bool collidesAtSphereProbes(const ompl::base::State* s1, const ompl::base::State* s2, unsigned int n,
                              bool with_first) const;
  // The validity checker that left s1 for this motion to check (ArmValidityChecker::Deferral), or null.
  const ArmValidityChecker* deferredFirst(const ompl::base::State* s1) const;

  std::array<double, kDof> reach_;
  double max_step_;
  std::shared_ptr<const CollisionChecker> checker_;  // null: check every state
  std::shared_ptr<const SphereChecker> spheres_;     // non-null: the sphere model checks first
  mutable std::atomic<std::uint64_t> checks_{0};
  mutable std::atomic<std::uint64_t> displacement_queries_{0};
  mutable std::atomic<std::uint64_t> skipped_{0};
  mutable std::atomic<std::uint64_t> raked_{0};
  mutable std::atomic<std::uint64_t> raked_exact_{0};
};

/// \brief Joint-space states from a to b (both included) at the resolution of `validator`.
void interpolateSegment(const ArmMotionValidator& validator, const JointVector& a, const JointVector& b,
                        std::vector<JointVector>& out, bool include_first);

}  // namespace puma_blocks
