#pragma once
// Process-wide malloc settings for training (docs/architecture.md, "One process-wide runtime setup"; measured
// in docs/benchmarks-acer.md, "One update").
//
// LibTorch allocates every intermediate tensor with malloc. Agents whose batch shapes change from update to
// update (ACER's random trajectory lengths, cut windows) free and re-allocate blocks of a few hundred KB to a few
// MB each step; glibc's defaults hand such blocks back to the kernel (mmap threshold, heap trimming) and the
// next update page-faults them in again. Measured on ACER/Pendulum: 60 % of the time in page faults, 2.2x
// slower end to end. Keeping freed memory in the heap removes that.
namespace finerl::nn {

struct AllocatorInfo {
  bool applied = false;  // false: not glibc, or the user set GLIBC_TUNABLES for malloc (theirs wins)
  long mmap_threshold = 0;
  long trim_threshold = 0;
};

// Sets glibc's M_MMAP_THRESHOLD to 32 MiB (blocks below it come from the heap; replay buffers above it keep
// their own mappings) and M_TRIM_THRESHOLD to 1 GiB (freed heap memory is kept for the next update). Call once,
// before the first network is built. Idempotent; results are bit-identical with or without it.
AllocatorInfo configure_allocator();

}  // namespace finerl::nn
