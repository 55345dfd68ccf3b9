#pragma once
// A task's motions re-checked run by run as the timing finishes their runs (SpanTimings::prepare), each run sampled
// on its own: the task can so re-check its motions while it plans the next ones (BackgroundTiming), and repair the
// blends of each run there too; the final re-check passes over a motion checked here unless the blend repair that
// follows changes its run.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/task/motion_measures.h"
#include "puma_blocks/task/trajectory_recheck.h"
#include "puma_blocks/trajectory/time_parameterization.h"

namespace puma_blocks {

/// \brief Re-checks (recheckTrajectory) each motion that lies in one blended run, on that run alone from t = 0, and
/// measures it there (measureOnRun) where it is given what to measure with.
///
/// A run taken later by timeParameterize() is the same path shifted in time, so a check of it here checks the
/// motion in the whole trajectory; its samples differ (the whole trajectory's fall at multiples of dt from its
/// start), and the check is of the continuous path between them either way. A motion whose segments are not all
/// in one kept run (a stop inside it, a function segment) is left to the caller. What it finds depends only on the
/// motions added and the runs timed, never on when check() is called. Not thread safe.
class RunRecheck {
 public:
  /// `dt`: the sample period the task's timing uses.
  RunRecheck(const RecheckOptions& options, double dt);

  /// The next motion: its number of segments (they follow the previous motion's), the scene it is checked on (null:
  /// not checked) and what it is measured with (none: not measured).
  void add(std::size_t segments, std::shared_ptr<const CollisionChecker> checker,
           std::optional<MeasureSpec> measure = std::nullopt);
  /// Checks each motion added and not yet considered whose segments all lie before `timed_until` (as
  /// SpanTimings::prepare returned it), in the runs `timings` keeps.
  void check(const SpanTimings& timings, std::size_t timed_until);

  /// \brief Blend repair ahead, on the runs as they are timed: what timeWithBlendRepair() would do to a run, done
  /// to it alone. The segments the runs were timed from (indexed as the motions'), the limits and options they
  /// were timed with, and the corners rounded less so far.
  struct Repair {
    std::vector<PathSegment>& segments;
    const KinematicLimits& limits;
    const TimingOptions& options;
    int reduced = 0;
  };
  /// check(), and where a motion collides on a blend arc of its run, that corner of `repair.segments` is rounded
  /// less (roundLess, each corner once a round), the run timed again in `timings` and its motions checked and
  /// measured again, until none collides on an arc (or after as many rounds as timeWithBlendRepair() allows). The
  /// results are those of the last round, with the checks and bounds of every round counted.
  void check(SpanTimings& timings, std::size_t timed_until, Repair& repair);
  /// Per motion, in the order added: what its check found, or nothing (not in one run, or not reached yet).
  const std::vector<std::optional<RecheckResult>>& results() const { return results_; }
  /// Per motion, in the order added: its measures on its run, or nothing (not in one run, not measured, or not
  /// reached yet).
  const std::vector<std::optional<MotionMeasures>>& measures() const { return measures_; }

 private:
  struct Motion {
    std::size_t first = 0, end = 0;  // its segments [first, end)
    std::shared_ptr<const CollisionChecker> checker;
    std::optional<MeasureSpec> measure;
  };

  // Motions [begin, end) lie in the run kept at segment `run`: checked and measured there.
  void checkRun(const SpanTimings& timings, std::size_t run, std::size_t begin, std::size_t end);
  // The end of the motions from `begin` on that lie in the run kept at `run` (those with nothing to do included).
  std::size_t runMotionsEnd(const SpanTimings& timings, std::size_t run, std::size_t begin, std::size_t timed_until) const;
  // Rounds less the corners whose arcs motions [begin, end) collide on; whether it rounded one.
  bool roundCollidingCorners(std::size_t begin, std::size_t end, Repair& repair);
  void checkUpTo(SpanTimings* timings, const SpanTimings& read, std::size_t timed_until, Repair* repair);

  RecheckOptions options_;
  double dt_;
  std::vector<Motion> motions_;
  std::vector<std::optional<RecheckResult>> results_;
  std::vector<std::optional<MotionMeasures>> measures_;
  std::size_t segments_ = 0;  // segments added
  std::size_t next_ = 0;      // the first motion not yet considered
  // The run last sampled: consecutive motions share it.
  std::optional<std::size_t> run_first_;
  Trajectory run_;
};

}  // namespace puma_blocks
