#pragma once
// Deterministic seeds derived from one user seed: the n-th call gives splitmix64(seed, n).

#include <atomic>
#include <cstdint>

namespace puma_blocks {

/// \brief splitmix64 of x: a well-mixed 64-bit value, so nearby seeds give unrelated streams.
inline std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// \brief A seed derived from a base seed and an index (a run, a motion), never 0 (OMPL treats 0 specially).
inline std::uint32_t deriveSeed(std::uint64_t base, std::uint64_t index) {
  const auto s = static_cast<std::uint32_t>(mixSeed(mixSeed(base) ^ index) >> 32);
  return s == 0 ? 1u : s;
}

/// \brief Hands out deriveSeed(base, first), deriveSeed(base, first + 1), ... Thread safe.
class SeedSequence {
 public:
  explicit SeedSequence(std::uint64_t base, std::uint64_t first = 0) : base_(base), counter_(first) {}
  std::uint32_t next() { return deriveSeed(base_, counter_.fetch_add(1)); }

 private:
  std::uint64_t base_;
  std::atomic<std::uint64_t> counter_{0};
};

}  // namespace puma_blocks
