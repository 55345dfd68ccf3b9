#pragma once
// A joint-space curve given by a callable q(s), s in [0, 1] (e.g. inverse kinematics of a straight
// tool line), with derivatives and derivative bounds estimated by finite differences.

#include <functional>
#include <string>
#include <vector>

#include "puma_blocks/trajectory/path_curve.h"

namespace puma_blocks {

/// \brief How a FunctionCurve estimates its derivative bounds.
///
/// s in [0, 1] is split into `samples` equal intervals. The derivatives are central differences with
/// step `step` at the interval ends (centres clamped to [step, 1 - step] so q is never called outside
/// [0, 1]). Inside an interval a derivative can exceed its larger end value by at most (bound of the next
/// derivative) x (half the interval); that padding is added (the third derivative is estimated from the
/// change of the second derivative over the interval and its neighbours) and the result multiplied by
/// `safety` to cover finite-difference error. This is an estimate, not a proof: it holds for a q(s) that
/// is smooth at the sampling scale (no kinks, no branch switches).
struct FunctionSampling {
  int samples = 256;     ///< number of intervals, >= 8
  double safety = 1.05;  ///< >= 1
  double step = 1e-4;    ///< finite-difference step in s, in (0, 0.01]
};

/// \brief q(s) from a callable, s in [0, 1] (length() = 1). Bounds are computed once, on construction,
/// per interval (intervalBounds(), for the timing) and overall (bounds(), their maximum).
/// Immutable; thread safe if the callable is.
class FunctionCurve : public PathCurve {
 public:
  /// \brief Samples q and estimates the bounds. `name` identifies the segment in error messages.
  /// \throws InputError(name, "q(s)", ...) if q is empty or returns a non-finite value, or if the
  /// sampling settings are out of range.
  FunctionCurve(std::function<JointVector(double)> q, const std::string& name,
                const FunctionSampling& sampling = FunctionSampling{});
  double length() const override { return 1.0; }
  /// q(s) exactly; dq, ddq by central differences. \throws InputError on a non-finite value.
  CurvePoint at(double s) const override;
  const DerivativeBounds& bounds() const override { return bounds_; }
  /// Bounds over each of the FunctionSampling::samples equal intervals of s, in order.
  const std::vector<DerivativeBounds>& intervalBounds() const { return intervals_; }

 private:
  JointVector evaluate(double s) const;
  // Central differences about s (moved inside [step, 1 - step]); `at_s`: q(s) if known (saves an evaluation).
  void differentiate(double s, JointVector& dq, JointVector& ddq, const JointVector* at_s = nullptr) const;
  std::function<JointVector(double)> q_;
  std::string name_;
  double step_ = 1e-4;
  DerivativeBounds bounds_{};
  std::vector<DerivativeBounds> intervals_;
};

}  // namespace puma_blocks
