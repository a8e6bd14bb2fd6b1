// An allocator for the arrays that the pair loop streams side by side: each
// array starts at its own 64-byte offset within a 4 KiB page. Large arrays
// from malloc all start at the same offset in their pages (glibc maps them
// whole, page-aligned plus its header), so the element q of each of the
// loop's twenty-odd arrays falls in one set of the first-level cache, whose
// ways are fewer: the stores evict each other. On the EPYC of
// docs/performance.md that made the energy ledger's step 1.2 to 1.6 times as
// dear as a plain step; staggered, 1.05 to 1.1 (the figures are there).
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace regoseis::dem {

namespace detail {
/// `bytes` of memory at the next of 63 offsets (64, 128, ... bytes) within a
/// page; throws std::bad_alloc. Release with staggered_free.
void* staggered_allocate(std::size_t bytes);
void staggered_free(void* p) noexcept;
}  // namespace detail

template <class T>
struct StaggeredAllocator {
  using value_type = T;
  StaggeredAllocator() = default;
  template <class U>
  StaggeredAllocator(const StaggeredAllocator<U>& /*other*/) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(detail::staggered_allocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t /*n*/) noexcept { detail::staggered_free(p); }
  template <class U>
  bool operator==(const StaggeredAllocator<U>& /*other*/) const noexcept {
    return true;
  }
};

/// A per-pair (or per-grain) array of the force loop.
using PairArray = std::vector<double, StaggeredAllocator<double>>;

}  // namespace regoseis::dem
