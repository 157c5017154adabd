#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include <sys/mman.h>

namespace microdex::internal {

/// The size of a transparent huge page on x86-64 and arm64 Linux.
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/// The bytes HugePageAllocator takes for an allocation of `bytes` (whole huge pages from
/// one huge page up), for memory accounting.
inline std::size_t HugePageAllocatedBytes(std::size_t bytes) {
  if (bytes < kHugePageBytes) return bytes;
  return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
}

/// A std::allocator replacement for the search's large arrays (its nodes, heap and hash
/// tables): an allocation of at least a huge page is aligned to one, rounded up to whole
/// huge pages and marked MADV_HUGEPAGE, so that the kernel backs it with 2 MiB pages.
/// A long search touches hundreds of megabytes once each and looks its hash tables up
/// at random: with 4 KiB pages, page faults and TLB misses took a fifth of its time.
/// Where the kernel has no transparent huge pages the advice is a no-op; smaller
/// allocations are plain malloc.
template <typename T>
struct HugePageAllocator {
  using value_type = T;  // NOLINT(readability-identifier-naming): the allocator interface

  HugePageAllocator() = default;
  // Implicit, as the allocator interface's rebinding copy requires.
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>& /*other*/) {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    void* p = nullptr;
    if (bytes >= kHugePageBytes) {
      const std::size_t rounded = HugePageAllocatedBytes(bytes);
      p = std::aligned_alloc(kHugePageBytes, rounded);
#ifdef MADV_HUGEPAGE
      if (p != nullptr) madvise(p, rounded, MADV_HUGEPAGE);
#endif
    } else {
      p = std::malloc(bytes == 0 ? 1 : bytes);
    }
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <typename U>
  friend bool operator==(const HugePageAllocator&, const HugePageAllocator<U>&) {
    return true;
  }
};

/// A vector whose large buffers live on huge pages (see HugePageAllocator).
template <typename T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace microdex::internal
