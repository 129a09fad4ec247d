// Process-wide settings of glibc's malloc for a numerical program (mallopt(3)): freed large
// blocks stay with the process for reuse.
#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace quell {

// By default glibc gives every freed block of 128 KiB or more (an n×n matrix from n = 128) back
// to the system and trims the top of the heap, so the next matrix of that size is page-faulted in
// afresh. On a virtual machine a fault costs ~10 µs per 4 KiB page: ~14 ms for an 800×800 matrix,
// more than the O(n²) work done on it (the reduction of an 800-state modal model to 10 states
// took 0.10 s instead of 0.05 s). Called once at the start of main(): blocks up to 32 MiB
// (glibc's largest threshold) come from the heap, and up to 512 MiB of freed memory stays mapped.
// Elsewhere than glibc it does nothing.
inline void keep_freed_memory() {
#if defined(__GLIBC__)
  constexpr int kLargestHeapBlock = 32 << 20;
  constexpr int kRetainedFreeMemory = 512 << 20;
  mallopt(M_MMAP_THRESHOLD, kLargestHeapBlock);
  mallopt(M_TRIM_THRESHOLD, kRetainedFreeMemory);
#endif
}

}  // namespace quell
