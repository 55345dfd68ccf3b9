#include "puma_blocks/planning/arm_motion_validator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>

#include "puma_blocks/planning/joint_space.h"

namespace ob = ompl::base;

namespace puma_blocks {

namespace {

// Where the coarse probes go, as fractions of the motion: in the order they are checked, and sorted (the
// intervals between them). 1.0 is s2 itself. A tree planner's motion starts at a tree state and reaches into
// unexplored space, so its collisions lie towards s2: on the across-the-wall query, 0.75 was the probe that
// found most of them, 0.875 the third. Checking there first, and s2 among the probes rather than before them
// (most motions RRTConnect tries collide, and most of those at a probe), cut the exact checks of its runs by
// an eighth for the same paths; RRT's rose a little, its s2 colliding more often (benchmarks/README.md).
constexpr double kProbes[] = {0.75, 0.5, 0.875, 1.0, 0.25, 0.625, 0.375, 0.125};
constexpr double kProbeOrder[] = {0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875};
// The probe whose lane a state left unchecked by the validity checker takes (ArmValidityChecker::Deferral): the
// one nearest s1, whose neighbourhood s1's own check says most about.
constexpr double kFirstStateProbe = 0.125;
// Conservative advancement with the sphere model: where a bound allows fewer than kSmallSkip states either side,
// the kWindow states about it go to the spheres at once (bisectInterval). Measured on the across-the-wall
// query (bench_planning's BM_AcrossWallRRTConnectSpheres under callgrind, 200 plans): 2,499.5 M instructions
// without; windows of 8 and 16 where no state is skipped 2,377.1 and 2,360.4 M; of 16 where at most one is (2)
// 2,347.1 M, and at most two (3) 2,383.1 M; raking every interval of at most 16 states without a bound 2,416.3 M.
constexpr std::size_t kWindow = 16;
constexpr unsigned int kSmallSkip = 2;

// State t of the motion from a along `motion` (b - a), to the bit as RealVectorStateSpace::interpolate makes it
// (from + (to - from) * t), without an OMPL state and a virtual call for each.
JointVector along(const JointVector& a, const JointVector& motion, double t) {
  JointVector q{};
  for (std::size_t j = 0; j < kDof; ++j) q[j] = a[j] + motion[j] * t;
  return q;
}

// std::lround(f * n) for a fraction f that is a multiple of 1/8 (the probes'): f * n and the half added are exact,
// so truncating rounds as lround does, without its libm call.
unsigned int roundedStep(double f, unsigned int n) { return static_cast<unsigned int>(f * n + 0.5); }

JointVector motionOf(const JointVector& a, const JointVector& b) {
  JointVector m{};
  for (std::size_t j = 0; j < kDof; ++j) m[j] = b[j] - a[j];
  return m;
}

// Whether some qs[i] (count <= kMaxSearch) collides as `exactCollides` judges it, asking it only about states the
// spheres call colliding and not certainly so (an inner sphere deep in a world object). The spheres stop at the
// first they find (SphereChecker::findCollision): most batches these searches send collide, and one confirmed
// state settles them. Where the spheres found only false alarms, the rest of that batch gets its full sphere
// answers and the search goes on after it. The answer is the one a full sphere batch and exact checks of all it
// flags would give; `exact` counts the exact checks.
constexpr std::size_t kMaxSearch = 16;
template <class ExactCollides>
bool exactCollisionAmong(const SphereChecker& spheres, const JointVector* qs, std::size_t count,
                         const ExactCollides& exactCollides, std::uint64_t& exact) {
  std::array<bool, kMaxSearch> flagged{}, certain{}, free{};
  const std::size_t lanes = spheres.lanes();
  std::size_t begin = 0;
  while (begin < count) {
    const std::size_t b =
        begin + spheres.findCollision(qs + begin, count - begin, flagged.data() + begin, certain.data() + begin);
    if (b == count) return false;
    const std::size_t e = std::min(b + lanes, count);
    for (std::size_t k = b; k < e; ++k)
      if (certain[k]) return true;
    for (std::size_t k = b; k < e; ++k) {
      if (!flagged[k]) continue;
      ++exact;
      if (exactCollides(qs[k])) return true;
    }
    spheres.isValidBatch(qs + b, e - b, free.data() + b);
    for (std::size_t k = b; k < e; ++k) {
      if (free[k] || flagged[k]) continue;
      ++exact;
      if (exactCollides(qs[k])) return true;
    }
    begin = e;
  }
  return false;
}

}  // namespace

ArmMotionValidator::ArmMotionValidator(const ob::SpaceInformationPtr& si, const std::array<double, kDof>& reach,
                                       double max_step)
    : ob::MotionValidator(si), reach_(reach), max_step_(max_step) {}

ArmMotionValidator::ArmMotionValidator(const ob::SpaceInformationPtr& si,
                                       std::shared_ptr<const CollisionChecker> checker, double max_step)
    : ob::MotionValidator(si), reach_(checker->jointReach()), max_step_(max_step), checker_(std::move(checker)) {}

ArmMotionValidator::ArmMotionValidator(const ob::SpaceInformationPtr& si,
                                       std::shared_ptr<const CollisionChecker> checker,
                                       std::shared_ptr<const SphereChecker> spheres, double max_step)
    : ArmMotionValidator(si, std::move(checker), max_step) {
  spheres_ = std::move(spheres);
}

bool ArmMotionValidator::collidesAtSphereProbes(const ob::State* s1, const ob::State* s2, unsigned int n,
                                                bool with_first) const {
  constexpr std::size_t kCount = sizeof(kProbes) / sizeof(kProbes[0]);
  static_assert(kCount <= kMaxSearch);
  std::array<JointVector, kCount> qs;
  std::size_t filled = 0;
  const JointVector a = toJointVector(s1), motion = motionOf(a, toJointVector(s2));
  unsigned int previous[kCount] = {};
  for (double t : kProbes) {
    if (with_first && t == kFirstStateProbe) t = 0.0;
    const unsigned int i = t == 1.0 ? n : roundedStep(t, n);
    if ((i == 0 && t != 0.0) || (i >= n && t != 1.0) ||
        std::find(previous, previous + filled, i) != previous + filled)
      continue;
    previous[filled] = i;
    qs[filled++] = along(a, motion, static_cast<double>(i) / n);
  }
  std::uint64_t exact = 0;
  const bool hit = exactCollisionAmong(
      *spheres_, qs.data(), filled, [this](const JointVector& q) { return !checker_->isValid(q); }, exact);
  raked_.fetch_add(filled, std::memory_order_relaxed);
  raked_exact_.fetch_add(exact, std::memory_order_relaxed);
  return hit;
}

unsigned int ArmMotionValidator::firstInvalid(const ob::State* s1, const ob::State* s2, unsigned int n,
                                              bool check_last) const {
  const JointVector a = toJointVector(s1), b = toJointVector(s2);
  const JointVector motion = motionOf(a, b);
  ob::State* probe = si_->allocState();
  // State i is known free (i = 0: s1, valid by OMPL's contract; it is not trusted: a colliding state has no
  // safe displacement). Near obstacles the bound rarely allows a skip, so after a query that allows none the
  // next one waits for `wait` exact checks, doubling while they keep failing.
  unsigned int i = 0, wait = 0, backoff = 1;
  unsigned int result = n + 1;
  while (i < n) {
    if (wait == 0) {
      JointVector q{};
      const double t = static_cast<double>(i) / n;
      for (std::size_t j = 0; j < kDof; ++j) q[j] = a[j] + t * (b[j] - a[j]);
      displacement_queries_.fetch_add(1, std::memory_order_relaxed);
      // States i+1 .. i+k lie within a fraction k / n <= f of the motion from state i: provably free. No more
      // than the rest of the motion is asked for (the bound is sharper for shorter motions).
      const double f = checker_->safeMotionFraction(q, motion, static_cast<double>(n - i) / n);
      const double k = std::floor(std::min(f * n, static_cast<double>(n)));
      if (k >= 1.0) {
        // The last state is checked exactly when asked for: it may lie outside the joint bounds.
        const unsigned int end = check_last ? n - 1 : n;
        const unsigned int last = k >= static_cast<double>(end - i) ? end : i + static_cast<unsigned int>(k);
        if (last <= i) {
          wait = 1;
          continue;
        }
        skipped_.fetch_add(last - i - (last == n ? 1 : 0), std::memory_order_relaxed);
        i = last;
        backoff = 1;
        continue;
      }
      wait = backoff;
      backoff = std::min(backoff * 2, 8u);
    }
    ++i;
    --wait;
    if (i == n && !check_last) break;
    if (!validAt(s1, s2, static_cast<double>(i) / n, probe)) {
      result = i;
      break;
    }
  }
  si_->freeState(probe);
  return result;
}

bool ArmMotionValidator::intermediateStatesValid(const ob::State* s1, const ob::State* s2, unsigned int n,
                                                 bool with_first) const {
  const JointVector a = toJointVector(s1), b = toJointVector(s2);
  const JointVector motion = motionOf(a, b);
  // The coarse probes' states are known valid: the unknown states are the (at most 8) intervals between them.
  std::array<Interval, kMaxStretches> pending;
  std::size_t count = 0;
  unsigned int lo = 1;
  for (const double t : kProbeOrder) {
    if (with_first && t == kFirstStateProbe) continue;
    const unsigned int i = roundedStep(t, n);
    if (i < lo || i >= n) continue;
    if (i > lo) pending[count++] = Interval{lo, i - 1};
    lo = i + 1;
  }
  if (lo <= n - 1) pending[count++] = Interval{lo, n - 1};
  if (spheres_ && n <= kMaxCoveredStates) return coverStretches(s1, s2, n, a, motion, pending.data(), count);
  ScratchState probe(*si_);
  bool valid = true;
  for (std::size_t k = 0; valid && k < count; ++k) valid = bisectInterval(s1, s2, n, a, motion, pending[k], probe);
  return valid;
}

bool ArmMotionValidator::coverStretches(const ob::State* s1, const ob::State* s2, unsigned int n,
                                        const JointVector& a, const JointVector& motion, Interval* pending,
                                        std::size_t count) const {
  // Rounds over the pending intervals, eight at a time: each one's middle state with the sphere model grown over
  // the interval (SphereChecker::coverBatch, for the largest reach of the eight); an interval it calls free is
  // done. The others have their middle checked (the spheres, FCL deciding what they flag) and their halves go to
  // the next round or, below kGrownFrom states, to the bisection.
  constexpr std::size_t kBatch = 8;
  std::array<Interval, kMaxStretches> next;
  ScratchState probe(*si_);
  const auto exactCollides = [this](const JointVector& q) { return !checker_->isValid(q); };
  std::uint64_t exact = 0, checked = 0, skipped = 0;
  bool valid = true;
  while (valid && count > 0) {
    std::size_t nexts = 0;
    for (std::size_t begin = 0; valid && begin < count; begin += kBatch) {
      const std::size_t batch = std::min(kBatch, count - begin);
      std::array<JointVector, kBatch> middle, failed;
      std::array<unsigned int, kBatch> at{};
      unsigned int reach = 0;
      for (std::size_t l = 0; l < batch; ++l) {
        const Interval& v = pending[begin + l];
        at[l] = v.lo + (v.hi - v.lo) / 2;
        reach = std::max({reach, at[l] - v.lo, v.hi - at[l]});
        middle[l] = along(a, motion, static_cast<double>(at[l]) / n);
      }
      bool free[kBatch];
      spheres_->coverBatch(middle.data(), batch, motion, static_cast<double>(reach) / n, free);
      std::size_t fails = 0;
      for (std::size_t l = 0; l < batch; ++l) {
        if (free[l]) skipped += pending[begin + l].hi - pending[begin + l].lo + 1;
        else failed[fails++] = middle[l];
      }
      checked += fails;
      valid = fails == 0 || !exactCollisionAmong(*spheres_, failed.data(), fails, exactCollides, exact);
      for (std::size_t l = 0; valid && l < batch; ++l) {
        if (free[l]) continue;
        const Interval& v = pending[begin + l];
        for (const Interval h : {Interval{v.lo, at[l] - 1}, Interval{at[l] + 1, v.hi}}) {
          if (h.lo > h.hi) continue;
          if (h.hi - h.lo + 1 >= kGrownFrom) next[nexts++] = h;
          else if (!(valid = bisectInterval(s1, s2, n, a, motion, h, probe))) break;
        }
      }
    }
    std::copy(next.begin(), next.begin() + static_cast<std::ptrdiff_t>(nexts), pending);
    count = nexts;
  }
  raked_.fetch_add(checked, std::memory_order_relaxed);
  raked_exact_.fetch_add(exact, std::memory_order_relaxed);
  skipped_.fetch_add(skipped, std::memory_order_relaxed);
  return valid;
}

bool ArmMotionValidator::bisectInterval(const ob::State* s1, const ob::State* s2, unsigned int n,
                                        const JointVector& a, const JointVector& motion, Interval start,
                                        ScratchState& probe) const {
  // Depth-first bisection. A bound at the middle state m of an interval holds on both sides of m (it depends on
  // |dq| only), so one query can clear the whole interval; `enough` tells the checker how much would, which lets
  // it skip the pairs that cannot matter. Each split adds at most one entry per level: 1 + log2(n) + 1 < 48.
  std::array<Interval, 48> stack;
  std::size_t top = 0;
  stack[top++] = start;
  std::array<JointVector, kWindow> window;
  std::uint64_t exact = 0, raked = 0;
  const auto exactCollides = [this](const JointVector& q) { return !checker_->isValid(q); };
  bool valid = true;
  while (valid && top > 0) {
    const Interval v = stack[--top];
    const unsigned int m = v.lo + (v.hi - v.lo) / 2;
    const unsigned int reach = std::max(m - v.lo, v.hi - m);
    unsigned int k = 0;
    if (reach >= kBoundFrom) {
      JointVector q{};
      const double t = static_cast<double>(m) / n;
      for (std::size_t j = 0; j < kDof; ++j) q[j] = a[j] + t * motion[j];
      displacement_queries_.fetch_add(1, std::memory_order_relaxed);
      const double f = checker_->safeMotionFraction(q, motion, static_cast<double>(reach) / n);
      k = static_cast<unsigned int>(std::min(std::floor(f * n), static_cast<double>(reach)));
    }
    if (k < kSmallSkip && spheres_) {
      // Next to no skip: the states about m are near the world, where a bound (a few thousand instructions)
      // buys a state or two and the spheres check eight for about as much. The window about m goes to them, FCL
      // deciding only what they flag; what is left of the interval goes back on the stack.
      const unsigned int first = m - std::min(m - v.lo, static_cast<unsigned int>(kWindow / 2 - 1));
      const unsigned int last = std::min(v.hi, first + static_cast<unsigned int>(kWindow) - 1);
      std::size_t count = 0;
      for (unsigned int i = first; i <= last; ++i) window[count++] = along(a, motion, static_cast<double>(i) / n);
      raked += count;
      valid = !exactCollisionAmong(*spheres_, window.data(), count, exactCollides, exact);
      if (first > v.lo) stack[top++] = Interval{v.lo, first - 1};
      if (last < v.hi) stack[top++] = Interval{last + 1, v.hi};
      continue;
    }
    if (k == 0) {
      valid = validAt(s1, s2, static_cast<double>(m) / n, probe.get());
    } else {
      const unsigned int left = std::min(k, m - v.lo), right = std::min(k, v.hi - m);
      skipped_.fetch_add(left + right + 1, std::memory_order_relaxed);
    }
    if (m - v.lo > k) stack[top++] = Interval{v.lo, m - k - 1};
    if (v.hi - m > k) stack[top++] = Interval{m + k + 1, v.hi};
  }
  raked_.fetch_add(raked, std::memory_order_relaxed);
  raked_exact_.fetch_add(exact, std::memory_order_relaxed);
  return valid;
}

bool ArmMotionValidator::validAt(const ob::State* s1, const ob::State* s2, double t, ob::State* probe) const {
  si_->getStateSpace()->interpolate(s1, s2, t, probe);
  return si_->isValid(probe);
}

bool ArmMotionValidator::collidesAtCoarseProbes(const ob::State* s1, const ob::State* s2, unsigned int n) const {
  // Most motions a tree search tries collide: a few exact checks spread over the motion, s2 among them,
  // reject those for a fraction of the cost of advancing to the collision from s1.
  ob::State* probe = si_->allocState();
  bool hit = false;
  for (const double t : kProbes) {
    if (t == 1.0) {
      if (!si_->isValid(s2)) {
        hit = true;
        break;
      }
      continue;
    }
    const unsigned int i = static_cast<unsigned int>(std::lround(t * n));
    if (i == 0 || i >= n) continue;
    if (!validAt(s1, s2, static_cast<double>(i) / n, probe)) {
      hit = true;
      break;
    }
  }
  si_->freeState(probe);
  return hit;
}

bool ArmMotionValidator::screenPolyline(const JointVector* points, std::size_t count) const {
  if (!spheres_ || count < 2) return true;
  const ArmValidityChecker::Suspension checked;  // its states are checked through si_
  constexpr std::size_t kBatch = kMaxSearch;
  std::array<JointVector, kBatch> probes;
  std::size_t filled = 0;
  ScratchState scratch(*si_);
  const auto exactCollides = [&](const JointVector& q) {
    fromJointVector(q, scratch.get());
    return !si_->isValid(scratch.get());
  };
  std::uint64_t exact = 0;
  bool ok = true;
  const auto flush = [&]() {
    ok = ok && !exactCollisionAmong(*spheres_, probes.data(), filled, exactCollides, exact);
    filled = 0;
  };
  const auto add = [&](const JointVector& q) {
    probes[filled++] = q;
    if (filled == kBatch) flush();
  };
  for (std::size_t e = 1; ok && e < count; ++e) {
    const JointVector& x = points[e - 1];
    const JointVector& y = points[e];
    if (e + 1 < count) add(y);
    // States i / n of the motion, as checkMotion interpolates them (RealVectorStateSpace::interpolate).
    const unsigned int n = stepCount(x, y);
    for (const double f : {0.5, 0.25, 0.75}) {
      const unsigned int i = roundedStep(f, n);
      if (i == 0 || i >= n) continue;
      add(along(x, motionOf(x, y), static_cast<double>(i) / n));
    }
  }
  if (ok && filled > 0) flush();
  return ok;
}

unsigned int ArmMotionValidator::stepCount(const JointVector& a, const JointVector& b) const {
  double sweep = 0.0;
  for (std::size_t j = 0; j < kDof; ++j) sweep += std::abs(b[j] - a[j]) * reach_[j];
  const double n = std::ceil(sweep / max_step_);
  return n < 1.0 ? 1u : static_cast<unsigned int>(n);
}

const ArmValidityChecker* ArmMotionValidator::deferredFirst(const ob::State* s1) const {
  return ArmValidityChecker::takeDeferred(si_->getStateValidityChecker().get(), s1);
}

bool ArmMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  const JointVector a = toJointVector(s1), b = toJointVector(s2);
  const unsigned int n = stepCount(a, b);
  const ArmValidityChecker* first = deferredFirst(s1);
  const ArmValidityChecker::Suspension checked;  // the states of the motion are checked through si_ below
  if (spheres_ && n >= 2)
    return si_->satisfiesBounds(s2) && (first == nullptr || si_->satisfiesBounds(s1)) &&
           !collidesAtSphereProbes(s1, s2, n, first != nullptr) && intermediateStatesValid(s1, s2, n, first != nullptr);
  if (first != nullptr && !first->validNow(s1)) return false;
  // s2 is checked among the coarse probes (see kProbes).
  if (checker_ && n >= 2) return !collidesAtCoarseProbes(s1, s2, n) && intermediateStatesValid(s1, s2, n, false);
  if (!si_->isValid(s2)) return false;
  if (n < 2) return true;
  // Bisection order: check the midpoint of the largest unchecked interval first.
  ob::State* probe = si_->allocState();
  std::queue<std::pair<unsigned int, unsigned int>> intervals;
  intervals.emplace(1u, n - 1);
  bool valid = true;
  while (valid && !intervals.empty()) {
    const auto [lo, hi] = intervals.front();
    intervals.pop();
    const unsigned int mid = lo + (hi - lo) / 2;
    valid = validAt(s1, s2, static_cast<double>(mid) / n, probe);
    if (mid > lo) intervals.emplace(lo, mid - 1);
    if (mid < hi) intervals.emplace(mid + 1, hi);
  }
  si_->freeState(probe);
  return valid;
}

