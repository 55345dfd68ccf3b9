#include "puma_blocks/planning/via_point_search.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "puma_blocks/common/joint_distance.h"
#include "puma_blocks/common/parallel_for.h"
#include "puma_blocks/planning/joint_space.h"

namespace ob = ompl::base;

namespace puma_blocks {
namespace {

// Fixed arrays, not vectors: hundreds of candidates a spread, and GCC 12 warned (-Wnonnull, falsely) on assigning
// a braced list to an empty vector.
struct Candidate {
  double length = 0.0;
  std::array<JointVector, 2> vias{};
  std::size_t count = 0;  // one or two
};
// Candidates whose deep states certainAhead looks at together, a chunk's (callgrind of seed-5's solveTask on one
// thread, instructions: 197.9 M with 16, 196.6 M with 32, 196.4 M with 64; 205.3 M with 8 and one state a
// candidate before). Each round's batch then fills more of the sphere kernel's lanes.
constexpr std::size_t kAhead = 32;

// The states of a candidate that certainAhead looks at, in turn: the state i / n (rounded as the screen rounds
// it) a fraction `f` along edge e of its path from -> vias -> to, as ArmMotionValidator::screenPolyline and the
// motion checks place it, or its via point (f < 0). Nullopt where that motion has no such interior state.
struct Probe {
  std::size_t edge;  // 0: from -> first via, and so on
  double f;
};
// Most candidates pass through an obstacle, and most of those with some state of the screen's deep in it. The
// first probe is the one state most likely so (the via point; with two, the middle of the motion between them).
// Of seed-5's candidates it left (2,513 with one via point, 1,190 with two) the screen found a certain contact in
// 99 % and 94 %; the rounds after it take the screen's states in the order that leaves the fewest unsettled
// (counted there: 1,317, 541, 213 left of the 2,513; 820, 542, 366 of the 1,190). Rounds measured, solveTask's
// instructions: 200.3 M with 2, 197.3 M with 3, 196.6 M with 4, 196.5 M with 5, 197.9 M with 7.
constexpr std::size_t kProbeRounds = 4;
constexpr std::array<Probe, kProbeRounds> kOneViaProbes{{{0, -1.0}, {0, 0.5}, {1, 0.5}, {0, 0.25}}};
constexpr std::array<Probe, kProbeRounds> kTwoViaProbes{{{1, 0.5}, {0, 0.75}, {2, 0.25}, {1, 0.25}}};

std::optional<JointVector> probeState(const ArmMotionValidator& screen, const JointVector& from, const JointVector& to,
                                      const Candidate& c, std::size_t round) {
  const Probe p = (c.count < 2 ? kOneViaProbes : kTwoViaProbes)[round];
  const JointVector& x = p.edge == 0 ? from : c.vias[p.edge - 1];
  const JointVector& y = p.edge == c.count ? to : c.vias[p.edge];
  if (p.f < 0.0) return y;
  const unsigned int n = screen.stepCount(x, y);
  const auto i = static_cast<unsigned int>(p.f * n + 0.5);
  if (i == 0 || i >= n) return std::nullopt;
  const double t = static_cast<double>(i) / n;
  JointVector q{};
  for (std::size_t j = 0; j < kDof; ++j) q[j] = x[j] + (y[j] - x[j]) * t;
  return q;
}

// certain[k]: candidates[first + k] has a certain collision (k < kAhead) at one of the states probeState gives it.
// Each round sends one state of each candidate still unsettled, in one sphere batch: a batch over many candidates
// costs a state a lane, where the screen of one candidate costs a batch. Such a state is one the screen and the
// motion checks would find colliding too, so the same candidate is kept.
void certainAhead(const ArmMotionValidator& screen, const JointVector& from, const JointVector& to,
                  const std::vector<Candidate>& candidates, std::size_t first, std::array<bool, kAhead>& certain) {
  const std::size_t n = std::min(kAhead, candidates.size() - first);
  certain.fill(false);
  for (std::size_t round = 0; round < kProbeRounds; ++round) {
    std::array<JointVector, kAhead> probes{};
    std::array<std::size_t, kAhead> of{};
    std::size_t count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (certain[k]) continue;
      if (const std::optional<JointVector> q = probeState(screen, from, to, candidates[first + k], round)) {
        probes[count] = *q;
        of[count++] = k;
      }
    }
    if (count == 0) continue;
    std::array<bool, kAhead> deep{};
    screen.spheres()->certainBatch(probes.data(), count, deep.data());
    for (std::size_t b = 0; b < count; ++b) certain[of[b]] = certain[of[b]] || deep[b];
  }
}

// Candidates a parallelFor index takes. Chunks start at multiples of kAhead, so certainAhead's batches hold the
// candidates they hold on one thread.
constexpr std::size_t kChunk = kAhead;

// The OMPL states a chunk checks its candidates' motions with: the ends, and up to two via points.
struct ChunkStates {
  const ob::SpaceInformation& si;
  ob::State* a;
  ob::State* b;
  ob::State* vias[2];
  explicit ChunkStates(const ob::SpaceInformation& space)
      : si(space), a(si.allocState()), b(si.allocState()), vias{si.allocState(), si.allocState()} {}
  ~ChunkStates() {
    for (ob::State* s : {a, b, vias[0], vias[1]}) si.freeState(s);
  }
  ChunkStates(const ChunkStates&) = delete;
  ChunkStates& operator=(const ChunkStates&) = delete;
};

// Whether candidate c's path from -> vias -> to is valid: screened first where a sphere model is at hand (most
// candidates collide: one sphere batch over their via points and motions, FCL asked only about what it flags,
// rejects them sooner than their own checks), then its via points and motions through si.
bool candidateValid(const ob::SpaceInformation& si, const JointVector& from, const JointVector& to,
                    const Candidate& c, const ArmMotionValidator* screen, bool screened, ChunkStates& states) {
  if (screened) {
    std::array<JointVector, 4> polyline{from};
    std::size_t count = 1;
    for (std::size_t i = 0; i < c.count; ++i) polyline[count++] = c.vias[i];
    polyline[count++] = to;
    if (!screen->screenPolyline(polyline.data(), count)) return false;
  }
  // The path's states: from, the vias, to. Edges are checked most-likely-to-fail first: the one between the
  // two via points (it passes the obstacle) or, with one via point, the longer; a valid edge costs the most.
  fromJointVector(from, states.a);
  fromJointVector(to, states.b);
  std::array<ob::State*, 4> path{states.a};
  for (std::size_t i = 0; i < c.count; ++i) {
    fromJointVector(c.vias[i], states.vias[i]);
    if (!screened && !si.isValid(states.vias[i])) return false;  // screened via points are known valid
    path[i + 1] = states.vias[i];
  }
  path[c.count + 1] = states.b;
  std::array<std::size_t, 3> order{};  // edge k joins path[k] and path[k + 1]
  if (c.count == 2) {
    order = {1, 0, 2};
  } else {
    const bool first_longer = jointDistance(from, c.vias[0]) > jointDistance(c.vias[0], to);
    order = first_longer ? std::array<std::size_t, 3>{0, 1} : std::array<std::size_t, 3>{1, 0};
  }
  for (std::size_t e = 0; e < c.count + 1; ++e)
    if (!si.checkMotion(path[order[e]], path[order[e] + 1])) return false;
  return true;
}

}  // namespace

