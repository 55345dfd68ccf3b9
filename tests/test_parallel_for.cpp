// parallelFor: every index once on any number of threads, the first exception passed on, the default thread count.
// scripts/sanitize runs this file under ThreadSanitizer (suite "Concurrency").

#include <atomic>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "puma_blocks/common/parallel_for.h"

namespace puma_blocks {
namespace {

TEST(Concurrency, ParallelForCallsEveryIndexOnceOnAnyNumberOfThreads) {
  for (unsigned threads : {0u, 1u, 2u, 3u, 8u})
    for (std::size_t n : {0u, 1u, 2u, 7u, 100u}) {
      std::vector<std::atomic<int>> calls(n);
      for (auto& c : calls) c = 0;
      parallelFor(n, threads, [&](std::size_t i) { ++calls[i]; });
      for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(calls[i].load(), 1) << "index " << i << " of " << n << ", " << threads << " threads";
    }
}

TEST(Concurrency, ParallelForPassesOnTheFirstExceptionAndSkipsWhatHasNotStarted) {
  // So many pieces that the others could not all be started in the time a throw takes to be caught.
  constexpr std::size_t kPieces = 1'000'000;
  for (unsigned threads : {1u, 2u, 4u}) {
    std::atomic<std::size_t> started{0};
    EXPECT_THROW(parallelFor(kPieces, threads,
                             [&](std::size_t i) {
                               ++started;
                               if (i == 3) throw std::runtime_error("piece 3");
                             }),
                 std::runtime_error)
        << threads << " threads";
    // The pieces already handed out may finish; the rest are not started.
    EXPECT_LT(started.load(), kPieces) << threads << " threads";
  }
}

TEST(Concurrency, ParallelForsDefaultIsOneThreadACoreUpToTheCap) {
  EXPECT_GE(defaultThreads(), 1u);
  EXPECT_LE(defaultThreads(), kMaxThreads);
}

}  // namespace
}  // namespace puma_blocks
