// How loops are shared among threads. Results never depend on the thread count
// (no floating-point reductions), so this is purely a speed decision.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace regoseis::dem {

/// Below a thousand items a parallel region costs more than it saves.
inline constexpr int kMinParallelItems = 1024;

/// Whether a loop, or a step's team of loops, over `items` is worth a team.
inline bool worth_a_team(std::size_t items) { return items >= static_cast<std::size_t>(kMinParallelItems); }

/// This thread's share of items [0, n) in a static split among the threads of
/// the enclosing parallel region (all of them outside one): contiguous blocks
/// in thread order, the first n mod T threads one item more. A step's loops
/// over grains all use it, so each thread finds in its own cache the grains it
/// drifted and gathered the step before.
struct Block {
  std::int32_t begin = 0, end = 0;
};
inline Block block_of(std::int32_t n) {
  const int t = omp_get_thread_num(), nt = omp_get_num_threads();
  const std::int32_t base = n / nt, extra = n % nt;
  const std::int32_t begin = t * base + std::min<std::int32_t>(t, extra);
  return Block{begin, begin + base + (t < extra ? 1 : 0)};
}

/// Whether this thread is the first, or the last, of the enclosing region's
/// team (the one thread outside a region is both): grains are sorted by cell
/// with height slowest, so the first holds the bottom layer and the last the top.
inline bool first_thread() { return omp_get_thread_num() == 0; }
inline bool last_thread() { return omp_get_thread_num() == omp_get_num_threads() - 1; }

}  // namespace regoseis::dem
