#include "puma_blocks/common/process_heap.h"

#include <atomic>
#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace puma_blocks {

namespace {
std::atomic<bool> huge_pages_wanted{false};
}  // namespace

HeapReservation reserveHugePageHeap(std::size_t bytes) {
  HeapReservation r;
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  // One huge page more than asked: the stretch below the first huge page is set aside (below).
  if (bytes > (std::size_t{1} << 28)) return r;  // mallopt takes an int, and twice the pad below
  const std::size_t pad = ((bytes + kHuge - 1) & ~(kHuge - 1)) + kHuge;
  // glibc extends its heap by a request plus the top pad, and keeps the pad when memory is freed to the top.
  // A request larger than the heap's free top makes it extend now, by the whole pad, in one mapping: the
  // kernel cannot merge later extensions with a region madvised for huge pages, so one step is what counts.
  // Requests up to the pad are served from the heap too (not each from a mapping of its own, faulted anew), and
  // the heap is not trimmed: memory given back would come again as a region without huge pages.
  const int size = static_cast<int>(pad);
  if (mallopt(M_MMAP_THRESHOLD, size) != 1 || mallopt(M_TOP_PAD, size) != 1 || mallopt(M_TRIM_THRESHOLD, 2 * size) != 1)
    return r;
  const struct mallinfo2 info = mallinfo2();  // before any thread: the main arena's alone
  const std::size_t top = info.keepcost;
  if (top >= pad) return r;
  auto* const before = static_cast<char*>(sbrk(0));
  void* const p = std::malloc(top + 64);
  if (p == nullptr) return r;
  std::free(p);  // back to the top, which glibc then trims to the pad: the heap's end is read after it
  auto* const after = static_cast<char*>(sbrk(0));
  if (before == reinterpret_cast<char*>(-1) || after <= before) return r;  // not from brk
  const auto lo = (reinterpret_cast<std::uintptr_t>(before) + kHuge - 1) & ~(kHuge - 1);
  const auto hi = reinterpret_cast<std::uintptr_t>(after) & ~(kHuge - 1);
  if (hi <= lo || madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE) != 0) return r;
  r.advised = hi - lo;
  // The free top starts below the first huge page, where it would be faulted in 4 KiB pages: a block that is
  // never freed (and never touched) takes that stretch, so that what the run allocates comes from huge pages.
  const std::uintptr_t free_top = reinterpret_cast<std::uintptr_t>(before) - top;  // the old top chunk's start
  if (lo - free_top > 4 * sizeof(std::size_t)) r.skipped = lo - free_top - 4 * sizeof(std::size_t);
  if (r.skipped > 0 && std::malloc(r.skipped) == nullptr) r.skipped = 0;
  r.reserved = mallinfo2().keepcost;
  huge_pages_wanted = true;
#if defined(MADV_POPULATE_WRITE)
  // The heap the program's start-up grew holds free chunks whose pages were never touched, and the run's first
  // allocations reuse them, page by page (about 150 faults on seed-5's solve): they are faulted in here, in one
  // call. A kernel without MADV_POPULATE_WRITE (before Linux 5.14) refuses it, and they fault as before.
  const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const std::uintptr_t start = (reinterpret_cast<std::uintptr_t>(before) - info.arena) & ~(page - 1);
  const std::uintptr_t end = free_top & ~(page - 1);
  if (info.arena > 0 && end > start && madvise(reinterpret_cast<void*>(start), end - start, MADV_POPULATE_WRITE) == 0) {
    r.populated_start = reinterpret_cast<const void*>(start);
    r.populated = end - start;
  }
#endif
#else
  (void)bytes;
#endif
  return r;
}

void adviseThreadArena() {
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  if (!huge_pages_wanted) return;
  // glibc gives a thread its own arena on its first allocation: a heap in a mapping aligned to its largest size
  // (64 MiB on 64-bit), grown by the top pad reserveHugePageHeap set, and faulted in 4 KiB pages like the main
  // heap was. An allocation tells where it is.
  constexpr std::uintptr_t kHeapMax = std::uintptr_t{64} << 20;
  void* const p = std::malloc(1);
  if (p == nullptr) return;
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  std::free(p);
  const auto brk_end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::size_t main_heap = mallinfo2().arena;  // every arena's, so at least the main heap's
  if (at < brk_end && at + main_heap >= brk_end) return;  // in the main heap: advised already
  const std::uintptr_t heap = at & ~(kHeapMax - 1);
  madvise(reinterpret_cast<void*>(heap), kHeapMax, MADV_HUGEPAGE);
#if defined(MADV_POPULATE_WRITE)
  // Its first 2 MiB hold the arena's own header, touched already in 4 KiB pages, so no huge page comes there:
  // they are faulted in now, while the new thread has nothing else to do.
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  // (An arena another thread left, which this one may be given, is used already: nothing to do there.)
  const std::uintptr_t from = at & ~(page - 1);
  if (from < heap + kHuge) madvise(reinterpret_cast<void*>(from), heap + kHuge - from, MADV_POPULATE_WRITE);
#endif
#endif
}

}  // namespace puma_blocks
