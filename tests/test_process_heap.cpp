// reserveHugePageHeap: the heap grown in one step and madvised, later allocations served from it, and nothing
// done (zeros) where the allocator is not glibc's (the sanitizers').

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#if defined(__linux__) && defined(__GLIBC__)
#include <sys/mman.h>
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

#if defined(__linux__) && defined(__GLIBC__)
// Whether madvise(MADV_POPULATE_WRITE) works here (Linux 5.14 and later).
bool kernelCanPopulate() {
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  void* probe = mmap(nullptr, page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (probe == MAP_FAILED) return false;
#if defined(MADV_POPULATE_WRITE)
  const bool can = madvise(probe, page, MADV_POPULATE_WRITE) == 0;
#else
  const bool can = false;
#endif
  munmap(probe, page);
  return can;
}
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
  // The heap grown before (by this test program's start) is resident, where the kernel can populate.
  const long page = sysconf(_SC_PAGESIZE);
  const bool can_populate = kernelCanPopulate();
  if (can_populate) {
    ASSERT_GT(r.populated, 0u);
    const std::size_t pages = r.populated / static_cast<std::size_t>(page);
    const std::unique_ptr<unsigned char[]> resident(new unsigned char[pages]);
    ASSERT_EQ(mincore(const_cast<void*>(r.populated_start), r.populated, resident.get()), 0);
    std::size_t missing = 0;
    for (std::size_t k = 0; k < pages; ++k) missing += (resident[k] & 1) == 0;
    EXPECT_EQ(missing, 0u) << "of " << pages << " pages";
  }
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

#if defined(__linux__) && defined(__GLIBC__)
// The first 2 MiB of a new thread's arena resident once it has called adviseThreadArena(), after a reserve (in a
// child process of its own: the reserve changes the process's heap for good).
bool threadArenaResident() {
  if (reserveHugePageHeap(std::size_t{8} << 20).reserved == 0) return true;  // nothing reserved: nothing to check
  bool resident = true;
  std::thread t([&] {
    adviseThreadArena();
    void* const p = std::malloc(64);
    constexpr std::uintptr_t kHeapMax = std::uintptr_t{64} << 20, kHuge = std::uintptr_t{2} << 20;
    const auto heap = reinterpret_cast<std::uintptr_t>(p) & ~(kHeapMax - 1);
    const std::size_t pages = kHuge / static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::unique_ptr<unsigned char[]> in(new unsigned char[pages]);
    if (mincore(reinterpret_cast<void*>(heap), kHuge, in.get()) != 0) resident = false;
    for (std::size_t k = 0; resident && k < pages; ++k) resident = (in[k] & 1) != 0;
    std::free(p);
  });
  t.join();
  return resident;
}

TEST(ProcessHeap, AWorkerThreadsArenaStartsResident) {
  if (!kGlibcAllocator) GTEST_SKIP() << "not glibc's allocator";
  if (!kernelCanPopulate()) GTEST_SKIP() << "this kernel cannot populate";
  EXPECT_EXIT(std::exit(threadArenaResident() ? 0 : 1), ::testing::ExitedWithCode(0), "");
}
#endif

}  // namespace
}  // namespace puma_blocks
