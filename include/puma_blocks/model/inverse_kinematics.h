#pragma once
// Closed-form inverse kinematics of the Puma 560 (Paul and Zhang, IJRR 5(2), 1986): up to eight
// branches, each joint angle also taken at every 2*pi-equivalent value inside its limits.
// Allocation-free: solutions go into a fixed-capacity container.

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "puma_blocks/common/types.h"
#include "puma_blocks/model/robot_model.h"

namespace puma_blocks {

/// \brief Which of the eight closed-form branches a solution belongs to (Corke's ikine560 conventions).
///
/// With x the wrist centre's coordinate along link 1's x axis (x = a2 c2 + a3 c23 - d4 s23):
/// right shoulder <=> x > 0; elbow up <=> the elbow lies above the shoulder-wrist line (for the right
/// shoulder: q2 = atan2(z, x) + psi); no flip <=> q4 = atan2(R36(1,2), R36(0,2)), i.e. sin q5 <= 0 with
/// this DH table (the flipped wrist is q4 + pi, -q5, q6 + pi).
struct IkBranch {
  bool right_shoulder = false;  ///< false: left shoulder (Corke's "l"), true: right ("r")
  bool elbow_down = false;      ///< false: elbow up ("u"), true: elbow down ("d")
  bool wrist_flip = false;      ///< false: no flip ("n"), true: flipped ("f")
  /// e.g. "left-up-noflip", "right-down-flip".
  std::string name() const;
  /// 0..7, bit 0 = shoulder, bit 1 = elbow, bit 2 = wrist.
  int index() const { return (right_shoulder ? 1 : 0) | (elbow_down ? 2 : 0) | (wrist_flip ? 4 : 0); }
};

/// \brief The arm of IkBranch::index() & 3 (the shoulder and the elbow, the wrist left out): "left-up",
/// "right-up", "left-down" or "right-down"; "" outside 0..3.
std::string armName(int arm);

/// \brief One solution: the branch and the joint vector (inside the joint limits).
struct IkSolution {
  IkBranch branch;
  JointVector q{};
};

/// \brief Fixed-capacity list of solutions (8 branches x 2pi-equivalents of joint 6 fit with room to spare;
/// with limits spanning several turns on many joints the list is cut at kCapacity).
class IkSolutions {
 public:
  static constexpr std::size_t kCapacity = 64;
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const IkSolution& operator[](std::size_t i) const { return items_[i]; }
  const IkSolution* begin() const { return items_.data(); }
  const IkSolution* end() const { return items_.data() + size_; }
  void clear() { size_ = 0; }
  /// Appends; returns false (and drops it) when full.
  bool push(const IkSolution& s) {
    if (size_ == kCapacity) return false;
    items_[size_++] = s;
    return true;
  }

 private:
  std::array<IkSolution, kCapacity> items_{};
  std::size_t size_ = 0;
};

/// \brief Every solution for a flange pose (base frame, metres), inside the joint limits.
///
/// Each solution reproduces the pose to 1e-9 m and 1e-9 rad (checked with flangePose). An unreachable
/// pose (or a non-finite one) gives no solution, not an exception. At the wrist singularity (|sin q5| <
/// 1e-10) only q4 + q6 is determined: q4 is taken from `reference` (clamped into joint 4's limits) when
/// given, else 0, and q5 = 0; both wrist labels then carry the same configuration. At the workspace
/// boundaries (stretched elbow, wrist on the shoulder-offset circle) two branches may also coincide.
/// Solutions are ordered by branch index, then by joint values (lexicographic). Allocation-free; thread
/// safe for distinct `out`. \throws InputError if the model's DH table lacks the Puma 560 structure
/// (alpha = (pi/2, 0, -pi/2, pi/2, -pi/2, 0), a1 = d2 = a4 = d5 = a5 = a6 = 0; d1 and d6 may be non-zero).
void solveIkFlange(const RobotModel& model, const Pose& flange, IkSolutions& out,
                   const std::optional<JointVector>& reference = std::nullopt);

/// \brief As solveIkFlange, for a pose of the `tool` frame (through the model's fixed tool offset).
void solveIkTool(const RobotModel& model, const Pose& tool, IkSolutions& out,
                 const std::optional<JointVector>& reference = std::nullopt);

/// \brief Solutions on one branch only (the others are not computed); used to follow straight lines.
void solveIkFlangeBranch(const RobotModel& model, const Pose& flange, const IkBranch& branch, IkSolutions& out,
                         const std::optional<JointVector>& reference = std::nullopt);

}  // namespace puma_blocks
