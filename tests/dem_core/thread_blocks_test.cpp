// The static split every loop of a step uses (dem_core/parallel.hpp): the
// threads' blocks are contiguous, in thread order, cover every item once and
// differ in size by one at most; outside a team the one thread has them all.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdint>
#include <vector>

#include "dem_core/parallel.hpp"

namespace regoseis::dem {
namespace {

std::vector<Block> blocks_in_a_team(int threads, std::int32_t n) {
  std::vector<Block> b(threads);
#pragma omp parallel num_threads(threads)
  {
    if (omp_get_num_threads() == threads) b[omp_get_thread_num()] = block_of(n);
  }
  return b;
}

TEST(ThreadBlocks, CoverEveryItemOnceInThreadOrder) {
  for (int threads : {1, 2, 3, 7})
    for (std::int32_t n : {0, 1, 2, 5, 1000, 21330}) {
      const std::vector<Block> b = blocks_in_a_team(threads, n);
      EXPECT_EQ(b.front().begin, 0);
      EXPECT_EQ(b.back().end, n) << threads << " threads, " << n << " items";
      for (int t = 0; t < threads; ++t) {
        EXPECT_LE(b[t].begin, b[t].end);
        if (t > 0) {
          EXPECT_EQ(b[t].begin, b[t - 1].end) << "thread " << t;
        }
        const std::int32_t size = b[t].end - b[t].begin;
        EXPECT_TRUE(size == n / threads || size == n / threads + 1) << "thread " << t << " has " << size;
      }
    }
}

TEST(ThreadBlocks, OneThreadOutsideATeamHasEverything) {
  const Block b = block_of(3600);
  EXPECT_EQ(b.begin, 0);
  EXPECT_EQ(b.end, 3600);
  EXPECT_TRUE(first_thread());
  EXPECT_TRUE(last_thread());
}

}  // namespace
}  // namespace regoseis::dem
