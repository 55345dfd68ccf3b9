// reserveHugePageHeap: the heap grown in one step and madvised, later allocations served from it, and nothing
// done (zeros) where the allocator is not glibc's (the sanitizers').

#include <cstdint>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

#include "puma_blocks/common/process_heap.h"

namespace puma_blocks {
namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kGlibcAllocator = false;
#elif defined(__linux__) && defined(__GLIBC__)
constexpr bool kGlibcAllocator = true;
#else
constexpr bool kGlibcAllocator = false;
#endif

TEST(ProcessHeap, RefusesAReserveAboveItsLimit) {
  const HeapReservation r = reserveHugePageHeap(std::size_t{1} << 40);
  EXPECT_EQ(r.reserved, 0u);
  EXPECT_EQ(r.advised, 0u);
}

TEST(ProcessHeap, ReservesTheHeapInOneStepAndServesLaterAllocationsFromIt) {
  constexpr std::size_t kBytes = std::size_t{24} << 20;
  const HeapReservation r = reserveHugePageHeap(kBytes);
  if (!kGlibcAllocator) {
    EXPECT_EQ(r.reserved, 0u);
    EXPECT_EQ(r.advised, 0u);
    GTEST_SKIP() << "not glibc's allocator: nothing to reserve";
  }
#if defined(__linux__) && defined(__GLIBC__)
  EXPECT_GE(r.reserved, kBytes);
  EXPECT_LE(r.advised, r.reserved);
  EXPECT_EQ(r.advised % (std::size_t{2} << 20), 0u);
  EXPECT_GE(r.advised, kBytes - (std::size_t{4} << 20));  // all but the partial 2 MiB pages at its ends
  EXPECT_LT(r.skipped, std::size_t{4} << 20);  // the old free top (small here) and the stretch to a huge page
  // 16 MiB in pieces of 64 KiB to 1 MiB (above glibc's default mmap threshold, 128 KiB): all from the reserved
  // heap, so the break does not move, and the memory is usable.
  const void* const brk_before = sbrk(0);
  std::vector<char*> pieces;
  std::size_t total = 0;
  for (std::size_t size = 64 * 1024; total + size <= (std::size_t{16} << 20);
       size = size >= (std::size_t{1} << 20) ? 64 * 1024 : size * 2) {
    char* p = static_cast<char*>(std::malloc(size));
    ASSERT_NE(p, nullptr);
    p[0] = 1;
    p[size - 1] = 2;
    pieces.push_back(p);
    total += size;
  }
  EXPECT_EQ(sbrk(0), brk_before);
  for (char* p : pieces) std::free(p);
  // Freed to the top, the heap keeps its pad: the break has not gone back below where it was.
  EXPECT_GE(reinterpret_cast<std::uintptr_t>(sbrk(0)), reinterpret_cast<std::uintptr_t>(brk_before));
#endif
}

}  // namespace
}  // namespace puma_blocks
