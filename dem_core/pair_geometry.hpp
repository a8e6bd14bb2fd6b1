// The pair loop's loads through the grains' indices, one block of pairs at a
// time: each pair's separation, radii, relative velocity and spins copied from
// the grains' packed kinematics into contiguous arrays, which the laws then
// read in vector lanes (pair_loop.hpp).
#pragma once

#include <cstdint>

#include "dem_core/grain_kinematics.hpp"

namespace regoseis::dem {

/// Pairs a block holds: 14 arrays of 128 doubles, 14 KiB, within the first
/// level cache between the two passes.
inline constexpr std::int32_t kPairBlock = 128;

/// A block of pairs' geometry, slot l for pair q0 + l.
struct PairGeometry {
  alignas(64) double dx[kPairBlock], dy[kPairBlock], dz[kPairBlock];  // x_i - (x_j + image) [m]
  alignas(64) double ri[kPairBlock], rj[kPairBlock];                  // radii [m]
  alignas(64) double dux[kPairBlock], duy[kPairBlock], duz[kPairBlock];  // u_i - u_j [m/s]
  alignas(64) double wix[kPairBlock], wiy[kPairBlock], wiz[kPairBlock];  // spins [rad/s]
  alignas(64) double wjx[kPairBlock], wjy[kPairBlock], wjz[kPairBlock];
};

/// The pairs' topology, as NeighborList holds it, and the grains' kinematics.
struct PairIndices {
  const GrainKinematics* __restrict kin;
  const std::int32_t* __restrict row;
  const std::int32_t* __restrict partner;
  const std::int8_t* __restrict shx;  // image of the partner: x_j + shx lx
  const std::int8_t* __restrict shy;
};

/// Fills slots [0, m) of `g` with pairs [q0, q0 + m), m <= kPairBlock, in a
/// periodic cell lx by ly [m] (slots up to the next multiple of 4 are
/// written too). Four pairs at a time: each grain's record loaded as three
/// rows of four doubles and transposed in registers. On the AVX-512 EPYC of
/// docs/performance.md that took this pass from 4.2 to 2.3 ns a pair against
/// twenty scalar loads and fourteen scalar stores a pair, which were
/// themselves faster than the vectoriser's gathers of the same loads.
void gather_pair_geometry(PairIndices pairs, double lx, double ly, std::int32_t q0, std::int32_t m,
                          PairGeometry& g);

}  // namespace regoseis::dem