std::optional<std::vector<JointVector>> viaPointPath(const ob::SpaceInformation& si, const JointVector& from,
                                                     const JointVector& to, const ViaPointOptions& options) {
  const auto& bounds = si.getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::optional<std::vector<JointVector>> found;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                              std::chrono::duration<double>(options.time_limit));
  const auto samples = static_cast<std::size_t>(std::max(0, options.samples_per_spread));
  std::vector<Candidate> drawn, candidates;
  std::vector<std::pair<double, std::uint32_t>> by_length;  // (length, index drawn)
  drawn.reserve(samples);
  candidates.reserve(samples);
  by_length.reserve(samples);
  for (double spread : options.spreads) {
    drawn.clear();
    for (std::size_t k = 0; k < samples; ++k) {
      // Three shapes of detour, in turn: one via point off the midpoint in every joint; one off it in the first
      // three joints only (they place the wrist: a detour round an obstacle is mostly the arm drawn in or
      // lifted, and a wrist left on the straight line adds no length); and "draw in, turn, reach out": the same
      // offset of the first three joints added at both ends.
      const auto shape = static_cast<int>(k % 3);
      JointVector offset{};
      for (std::size_t j = 0; j < (shape == 0 ? kDof : 3); ++j) offset[j] = spread * normal(rng);
      auto place = [&](const JointVector& q) {
        JointVector p{};
        for (std::size_t j = 0; j < kDof; ++j) p[j] = std::clamp(q[j] + offset[j], bounds.low[j], bounds.high[j]);
        return p;
      };
      Candidate c;
      if (shape < 2) {
        JointVector mid{};
        for (std::size_t j = 0; j < kDof; ++j) mid[j] = 0.5 * (from[j] + to[j]);
        c.vias[0] = place(mid);
        c.count = 1;
      } else {
        c.vias = {place(from), place(to)};
        c.count = 2;
      }
      JointVector previous = from;
      for (std::size_t i = 0; i < c.count; ++i) {
        c.length += jointDistance(previous, c.vias[i]);
        previous = c.vias[i];
      }
      c.length += jointDistance(previous, to);
      drawn.push_back(c);
    }
    // In order of length, the first drawn first among equals (a stable sort); sorted as (length, index) pairs,
    // not the 112-byte candidates themselves (seed-5's solve spent 0.75 % of its time moving them).
    by_length.clear();
    for (std::size_t k = 0; k < drawn.size(); ++k) by_length.emplace_back(drawn[k].length, static_cast<std::uint32_t>(k));
    std::sort(by_length.begin(), by_length.end());
    candidates.clear();
    for (const auto& [length, k] : by_length) candidates.push_back(drawn[k]);
    // Chunks of candidates side by side; a chunk stops at its first valid candidate, or where one earlier in the
    // order is known valid. The first valid candidate is the path, whichever thread found it first.
    const bool screened = options.screen != nullptr && options.screen->spheres() != nullptr;
    std::atomic<std::size_t> first_valid{candidates.size()};
    const std::size_t chunks = (candidates.size() + kChunk - 1) / kChunk;
    parallelFor(chunks, options.threads, [&](std::size_t chunk) {
      const std::size_t begin = chunk * kChunk, end = std::min(begin + kChunk, candidates.size());
      if (begin >= first_valid.load(std::memory_order_acquire)) return;
      ChunkStates states(si);
      std::array<bool, kAhead> certain{};
      for (std::size_t i = begin; i < end && i < first_valid.load(std::memory_order_acquire); ++i) {
        if (std::chrono::steady_clock::now() > deadline) break;
        // Most candidates pass through an obstacle with a state of theirs deep in it: certainAhead's batches over
        // the next kAhead candidates reject those without a screen of their own.
        if (screened && (i - begin) % kAhead == 0) certainAhead(*options.screen, from, to, candidates, i, certain);
        if (screened && certain[(i - begin) % kAhead]) continue;
        if (!candidateValid(si, from, to, candidates[i], options.screen, screened, states)) continue;
        std::size_t known = first_valid.load(std::memory_order_acquire);
        while (i < known && !first_valid.compare_exchange_weak(known, i, std::memory_order_acq_rel)) {
        }
        break;
      }
    });
    if (const std::size_t i = first_valid.load(); i < candidates.size()) {
      const Candidate& c = candidates[i];
      found = std::vector<JointVector>{from};
      found->insert(found->end(), c.vias.begin(), c.vias.begin() + static_cast<std::ptrdiff_t>(c.count));
      found->push_back(to);
    }
    if (found) break;
  }
  return found;
}

}  // namespace puma_blocks
