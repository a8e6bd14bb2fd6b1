// Who can touch whom: a cell list bins grains, and a Verlet half list keeps every
// pair closer than R_i + R_j + skin, rebuilt when some grain (or a wall) has moved
// more than skin/2 since the last build. Grains are re-sorted by cell at each
// build so that neighbours sit close in memory.
#pragma once

#include <cstdint>
#include <vector>

#include "dem_core/box.hpp"
#include "dem_core/particles.hpp"
#include "dem_core/staggered_allocator.hpp"

namespace regoseis::dem {

struct NeighborSettings {
  double skin_m = 0;  // Verlet skin [m], > 0
};

/// The half list in compressed rows: pairs (i, partner[q]) for q in
/// [offsets[i], offsets[i+1]), each unordered pair once, partner index > i.
/// Partner j is seen through the periodic image x_j + shift_x lx, y_j + shift_y ly.
/// Per-pair constants of the contact law sit beside the topology.
struct NeighborList {
  std::vector<std::int32_t> offsets;   // N + 1
  std::vector<std::int32_t> partner;   // j for each pair
  std::vector<std::int32_t> row;       // i for each pair (the row it belongs to)
  std::vector<std::int8_t> shift_x, shift_y;  // image of j, -1, 0 or 1
  std::vector<std::int32_t> incoming_offsets;  // N + 1: pairs in which a grain is j
  std::vector<std::int32_t> incoming;          // pair indices, grouped by j
  // The laws' per-pair constants, as their pair_constants() give them
  // (fill_pair_constants): the normal law's two, for Hertz + Tsuji
  PairArray k_n;        // (4/3) E* sqrt(R*) [N m^-3/2]
  PairArray damp_base;  // sqrt(m* k_n) [kg m^-1/4 s^-1]
  PairArray coh_plateau, coh_inv_width;  // the cohesion law's F_c [N] and 1/w [1/m] (cohesive runs)
  std::vector<std::int32_t> bottom_candidates, top_candidates;  // grains that may touch a wall
  std::vector<std::int32_t> bottom_slot, top_slot;  // per grain: index into the candidates, or -1
  std::vector<double> ref_x, ref_y, ref_z;  // positions at the build
  double ref_top_z = 0;                     // top wall height at the build
  std::int64_t builds = 0;

  std::size_t pairs() const { return partner.size(); }
};

/// Largest radius and the cutoff 2 R_max + skin that sizes the cells.
double neighbor_cutoff(const ParticleStore& p, const NeighborSettings& s);

/// Sorts grains by cell (returns the permutation applied: new k <- old order[k])
/// after wrapping x and y into the cell. Throws ConfigError when the periodic
/// cell is narrower than three cutoffs (each pair must have one image only).
std::vector<std::int32_t> sort_by_cell(ParticleStore& p, const Domain& d, const NeighborSettings& s);

/// Builds the pair topology, the wall candidates and the reference positions for
/// grains already sorted by sort_by_cell. Per-pair law constants are filled
/// afterwards by fill_pair_constants (contact_kernel.hpp). Deterministic and
/// independent of the thread count.
void build_pairs(const ParticleStore& p, const Domain& d, const NeighborSettings& s,
                 NeighborList& out);

}  // namespace regoseis::dem
