// The pair loop: each listed pair's contact through the kernel's laws, one
// independent evaluation per pair in vector lanes, stored per pair. The loads
// through the grains' indices come first, a block at a time (pair_geometry.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "dem_core/contact_forces.hpp"
#include "dem_core/contact_history.hpp"
#include "dem_core/contact_kernel.hpp"
#include "dem_core/grain_kinematics.hpp"
#include "dem_core/neighbor_list.hpp"
#include "dem_core/pair_geometry.hpp"
#include "dem_core/vec3.hpp"

namespace regoseis::dem {
namespace detail {

/// The arrays the pair loop reads and writes, one restrict pointer each.
struct PairStreams {
  const GrainKinematics* __restrict kin;
  const std::int32_t* __restrict row;
  const std::int32_t* __restrict partner;
  const std::int8_t* __restrict shx;
  const std::int8_t* __restrict shy;
  const double* __restrict k_n;            // the normal law's pair constants
  const double* __restrict damp_base;
  const double* __restrict coh_plateau;    // the cohesion law's (cohesive kernels)
  const double* __restrict coh_inv_width;
  double* __restrict sx;                   // springs (frictional kernels)
  double* __restrict sy;
  double* __restrict sz;
  double* __restrict fx;                   // results (ContactForces)
  double* __restrict fy;
  double* __restrict fz;
  double* __restrict overlap;
  double* __restrict tix;
  double* __restrict tiy;
  double* __restrict tiz;
  double* __restrict tjx;
  double* __restrict tjy;
  double* __restrict tjz;
  double* __restrict damping_power;        // ledger kernels
  double* __restrict tangential_power;
};

/// Pair q's contact, from its geometry in slot l of the block g: the kernel's
/// laws and the stores; returns the overlap [m]. The laws' loop's body is this
/// one call. The laws return small structs, and a struct declared in the body
/// of an `omp simd` loop becomes a per-lane array that the vectoriser cannot
/// use (GCC 12: "not suitable for scatter store"; docs/performance.md): here,
/// outside the loop's body and inlined into it after OpenMP lowering, they are
/// plain values again. Written without branches (apart, sliding and the clamp
/// are selections, inside the laws too), so that the loop runs in vector
/// lanes. A pair apart produces zero force and clears its memory: a new
/// contact starts a new spring.
template <class K>
[[gnu::always_inline]] inline double pair_contact(const K k, const PairStreams s, const PairGeometry* __restrict g,
                                                  double dt, std::int32_t q, std::int32_t l) {
  const double dx = g->dx[l], dy = g->dy[l], dz = g->dz[l];
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double rsum = g->ri[l] + g->rj[l];
  const bool touching = r2 < rsum * rsum;
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const Vec3 n{dx * inv_r, dy * inv_r, dz * inv_r};  // unit normal from j to i
  const double xi = touching ? rsum - r : 0.0;
  // The dashpot and the spring act on the relative velocity now, predicted
  // to second order.
  const Vec3 du{g->dux[l], g->duy[l], g->duz[l]};
  const typename K::Normal::PairConstants law{s.k_n[q], s.damp_base[q]};
  const NormalContact fn = k.normal.evaluate(law, xi, dot(du, n));
  double fnet = fn.force;
  if constexpr (K::kCohesion) fnet -= k.cohesion.evaluate({s.coh_plateau[q], s.coh_inv_width[q]}, xi);
  Vec3 f = fnet * n;
  if constexpr (K::kLedger) s.damping_power[q] = fn.damping_power;
  if constexpr (K::kFriction) {
    const double ai = g->ri[l] - 0.5 * xi, aj = g->rj[l] - 0.5 * xi;  // centre to contact point
    // Slip velocity of the contact points: translation minus (a_i w_i + a_j w_j) x n.
    const Vec3 arm_spin{ai * g->wix[l] + aj * g->wjx[l], ai * g->wiy[l] + aj * g->wjy[l],
                        ai * g->wiz[l] + aj * g->wjz[l]};
    const Vec3 vc = du - cross(arm_spin, n);
    const Vec3 vt = vc - dot(vc, n) * n;
    const TangentialContact ft =
        k.tangential.evaluate(Vec3{s.sx[q], s.sy[q], s.sz[q]}, n, vt, law.k_n, fn, dt, touching);
    s.sx[q] = ft.spring.x;
    s.sy[q] = ft.spring.y;
    s.sz[q] = ft.spring.z;
    f += ft.force;
    // Torque of f_t at the contact point: -a_i n x f_t on i, -a_j n x f_t on j.
    const Vec3 c = cross(n, ft.force);
    s.tix[q] = -ai * c.x;
    s.tiy[q] = -ai * c.y;
    s.tiz[q] = -ai * c.z;
    s.tjx[q] = -aj * c.x;
    s.tjy[q] = -aj * c.y;
    s.tjz[q] = -aj * c.z;
    if constexpr (K::kLedger) s.tangential_power[q] = ft.power;
  }
  s.fx[q] = -f.x;
  s.fy[q] = -f.y;
  s.fz[q] = -f.z;
  s.overlap[q] = xi;
  return xi;
}

/// The arrays of the pair loop for `nl`, its memory `h`, its results `out`
/// (sized: size_outputs) and the grains' packed kinematics `kin`.
inline PairStreams pair_streams(const NeighborList& nl, ContactHistory& h, ContactForces& out,
                                const GrainKinematics* kin) {
  return PairStreams{kin,
                     nl.row.data(),
                     nl.partner.data(),
                     nl.shift_x.data(),
                     nl.shift_y.data(),
                     nl.k_n.data(),
                     nl.damp_base.data(),
                     nl.coh_plateau.data(),
                     nl.coh_inv_width.data(),
                     h.pairs.sx.data(),
                     h.pairs.sy.data(),
                     h.pairs.sz.data(),
                     out.fx.data(),
                     out.fy.data(),
                     out.fz.data(),
                     out.overlap.data(),
                     out.tix.data(),
                     out.tiy.data(),
                     out.tiz.data(),
                     out.tjx.data(),
                     out.tjy.data(),
                     out.tjz.data(),
                     out.damping_power.data(),
                     out.tangential_power.data()};
}

/// The pairs' topology and kinematics, the block's first pass reads
/// (gather_pair_geometry).
inline PairIndices pair_indices(const PairStreams& s) { return PairIndices{s.kin, s.row, s.partner, s.shx, s.shy}; }

/// (1) The pairs, in blocks of kPairBlock shared out among the team (an
/// orphaned worksharing loop; all of them outside a team). Each block in two
/// passes: its loads through the grains' indices (gather_pair_geometry, the
/// grains' records transposed four pairs at a time), then one independent
/// evaluation per pair (pair_contact) in vector lanes, eight pairs an
/// instruction (docs/performance.md). A pair's numbers do not depend on its
/// block or its lane. Raises `max_xi` [m], shared by the team, to the largest
/// overlap, once the team has passed a barrier. The laws' constants come by
/// value (registers in the loop).
template <class K>
void pair_loop(const K& k, const PairStreams& streams, double lx, double ly, double dt, std::int32_t npairs,
               double& max_xi) {
  const K laws = k;
  const PairStreams s = streams;
  const PairIndices indices = pair_indices(s);
  const std::int32_t nblocks = (npairs + kPairBlock - 1) / kPairBlock;
#pragma omp for schedule(static) reduction(max : max_xi) nowait
  for (std::int32_t b = 0; b < nblocks; ++b) {
    const std::int32_t q0 = b * kPairBlock;
    const std::int32_t m = std::min(kPairBlock, npairs - q0);
    PairGeometry block;
    gather_pair_geometry(indices, lx, ly, q0, m, block);
    const PairGeometry* __restrict g = &block;
    double block_max = 0.0;
#pragma omp simd reduction(max : block_max)
    for (std::int32_t l = 0; l < m; ++l) block_max = std::max(block_max, pair_contact(laws, s, g, dt, q0 + l, l));
    max_xi = std::max(max_xi, block_max);
  }
}

}  // namespace detail
}  // namespace regoseis::dem
