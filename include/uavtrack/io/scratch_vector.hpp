#pragma once
// Vectors as long as a recording (per-scan views, per-frame results, the ground truth, the
// evaluation's per-pose arrays) kept out of the heap: from kMinFileBytes on, their storage is
// memory mapped from an unlinked temporary file (as ReturnScans' copy of the returns), which the
// kernel pages like the recording's own map. The process's anonymous memory then does not grow
// with the recording's length (a 3-hour session holds as little of it as a 30 s one); only the
// pages in use stay resident. Smaller vectors come from the heap: for them a temporary file's
// system calls would cost more than their memory is worth.
#include <cstddef>
#include <limits>
#include <new>
#include <vector>

namespace uavtrack {
namespace scratch {

inline constexpr std::size_t kMinFileBytes = 64 * 1024;

/// `bytes` from the heap (fewer than kMinFileBytes) or from a temporary file in TMPDIR, removed
/// at once so nothing is left behind; its blocks are reserved up front, so a full disk fails
/// here, not as SIGBUS on a later write, and falls back to anonymous memory. Throws
/// std::bad_alloc when neither can be had.
void* allocate(std::size_t bytes, std::size_t alignment);
/// Frees what allocate(bytes, alignment) returned.
void deallocate(void* p, std::size_t bytes, std::size_t alignment) noexcept;

}  // namespace scratch

/// std::allocator's interface over scratch::allocate; stateless, so vectors move and swap as
/// with std::allocator.
template <typename T>
struct ScratchAllocator {
  using value_type = T;

  ScratchAllocator() = default;
  template <typename U>
  ScratchAllocator(const ScratchAllocator<U>&) noexcept {}  // NOLINT: rebinding is implicit

  T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(scratch::allocate(n * sizeof(T), alignof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    scratch::deallocate(p, n * sizeof(T), alignof(T));
  }

  template <typename U>
  bool operator==(const ScratchAllocator<U>&) const noexcept {
    return true;
  }
};

/// A std::vector whose large storage is file-backed (see above).
template <typename T>
using ScratchVector = std::vector<T, ScratchAllocator<T>>;

}  // namespace uavtrack
