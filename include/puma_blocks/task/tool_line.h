#pragma once
// A straight-line tool motion (approach, lift, lower, retreat): the tool point moves along a line at constant
// orientation, and the joints follow the closed-form inverse kinematics on one branch.

#include <optional>
#include <vector>

#include "puma_blocks/collision/collision_checker.h"
#include "puma_blocks/model/inverse_kinematics.h"
#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/planning/motion_planner.h"

namespace puma_blocks {

/// \brief The tool moving from `from` to `to` (tool poses in the base frame, same orientation) on one IK branch.
class ToolLine {
 public:
  /// Builds the line; nullopt if the IK on `branch` has no solution near the whole line (out of reach, limits,
  /// or a jump between samples: a singularity or a 2pi wrap on the way).
  static std::optional<ToolLine> make(const RobotModel& model, const Pose& from, const Pose& to, const IkBranch& branch,
                                      const JointVector& q_from);

  /// Joint values at fraction s in [0, 1] along the line (the branch's solution nearest the straight joint
  /// interpolation of the end configurations). Deterministic; allocation-free.
  JointVector at(double s) const;
  const JointVector& qFrom() const { return q_from_; }
  const JointVector& qTo() const { return q_to_; }
  const IkBranch& branch() const { return branch_; }
  /// Length of the tool's travel, metres.
  double length() const { return (to_.translation() - from_.translation()).norm(); }
  /// The same line travelled backwards.
  ToolLine reversed() const;

  /// Samples dense enough that no point of the arm moves more than `max_step` between two of them
  /// (start and end included).
  std::vector<JointVector> sample(const CollisionChecker& checker, double max_step) const;
  /// Whether every sample (at `max_step`) is collision-free on `checker`'s scene. With StateChecker::Spheres the
  /// samples go through the sphere model first and the checker is asked only about those it flags: the same
  /// answer (the spheres never call free what collides), in one batch instead of a narrow phase a sample.
  bool valid(const CollisionChecker& checker, double max_step, StateChecker screen = StateChecker::Fcl) const;
  /// Whether the line is valid on `there` and, travelled backwards (reversed()), on `back`: a top-down grasp's way
  /// in and out. The line is sampled once, as densely as the denser of the two scenes' samplings (a held block
  /// reaches farther), and those samples are checked on both.
  bool validThereAndBack(const CollisionChecker& there, const CollisionChecker& back, double max_step,
                         StateChecker screen = StateChecker::Fcl) const;

 private:
  ToolLine(const RobotModel& model, const Pose& from, const Pose& to, const IkBranch& branch, const JointVector& q_from,
           const JointVector& q_to)
      : model_(&model), from_(from), to_(to), branch_(branch), q_from_(q_from), q_to_(q_to) {}
  std::optional<JointVector> solve(double s) const;
  // How many intervals sample() cuts the line into on `checker`'s scene, and the samples for n of them.
  int sampleIntervals(const CollisionChecker& checker, double max_step) const;
  std::vector<JointVector> samples(int n) const;

  const RobotModel* model_;
  Pose from_, to_;
  IkBranch branch_;
  JointVector q_from_, q_to_;
};

}  // namespace puma_blocks
