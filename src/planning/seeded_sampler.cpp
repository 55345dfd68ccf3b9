#include "puma_blocks/planning/seeded_sampler.h"

#include <memory>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "puma_blocks/planning/seed_sequence.h"

namespace ob = ompl::base;

namespace puma_blocks {

namespace {

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace

std::recursive_mutex& omplSeedMutex() {
  static std::recursive_mutex m;
  return m;
}

ob::StateSamplerAllocator seededSamplers(std::uint64_t seed, std::uint64_t first) {
  auto sequence = std::make_shared<SeedSequence>(seed, first);
  return [sequence](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    std::lock_guard<std::recursive_mutex> lock(omplSeedMutex());
    return std::make_shared<SeededSampler>(s, sequence->next());
  };
}

}  // namespace puma_blocks
