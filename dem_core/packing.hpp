// Initial grain arrangements: a hexagonal close-packed lattice that tiles the
// periodic cell exactly, random non-overlapping insertion, and a straight chain.
// Geometry only: settling them is the caller's protocol.
#pragma once

#include <cstdint>

#include "dem_core/particles.hpp"
#include "dem_core/random.hpp"

namespace regoseis::dem {

/// An HCP lattice of equal spheres with (0001) planes horizontal and ABAB
/// stacking. In-plane: nx sites along x spaced a, ny rows along y spaced
/// a sqrt(3)/2 (ny even, so the row offset is periodic); layers spaced
/// a sqrt(2/3). The periodic cell is nx a by ny a sqrt(3)/2 exactly. With
/// a = diameter every neighbour touches with zero overlap; a < d compresses.
struct HcpLattice {
  ParticleStore grains;
  double lx = 0, ly = 0;  // periodic cell [m]
  double top_z = 0;       // top of the highest sphere [m]
  double layer_spacing = 0;
};
HcpLattice hcp_lattice(int nx, int ny, int layers, double diameter, double spacing, double bottom_gap,
                       double density_kg_m3);

/// Random sequential insertion of `count` non-overlapping spheres with
/// diameters uniform in [d_min, d_max], in the box [0,lx) x [0,ly) x
/// [z_bottom, z_bottom + height], periodic in x and y. Throws ConfigError when
/// the grains do not fit (after many attempts).
ParticleStore random_insertion(int count, double d_min, double d_max, double lx, double ly,
                               double z_bottom, double height, double density_kg_m3, Rng& rng);

/// A dense random packing by geometric overlap removal (a Jodrey-Tory-type
/// relaxation, no dynamics): `count` spheres with diameters uniform in
/// [d_min, d_max] are dropped at random into the box [0,lx) x [0,ly) x
/// [z_bottom, z_top], then every overlapping pair (and grain-wall overlap) is
/// pushed apart along its normal, all at once, until no overlap exceeds
/// `tolerance` times the smaller radius. Dense (packing fractions up to about
/// 0.6 converge) and cheap: O(N) per sweep. Throws ConfigError when it does not
/// converge (too dense).
ParticleStore relaxed_random_packing(int count, double d_min, double d_max, double lx, double ly,
                                     double z_bottom, double z_top, double density_kg_m3, double tolerance,
                                     Rng& rng);

/// `count` equal spheres of radius r along z, centres `spacing` apart from
/// z = z_first, at (x0, y0).
ParticleStore vertical_chain(int count, double radius, double spacing, double x0, double y0, double z_first,
                             double density_kg_m3);

}  // namespace regoseis::dem
