#pragma once
// Heap set-up for a short run of the command-line program.

#include <cstddef>

namespace puma_blocks {

/// \brief What reserveHugePageHeap() did.
struct HeapReservation {
  std::size_t reserved = 0;  ///< bytes free at the top of the heap after it (at least the request)
  std::size_t advised = 0;   ///< bytes of the heap's new part offered to the kernel for transparent huge pages
  std::size_t skipped = 0;   ///< bytes below the first huge page set aside, untouched, so the run starts above it
  /// Where the heap grown before it starts: from here, `populated` bytes were faulted in at once
  /// (MADV_POPULATE_WRITE), since later allocations reuse its free chunks, whose pages were never touched.
  const void* populated_start = nullptr;
  std::size_t populated = 0;  ///< bytes faulted in from `populated_start` (0: none, or the kernel cannot)
};

/// \brief Grows the heap by `bytes` (rounded up to 2 MiB) at once and asks the kernel to back it with transparent
/// huge pages (madvise(MADV_HUGEPAGE)), so that the run's allocations fault in a few 2 MiB pages instead of
/// thousands of 4 KiB ones. Where the C library, the kernel or a sanitizer's allocator does not allow it, or
/// `bytes` is above 256 MiB, it does nothing and returns zeros; the program works the same either way. Call once,
/// early in main, before threads.
HeapReservation reserveHugePageHeap(std::size_t bytes);

/// \brief After reserveHugePageHeap() did its work: offers the calling thread's own malloc arena (glibc gives each
/// of the first threads one) to the kernel for transparent huge pages. Does nothing otherwise, or for a thread on
/// the main arena. Called by the worker pool's threads as they start.
void adviseThreadArena();

}  // namespace puma_blocks
