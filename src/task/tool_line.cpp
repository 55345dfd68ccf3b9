#include "puma_blocks/task/tool_line.h"

#include <cmath>
#include <memory>

#include "puma_blocks/collision/sphere_checker.h"
#include "puma_blocks/common/input_error.h"

namespace puma_blocks {

namespace {

// Configurations on one branch along a short line change smoothly; a larger step means the branch jumped.
constexpr double kMaxJointJump = 0.2;  // rad between two samples 1 cm apart
constexpr int kSamplesPerMetre = 100;

double maxJointDelta(const JointVector& a, const JointVector& b) {
  double m = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) m = std::max(m, std::abs(a[j] - b[j]));
  return m;
}

Pose lerpPose(const Pose& a, const Pose& b, double s) {
  Pose p = a;
  p.translation() = a.translation() + s * (b.translation() - a.translation());
  return p;
}

}  // namespace

std::optional<JointVector> ToolLine::solve(double s) const {
  const Pose tool = lerpPose(from_, to_, s);
  IkSolutions solutions;
  JointVector guess{};
  for (std::size_t j = 0; j < kDof; ++j) guess[j] = q_from_[j] + s * (q_to_[j] - q_from_[j]);
  solveIkFlangeBranch(*model_, tool * model_->toolOffset().inverse(), branch_, solutions, guess);
  std::optional<JointVector> best;
  double best_d = 0.0;
  for (const IkSolution& sol : solutions) {
    const double d = maxJointDelta(sol.q, guess);
    if (!best || d < best_d) {
      best = sol.q;
      best_d = d;
    }
  }
  return best;
}

std::optional<ToolLine> ToolLine::make(const RobotModel& model, const Pose& from, const Pose& to,
                                       const IkBranch& branch, const JointVector& q_from) {
  // Walk the line from q_from, each sample's nearest solution, to find the end configuration on this branch.
  const double length = (to.translation() - from.translation()).norm();
  const int n = std::max(2, static_cast<int>(std::ceil(length * kSamplesPerMetre)));
  ToolLine line(model, from, to, branch, q_from, q_from);
  JointVector previous = q_from;
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    IkSolutions solutions;
    solveIkFlangeBranch(model, lerpPose(from, to, s) * model.toolOffset().inverse(), branch, solutions, previous);
    const IkSolution* best = nullptr;
    for (const IkSolution& sol : solutions)
      if (best == nullptr || maxJointDelta(sol.q, previous) < maxJointDelta(best->q, previous)) best = &sol;
    if (best == nullptr || maxJointDelta(best->q, previous) > kMaxJointJump) return std::nullopt;
    previous = best->q;
  }
  line.q_to_ = previous;
  // The evaluation used later (nearest to the straight joint interpolation) must follow the same branch sheet.
  JointVector before{};
  for (int i = 0; i <= n; ++i) {
    const std::optional<JointVector> q = line.solve(static_cast<double>(i) / n);
    if (!q) return std::nullopt;
    if (i > 0 && maxJointDelta(*q, before) > kMaxJointJump) return std::nullopt;
    before = *q;
  }
  return line;
}

JointVector ToolLine::at(double s) const {
  if (s <= 0.0) return q_from_;
  if (s >= 1.0) return q_to_;
  const std::optional<JointVector> q = solve(s);
  // make() verified the whole line at 1 cm spacing; between samples the branch cannot vanish, but stay total.
  if (q) return *q;
  JointVector lerp{};
  for (std::size_t j = 0; j < kDof; ++j) lerp[j] = q_from_[j] + s * (q_to_[j] - q_from_[j]);
  return lerp;
}

ToolLine ToolLine::reversed() const { return ToolLine(*model_, to_, from_, branch_, q_to_, q_from_); }

int ToolLine::sampleIntervals(const CollisionChecker& checker, double max_step) const {
  double sweep = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) sweep += std::abs(q_to_[j] - q_from_[j]) * checker.jointReach()[j];
  // The joint path is not straight, so sample twice as densely as a straight joint motion would need.
  return std::max(2, static_cast<int>(std::ceil(2.0 * sweep / max_step)));
}

std::vector<JointVector> ToolLine::samples(int n) const {
  std::vector<JointVector> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) out.push_back(at(static_cast<double>(i) / n));
  return out;
}

std::vector<JointVector> ToolLine::sample(const CollisionChecker& checker, double max_step) const {
  return samples(sampleIntervals(checker, max_step));
}

namespace {

// Whether every state of qs is collision-free on `checker`'s scene (ToolLine::valid).
bool statesValid(const CollisionChecker& checker, const std::vector<JointVector>& qs, StateChecker screen) {
  std::unique_ptr<bool[]> free;
  if (screen == StateChecker::Spheres) {
    // Measured on seed-5: the spheres flag none of the 2,534 samples of its 32 lines, which FCL took 12 M
    // instructions to check; building the model for a line's scene costs about 0.1 M.
    try {
      const SphereChecker spheres(checker);
      free.reset(new bool[qs.size()]);
      spheres.isValidBatch(qs.data(), qs.size(), free.get());
    } catch (const InputError&) {  // a scene the sphere model does not take: the checker decides alone
      free.reset();
    }
  }
  for (std::size_t i = 0; i < qs.size(); ++i)
    if (!(free && free[i]) && !checker.isValid(qs[i])) return false;
  return true;
}

}  // namespace

bool ToolLine::valid(const CollisionChecker& checker, double max_step, StateChecker screen) const {
  return statesValid(checker, sample(checker, max_step), screen);
}

bool ToolLine::validThereAndBack(const CollisionChecker& there, const CollisionChecker& back, double max_step,
                                 StateChecker screen) const {
  // The inverse kinematics of the samples costs more than their checks (seed-5: 3,040 solves, 11 M instructions,
  // and the way back asked for the same states again).
  const std::vector<JointVector> qs =
      samples(std::max(sampleIntervals(there, max_step), sampleIntervals(back, max_step)));
  return statesValid(there, qs, screen) && statesValid(back, qs, screen);
}

}  // namespace puma_blocks
