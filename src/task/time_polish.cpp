#include "puma_blocks/task/time_polish.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "puma_blocks/common/input_error.h"
#include "puma_blocks/planning/edge_checker.h"

namespace ob = ompl::base;

namespace puma_blocks {
namespace {

// The span a transfer belongs to when it is timed: the tool-line chords before and after it, and its own polyline.
class Span {
 public:
  Span(const std::vector<PathSegment>& before, const std::vector<PathSegment>& after, const KinematicLimits& limits,
       const TimingOptions& timing)
      : before_(before), after_(after), limits_(limits), timing_(timing), screen_(timing) {
    timing_.dt = screen_.dt = 1.0;  // only the durations and the blends are read: a coarse sampling saves time
    screen_.max_interval_turn = std::max(timing.max_interval_turn, kScreenIntervalTurn);
  }

  // The blended duration of the span with `path` in the middle, as the task times it; keeps the timing for
  // arcClipped().
  double duration(const std::vector<JointVector>& path) {
    try {
      timed_ = timeParameterize(spanOf(path), limits_, timing_);
    } catch (const InputError&) {
      return kInf;  // a candidate the timing cannot take is no gain (the path it starts from was timed)
    }
    return timed_.duration();
  }

  // The same on a coarser grid of the arcs: about half the cost, and within a few hundredths of a second of
  // duration(). Most candidates are no faster, and this tells them apart.
  double screen(const std::vector<JointVector>& path) {
    try {
      return timeParameterize(spanOf(path), limits_, screen_).duration();
    } catch (const InputError&) {
      return kInf;
    }
  }

  // Whether the blend arc that rounds the corner at `vertex` in the last timing (none at an end without a tool
  // line beyond it) is an invalid motion for `edges`. The polyline's edges are checked by the caller; the arcs
  // leave them by up to the blend's deviation, and where one clips an obstacle the final re-check rounds it less,
  // giving back time the polish counted as gained.
  bool arcClipped(EdgeChecker& edges, std::size_t vertex) const {
    // An arc within 0.1 rad of its corner is a few tenths of a radian long: 32 chords leave it by far less than
    // the padding the transfers are planned with.
    constexpr int kChords = 32;
    const int corner = static_cast<int>(before_.size() + vertex) - 1;  // the segment that ends at the vertex
    for (const Trajectory::Blend& blend : timed_.blends) {
      if (blend.segment != corner) continue;
      JointVector from = timed_.at(blend.t0).q;
      for (int k = 1; k <= kChords; ++k) {
        const JointVector to = timed_.at(blend.t0 + (blend.t1 - blend.t0) * k / kChords).q;
        if (!edges.valid(from, to)) return true;
        from = to;
      }
    }
    return false;
  }

 private:
  const std::vector<PathSegment>& before_;
  const std::vector<PathSegment>& after_;
  const std::vector<PathSegment>& spanOf(const std::vector<JointVector>& path) {
    segments_.assign(before_.begin(), before_.end());
    std::vector<PathSegment> middle = polylineSegments(path);
    if (!after_.empty()) middle.back().rest_at_end = false;
    segments_.insert(segments_.end(), middle.begin(), middle.end());
    segments_.insert(segments_.end(), after_.begin(), after_.end());
    return segments_;
  }

  // rad: the screen's grid, four times the task's. Seed-5 with 1,000 timings a transfer: the polish takes 299 ms
  // instead of 479 ms, for 63.57 s of motion against 63.55 s; at 0.32 rad it took 229 ms for 63.87 s.
  static constexpr double kScreenIntervalTurn = 0.16;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  const KinematicLimits& limits_;
  TimingOptions timing_, screen_;
  std::vector<PathSegment> segments_;
  Trajectory timed_;
};

// The moves tried at one step: each joint alone both ways, then the arm's three joints two at a time. Those place
// the wrist, and together they move it along lines that neither takes alone (round the wall's end, a single
// joint's move collides where a pair's does not). Seed-5 with 1,000 timings a transfer, before the screen:
// 64.05 s with single joints, 63.55 s with these pairs, 64.01 s with every pair of the six joints.
std::vector<JointVector> searchDirections(double step) {
  std::vector<JointVector> directions;
  for (std::size_t j = 0; j < kDof; ++j)
    for (double sign : {1.0, -1.0}) {
      JointVector d{};
      d[j] = sign * step;
      directions.push_back(d);
    }
  for (std::size_t j = 0; j < 3; ++j)
    for (std::size_t k = j + 1; k < 3; ++k)
      for (double sj : {1.0, -1.0})
        for (double sk : {1.0, -1.0}) {
          JointVector d{};
          d[j] = sj * step;
          d[k] = sk * step;
          directions.push_back(d);
        }
  return directions;
}

// The pattern search over one path's interior vertices.
class Search {
 public:
  Search(const ob::SpaceInformation& si, std::vector<JointVector>& path, Span& span, const TimePolishOptions& options)
      : bounds_(si.getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds()),
        path_(path),
        span_(span),
        edges_(si),
        options_(options) {}

