// The memory of contacts: the tangential spring of every touching pair and wall
// contact (the energy ledger keeps its own, per grain: contact_forces.hpp).
// Pair entries are aligned with the NeighborList; at each rebuild they are carried
// over by grain identity, so history survives rebuilds, re-sorting and wrap-around.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dem_core/neighbor_list.hpp"
#include "dem_core/particles.hpp"
#include "dem_core/staggered_allocator.hpp"

namespace regoseis::dem {

/// Per-pair (or per-grain, for walls) memory. The spring s is the tangential
/// displacement of grain i relative to its partner since the contact began [m]
/// (frictional runs; empty otherwise).
struct ContactMemory {
  PairArray sx, sy, sz;

  void resize(std::size_t n, bool friction);
  std::size_t size() const { return sx.size(); }
  bool active(std::size_t k) const;  // some memory is non-zero

  template <class F>
  void for_each_array(F&& f) {
    f(sx); f(sy); f(sz);
  }
};

enum Wall : int { kBottom = 0, kTop = 1 };

struct ContactHistory {
  ContactMemory pairs;                 // aligned with NeighborList pairs
  std::array<ContactMemory, 2> walls;  // aligned with ParticleStore grains

  /// Applies a grain permutation (from sort_by_cell) to the per-grain wall memory.
  void permute_grains(const std::vector<std::int32_t>& order);
};

/// Carries pair memory from the list `old_list` (whose grains had ids
/// `old_ids`, i.e. before re-sorting) to `new_list` over the grains of `p`.
/// A pair keeps its memory if both grains are still listed together; the sign
/// of the vectors follows the pair's orientation (i, j) in the new list.
void transfer_pair_memory(const std::vector<std::int64_t>& old_ids, const NeighborList& old_list,
                          const ContactMemory& old_memory, const ParticleStore& p,
                          const NeighborList& new_list, ContactMemory& new_memory, bool friction);

}  // namespace regoseis::dem
