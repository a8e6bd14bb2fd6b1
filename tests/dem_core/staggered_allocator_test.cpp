// The force loop's arrays start on different sets of the first-level cache
// (dem_core/staggered_allocator.hpp), whatever their size, and behave as
// vectors.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <set>
#include <vector>

#include "dem_core/staggered_allocator.hpp"

namespace regoseis::dem {
namespace {

TEST(StaggeredAllocator, ConsecutiveArraysOfOneSizeStartAtDifferentOffsetsInTheirPages) {
  for (std::size_t n : {std::size_t{21330}, std::size_t{1} << 16, std::size_t{100}}) {
    std::vector<PairArray> arrays(24);
    std::set<std::uintptr_t> offsets;
    for (auto& a : arrays) {
      a.resize(n);
      const auto address = reinterpret_cast<std::uintptr_t>(a.data());
      EXPECT_EQ(address % 64, 0u) << "a cache line's start";
      offsets.insert(address % 4096);
    }
    EXPECT_EQ(offsets.size(), arrays.size()) << n << " doubles: each array its own offset in a page";
  }
}

TEST(StaggeredAllocator, ArraysKeepTheirValuesThroughGrowthAndCopies) {
  PairArray a(1000);
  std::iota(a.begin(), a.end(), 0.5);
  a.resize(300000, -1.0);  // reallocates
  const PairArray b = a;
  ASSERT_EQ(b.size(), 300000u);
  for (std::size_t k = 0; k < 1000; ++k) EXPECT_EQ(b[k], 0.5 + static_cast<double>(k));
  EXPECT_EQ(b.back(), -1.0);
}

}  // namespace
}  // namespace regoseis::dem
