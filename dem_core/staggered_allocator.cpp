#include "dem_core/staggered_allocator.hpp"

#include <atomic>
#include <cstdint>
#include <cstdlib>

namespace regoseis::dem::detail {

namespace {
constexpr std::size_t kPage = 4096, kLine = 64, kOffsets = kPage / kLine - 1;
std::atomic<std::size_t> next_offset{0};
}  // namespace

void* staggered_allocate(std::size_t bytes) {
  const std::size_t offset = kLine * (1 + next_offset.fetch_add(1, std::memory_order_relaxed) % kOffsets);
  const std::size_t total = (offset + bytes + kPage - 1) / kPage * kPage;
  void* raw = std::aligned_alloc(kPage, total);
  if (raw == nullptr) throw std::bad_alloc();
  auto* p = static_cast<unsigned char*>(raw) + offset;
  reinterpret_cast<void**>(p)[-1] = raw;  // the block's start, in the offset's first bytes
  return p;
}

void staggered_free(void* p) noexcept {
  if (p != nullptr) std::free(static_cast<void**>(p)[-1]);
}

}  // namespace regoseis::dem::detail
