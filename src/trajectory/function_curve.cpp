#include "puma_blocks/trajectory/function_curve.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "puma_blocks/common/input_error.h"

namespace puma_blocks {

FunctionCurve::FunctionCurve(std::function<JointVector(double)> q, const std::string& name,
                             const FunctionSampling& sampling)
    : q_(std::move(q)), name_(name), step_(sampling.step) {
  if (!q_) throw InputError(name_, "q(s)", "no callable given");
  if (sampling.samples < 8) throw InputError(name_, "samples", "expected at least 8");
  if (!(sampling.safety >= 1.0 && std::isfinite(sampling.safety)))
    throw InputError(name_, "safety", "expected a finite number >= 1");
  if (!(step_ > 0.0 && step_ <= 0.01)) throw InputError(name_, "step", "expected a number in (0, 0.01]");

  const int n = sampling.samples;
  std::vector<JointVector> dq(n + 1), ddq(n + 1);
  for (int k = 0; k <= n; ++k) differentiate(static_cast<double>(k) / n, dq[k], ddq[k]);

  const double half = 0.5 / n;  // half an interval
  intervals_.resize(n);
  for (int j = 0; j < n; ++j) {
    DerivativeBounds& b = intervals_[j];
    for (std::size_t i = 0; i < kDof; ++i) {
      // Change of q'' over this interval and its neighbours: (third derivative) x (interval).
      double change = std::abs(ddq[j + 1][i] - ddq[j][i]);
      if (j > 0) change = std::max(change, std::abs(ddq[j][i] - ddq[j - 1][i]));
      if (j + 1 < n) change = std::max(change, std::abs(ddq[j + 2][i] - ddq[j + 1][i]));
      const double second = std::max(std::abs(ddq[j][i]), std::abs(ddq[j + 1][i])) + 0.5 * change;
      const double first = std::max(std::abs(dq[j][i]), std::abs(dq[j + 1][i])) + second * half;
      b.second[i] = sampling.safety * second;
      b.first[i] = sampling.safety * first;
      bounds_.second[i] = std::max(bounds_.second[i], b.second[i]);
      bounds_.first[i] = std::max(bounds_.first[i], b.first[i]);
    }
  }
}

JointVector FunctionCurve::evaluate(double s) const {
  const JointVector q = q_(s);
  for (std::size_t i = 0; i < kDof; ++i)
    if (!std::isfinite(q[i]))
      throw InputError(name_, "q(s)", "not finite at s = " + std::to_string(s) + " (joint " + std::to_string(i + 1) +
                                          ")");
  return q;
}

void FunctionCurve::differentiate(double s, JointVector& dq, JointVector& ddq, const JointVector* at_s) const {
  const double c = std::clamp(s, step_, 1.0 - step_);
  const JointVector lo = evaluate(c - step_), mid = at_s && c == s ? *at_s : evaluate(c), hi = evaluate(c + step_);
  for (std::size_t i = 0; i < kDof; ++i) {
    dq[i] = (hi[i] - lo[i]) / (2.0 * step_);
    ddq[i] = (hi[i] - 2.0 * mid[i] + lo[i]) / (step_ * step_);
  }
}

CurvePoint FunctionCurve::at(double s) const {
  CurvePoint p;
  s = std::clamp(s, 0.0, 1.0);
  p.q = evaluate(s);
  differentiate(s, p.dq, p.ddq, &p.q);
  return p;
}

}  // namespace puma_blocks