  TimePolishResult run() {
    const double initial = span_.duration(path_);
    if (!std::isfinite(initial)) return {};
    best_ = initial;
    best_screened_ = span_.screen(path_);
    for (double step : options_.steps) sweepAt(step);
    return {initial - best_, evaluations_};
  }

 private:
  bool budgetLeft() const { return evaluations_ < options_.evaluations; }

  // Sweeps over the vertices at one step until a sweep keeps nothing.
  void sweepAt(double step) {
    const std::vector<JointVector> directions = searchDirections(step);
    bool improved = true;
    while (improved && budgetLeft()) {
      improved = false;
      for (std::size_t i = 1; i + 1 < path_.size(); ++i)
        for (std::size_t d = 0; d < directions.size(); ++d) {
          // A move that paid is repeated: the time falls along one direction for several steps.
          bool kept = false;
          while (budgetLeft() && tryMove(i, directions[d])) kept = improved = true;
          if (kept && d % 2 == 0 && d < 2 * kDof) ++d;  // a single joint's opposite direction undoes it
        }
    }
  }

  // Vertex i moved by `delta`; kept when it shortens the span and everything it changed is valid.
  bool tryMove(std::size_t i, const JointVector& delta) {
    candidate_ = path_;
    bool moved = false;
    for (std::size_t j = 0; j < kDof; ++j) {
      candidate_[i][j] = std::clamp(candidate_[i][j] + delta[j], bounds_.low[j], bounds_.high[j]);
      moved = moved || candidate_[i][j] != path_[i][j];
    }
    if (!moved) return false;
    ++evaluations_;
    const double screened = span_.screen(candidate_);
    if (!(screened < best_screened_ - options_.min_gain)) return false;
    const double t = span_.duration(candidate_);
    if (!(t < best_ - options_.min_gain) || !changedPartsValid(i)) return false;
    path_.swap(candidate_);
    best_ = t;
    best_screened_ = screened;
    return true;
  }

  // The candidate's two edges at vertex i, and the arcs at it and at its two neighbours (span_ holds its timing).
  // Each arc must be free, even one that clipped before: the time a clipping arc seems to gain is given back when
  // the final re-check rounds it less (seed-5, 1,000 timings a transfer: 63.55 s so, 64.13 s letting clipped arcs
  // stay clipped).
  bool changedPartsValid(std::size_t i) {
    if (!edges_.valid(candidate_[i - 1], candidate_[i]) || !edges_.valid(candidate_[i], candidate_[i + 1]))
      return false;
    for (std::size_t v = i - 1; v <= i + 1; ++v)
      if (span_.arcClipped(edges_, v)) return false;
    return true;
  }

  const ob::RealVectorBounds& bounds_;
  std::vector<JointVector>& path_;
  Span& span_;
  EdgeChecker edges_;
  const TimePolishOptions& options_;
  std::vector<JointVector> candidate_;
  double best_ = 0.0, best_screened_ = 0.0;
  int evaluations_ = 0;
};

}  // namespace

TimePolishResult polishForTime(const ob::SpaceInformation& si, std::vector<JointVector>& path,
                               const std::vector<PathSegment>& before, const std::vector<PathSegment>& after,
                               const KinematicLimits& limits, const TimingOptions& timing,
                               const TimePolishOptions& options) {
  if (path.size() < 3 || options.evaluations <= 0) return {};
  Span span(before, after, limits, timing);
  return Search(si, path, span, options).run();
}

}  // namespace puma_blocks
