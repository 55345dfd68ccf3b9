#pragma once
// Independent pieces of work spread over a few threads, with answers that do not depend on how many.

#include <cstddef>
#include <functional>

namespace puma_blocks {

/// \brief Calls work(i) once for every i in [0, n), on up to `threads` threads, the caller's among them (0: one
/// a core, see defaultThreads()). Indices are handed out in order as threads become free, so which thread runs
/// which index varies from run to run: `work` must write only what belongs to its index (results[i]) and read
/// only what no call changes. The first exception a call throws is rethrown here once every thread has stopped;
/// indices not yet started are then skipped.
void parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& work);

/// \brief The threads parallelFor uses for 0: the cores the system reports (at least 1), at most kMaxThreads.
unsigned defaultThreads() noexcept;

/// \brief Beyond four threads the pieces of a solve's re-check are too few and too uneven to gain.
inline constexpr unsigned kMaxThreads = 4;

}  // namespace puma_blocks
