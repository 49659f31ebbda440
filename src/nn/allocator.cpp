#include "finerl/nn/allocator.hpp"

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace finerl::nn {

AllocatorInfo configure_allocator() {
  AllocatorInfo info;
#if defined(__GLIBC__)
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.") != nullptr) return info;
  constexpr long kMmapThreshold = 32L << 20;  // the largest value glibc accepts on 64-bit
  constexpr long kTrimThreshold = 1L << 30;
  // M_MMAP_THRESHOLD also turns off glibc's dynamic threshold, which would otherwise move with each free.
  info.applied = mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThreshold)) == 1 &&
                 mallopt(M_TRIM_THRESHOLD, static_cast<int>(kTrimThreshold)) == 1;
  if (info.applied) {
    info.mmap_threshold = kMmapThreshold;
    info.trim_threshold = kTrimThreshold;
  }
#endif
  return info;
}

}  // namespace finerl::nn
