#pragma once
// Repeatable sampling: OMPL's state samplers seeded from a run's own seed sequence, not from the process-wide
// generator, and the lock that keeps the seeding of concurrent runs apart.

#include <cstdint>
#include <mutex>

#include <ompl/base/StateSampler.h>

namespace puma_blocks {

/// \brief The lock held around every draw from OMPL's process-wide seed generator that a planning run depends
/// on: RNG::setSeed followed by the construction of the planner, its nearest-neighbour structures and the path
/// simplifier, the space's projection set-up, and every state sampler a run allocates.
///
/// OMPL's ompl::RNG objects take their seeds, in construction order, from one global generator; a draw made by
/// another thread between a run's setSeed and its planner's construction would change that run. Recursive,
/// because a sampler may be allocated while the lock is held (the projection set-up samples the space).
std::recursive_mutex& omplSeedMutex();

/// \brief Allocates uniform samplers of a RealVectorStateSpace, the n-th seeded with deriveSeed(seed, first + n), each
/// constructed under omplSeedMutex() (its base class still draws one seed from OMPL's global generator: harmless to
/// this run, but it would shift another thread's). Planners allocate their samplers inside solve().
ompl::base::StateSamplerAllocator seededSamplers(std::uint64_t seed, std::uint64_t first = 0);

}  // namespace puma_blocks