bool ArmMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                     std::pair<ob::State*, double>& last_valid) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  const ArmValidityChecker* first = deferredFirst(s1);
  const ArmValidityChecker::Suspension checked;  // the states of the motion are checked through si_ below
  if (first != nullptr && !first->validNow(s1)) {
    last_valid.second = 0.0;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
    return false;
  }
  // Sequential order: the caller wants the last valid state before the first collision.
  const JointVector a = toJointVector(s1), b = toJointVector(s2);
  const unsigned int n = stepCount(a, b);
  unsigned int i = 1;
  if (checker_) {
    i = firstInvalid(s1, s2, n, true);
  } else {
    ob::State* probe = si_->allocState();
    for (; i <= n; ++i) {
      if (!validAt(s1, s2, static_cast<double>(i) / n, probe)) break;
    }
    si_->freeState(probe);
  }
  const bool valid = i > n;
  if (!valid) {
    last_valid.second = static_cast<double>(i - 1) / n;
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
  }
  return valid;
}

void interpolateSegment(const ArmMotionValidator& validator, const JointVector& a, const JointVector& b,
                        std::vector<JointVector>& out, bool include_first) {
  const unsigned int n = validator.stepCount(a, b);
  for (unsigned int i = include_first ? 0 : 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    JointVector q{};
    for (std::size_t j = 0; j < kDof; ++j) q[j] = a[j] + t * (b[j] - a[j]);
    out.push_back(q);
  }
}

}  // namespace puma_blocks
