#pragma once
// ZeroedVector<T>: a std::vector of trivially copyable T whose storage comes from calloc and whose elements
// are not written when the vector is sized. For a large buffer calloc maps fresh zero pages without touching
// them, so a replay buffer of 10^7 steps costs no memset at construction: its resident memory grows as the
// buffer fills (docs/replay.md, "Memory"), and building an agent just to validate its config (finerl grid)
// takes milliseconds instead of seconds. Every element still reads as zero until written.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace finerl {

template <class T>
struct ZeroPageAllocator {
  static_assert(std::is_trivially_copyable_v<T>);
  using value_type = T;
  ZeroPageAllocator() = default;
  template <class U>
  ZeroPageAllocator(const ZeroPageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (void* p = std::calloc(n, sizeof(T))) return static_cast<T*>(p);
    throw std::bad_alloc();
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }
  // Sizing a vector default-initialises (no write: calloc's zeros stay, untouched); anything else constructs.
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const ZeroPageAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using ZeroedVector = std::vector<T, ZeroPageAllocator<T>>;

}  // namespace finerl
