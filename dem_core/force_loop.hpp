// The force evaluation, written once and instantiated per contact kernel:
// (1) per pair: the law's force, stored for the partner and summed for the row
// grain; (2) per grain: the partner contributions gathered, body forces added;
// (3) per wall candidate: the wall contacts. No atomics and no reductions in
// floating point, so results do not depend on the number of threads.
#pragma once

#include <algorithm>
#include <cmath>

#include "dem_core/box.hpp"
#include "dem_core/contact_forces.hpp"
#include "dem_core/contact_history.hpp"
#include "dem_core/contact_kernel.hpp"
#include "dem_core/neighbor_list.hpp"
#include "dem_core/parallel.hpp"
#include "dem_core/particles.hpp"
#include "dem_core/vec3.hpp"

namespace regoseis::dem {

struct ForceInputs {
  double dt = 0;                   // step [s]; springs advance by v_t dt
  Vec3 gravity;                    // [m/s^2]
  double background_damping = 0;   // drag rate c [1/s]: F -= c m v (relaxation only)
};

/// Outcome a caller checks: the largest overlap seen [m].
struct ForceSummary {
  double max_overlap = 0;
};

namespace detail {

/// Contacts of grains with one flat wall (a sphere of infinite radius and mass:
/// R* = R_i, m* = m_i). `dir` = +1 for the bottom wall (normal +z, pointing
/// into the grains), -1 for the top wall.
template <class K>
double wall_contacts(const K& k, ParticleStore& p, const std::vector<std::int32_t>& cand,
                     ContactMemory& mem, WallForces& out, EnergyLedger& ledger, double wall_z,
                     double wall_v, double wall_u, double dir, double dt) {
  const auto nc = static_cast<std::int32_t>(cand.size());
  out.fx.resize(cand.size());
  out.fy.resize(cand.size());
  out.fz.resize(cand.size());
  out.overlap.resize(cand.size());
  double max_xi = 0;
#pragma omp parallel for schedule(static) reduction(max : max_xi) if (nc >= kMinParallelItems)
  for (std::int32_t c = 0; c < nc; ++c) {
    const std::int32_t i = cand[c];
    const double ri = p.radius[i];
    const double xi = ri - dir * (p.z[i] - wall_z);
    if (!(xi > 0)) {
      out.fx[c] = out.fy[c] = out.fz[c] = out.overlap[c] = 0;
      if constexpr (K::kFriction) mem.sx[i] = mem.sy[i] = mem.sz[i] = 0;
      if constexpr (K::kLedger) {
        mem.prev_fd[i] = 0;
        if constexpr (K::kFriction) mem.prev_ftx[i] = mem.prev_fty[i] = mem.prev_ftz[i] = 0;
      }
      continue;
    }
    max_xi = std::max(max_xi, xi);
    const Vec3 nrm{0, 0, dir};
    const double sq = std::sqrt(xi);
    const double kn = HertzNormal::stiffness(k.e_star, ri);
    const Vec3 vrel{p.vx[i], p.vy[i], p.vz[i] - wall_v};
    const double vn = dot(vrel, nrm);                 // half-step: the actual motion
    const double un = dir * (p.uz[i] - wall_u);       // predicted: for the dashpot
    const double fe = HertzNormal::force(kn, xi, sq);
    const double gamma = k.damping.coefficient(std::sqrt(p.mass[i] * kn), sq);
    const double fn = std::max(0.0, fe - gamma * un);  // the dashpot never pulls
    Vec3 f = fn * nrm;
    double w_damp = 0, w_tan = 0;
    if constexpr (K::kLedger) {
      const double fd = fn - fe;
      w_damp = 0.5 * dt * (fd + mem.prev_fd[i]) * vn;
      mem.prev_fd[i] = fd;
    }
    if constexpr (K::kFriction) {
      const double ai = ri - 0.5 * xi;
      const Vec3 wi{p.wx[i], p.wy[i], p.wz[i]};
      const Vec3 vc = vrel - cross(ai * wi, nrm);
      const Vec3 vt = vc - dot(vc, nrm) * nrm;
      Vec3 s{mem.sx[i], mem.sy[i], mem.sz[i]};
      const double kt = k.tangential.stiffness(kn, sq);
      const Vec3 ft = advance_tangential_spring(k.tangential, s, nrm, vt, kt,
                                                k.tangential.damping_ratio * gamma, fn, dt);
      mem.sx[i] = s.x;
      mem.sy[i] = s.y;
      mem.sz[i] = s.z;
      f += ft;
      const Vec3 torque = -ai * cross(nrm, ft);
      p.tx[i] += torque.x;
      p.ty[i] += torque.y;
      p.tz[i] += torque.z;
      if constexpr (K::kLedger) {
        const Vec3 prev{mem.prev_ftx[i], mem.prev_fty[i], mem.prev_ftz[i]};
        w_tan = 0.5 * dt * dot(ft + prev, vc);
        mem.prev_ftx[i] = ft.x;
        mem.prev_fty[i] = ft.y;
        mem.prev_ftz[i] = ft.z;
      }
    }
    p.fx[i] += f.x;
    p.fy[i] += f.y;
    p.fz[i] += f.z;
    out.fx[c] = f.x;
    out.fy[c] = f.y;
    out.fz[c] = f.z;
    out.overlap[c] = xi;
    if constexpr (K::kLedger) {
      ledger.normal_damping_work[i] += w_damp;
      ledger.tangential_work[i] += w_tan;
    }
  }
  return max_xi;
}

}  // namespace detail

/// Evaluates all forces and torques for the current positions and (half-step)
/// velocities, advancing the contact memory by one step `in.dt`. Also updates
/// the top wall's grain force. Contract: `nl` was built for the current order of
/// `p`; memory arrays are sized for `nl` and `p`.
template <class K>
ForceSummary compute_forces(const K& k, ParticleStore& p, const NeighborList& nl, ContactHistory& h,
                            ContactForces& out, EnergyLedger& ledger, Domain& d, const ForceInputs& in) {
  const auto n = static_cast<std::int32_t>(p.size());
  const std::size_t np = nl.pairs();
  out.fx.resize(np);
  out.fy.resize(np);
  out.fz.resize(np);
  out.overlap.resize(np);
  if constexpr (K::kFriction) {
    out.tx.resize(np);
    out.ty.resize(np);
    out.tz.resize(np);
  }

  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
  const double* __restrict wx = p.wx.data();
  const double* __restrict wy = p.wy.data();
  const double* __restrict wz = p.wz.data();
  const double* __restrict ux = p.ux.data();
  const double* __restrict uy = p.uy.data();
  const double* __restrict uz = p.uz.data();
  const double* __restrict rad = p.radius.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  double* __restrict tx = p.tx.data();
  double* __restrict ty = p.ty.data();
  double* __restrict tz = p.tz.data();
  const std::int32_t* __restrict off = nl.offsets.data();
  const std::int32_t* __restrict partner = nl.partner.data();
  const std::int8_t* __restrict shx = nl.shift_x.data();
  const std::int8_t* __restrict shy = nl.shift_y.data();
  const double* __restrict k_n = nl.k_n.data();
  const double* __restrict damp_base = nl.damp_base.data();
  const double* __restrict coh_f = nl.coh_plateau.data();
  const double* __restrict coh_iw = nl.coh_inv_width.data();
  double* __restrict ofx = out.fx.data();
  double* __restrict ofy = out.fy.data();
  double* __restrict ofz = out.fz.data();
  double* __restrict otx = out.tx.data();
  double* __restrict oty = out.ty.data();
  double* __restrict otz = out.tz.data();
  double* __restrict ovl = out.overlap.data();
  double* __restrict hsx = h.pairs.sx.data();
  double* __restrict hsy = h.pairs.sy.data();
  double* __restrict hsz = h.pairs.sz.data();
  double* __restrict hfd = h.pairs.prev_fd.data();
  double* __restrict hftx = h.pairs.prev_ftx.data();
  double* __restrict hfty = h.pairs.prev_fty.data();
  double* __restrict hftz = h.pairs.prev_ftz.data();
  double* __restrict led_d = ledger.normal_damping_work.data();
  double* __restrict led_t = ledger.tangential_work.data();
  const double lx = d.lx, ly = d.ly, dt = in.dt;
  const double alpha_check = k.damping.alpha;
  (void)alpha_check;

  double max_xi = 0;

  // (1) Pairs. Row i is owned by one thread; partner contributions go to the
  // pair's own slots, never to another grain's accumulator.
#pragma omp parallel for schedule(static) reduction(max : max_xi) if (n >= kMinParallelItems)
  for (std::int32_t i = 0; i < n; ++i) {
    const double xi0 = x[i], yi0 = y[i], zi0 = z[i], ri = rad[i];
    const Vec3 vi{vx[i], vy[i], vz[i]};
    const Vec3 ui{ux[i], uy[i], uz[i]};
    [[maybe_unused]] const Vec3 wi{wx[i], wy[i], wz[i]};
    Vec3 F{}, T{};
    [[maybe_unused]] double w_damp = 0, w_tan = 0;
    for (std::int32_t q = off[i]; q < off[i + 1]; ++q) {
      const std::int32_t j = partner[q];
      // Image first, then the difference: near the seam both terms are small,
      // so wrapping a grain (x -> x - L, exact) leaves dx bit-identical.
      const double dx = xi0 - (x[j] + shx[q] * lx);
      const double dy = yi0 - (y[j] + shy[q] * ly);
      const double dz = zi0 - z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double rsum = ri + rad[j];
      if (r2 >= rsum * rsum) {
        // Apart: the contact's memory ends with it (a new contact starts a new spring).
        ofx[q] = ofy[q] = ofz[q] = ovl[q] = 0;
        if constexpr (K::kFriction) {
          otx[q] = oty[q] = otz[q] = 0;
          hsx[q] = hsy[q] = hsz[q] = 0;
        }
        if constexpr (K::kLedger) {
          hfd[q] = 0;
          if constexpr (K::kFriction) hftx[q] = hfty[q] = hftz[q] = 0;
        }
        continue;
      }
      const double r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      const Vec3 nrm{dx * inv_r, dy * inv_r, dz * inv_r};  // unit normal from j to i
      const double xi = rsum - r;
      const double sq = std::sqrt(xi);
      max_xi = std::max(max_xi, xi);
      const Vec3 vrel{vi.x - vx[j], vi.y - vy[j], vi.z - vz[j]};
      const double vn = dot(vrel, nrm);  // = -dxi/dt over the last step (half-step velocities)
      // The dashpot acts on the relative speed now, predicted to second order.
      const double un = (ui.x - ux[j]) * nrm.x + (ui.y - uy[j]) * nrm.y + (ui.z - uz[j]) * nrm.z;
      const double fe = HertzNormal::force(k_n[q], xi, sq);
      const double gamma = k.damping.coefficient(damp_base[q], sq);
      const double fn = std::max(0.0, fe - gamma * un);  // clamp: the dashpot never pulls
      double fnet = fn;
      if constexpr (K::kCohesion) fnet -= K::Cohesion::force(coh_f[q], coh_iw[q], xi);
      Vec3 f = fnet * nrm;
      if constexpr (K::kLedger) {
        // Trapezoidal work over the last step: the displacement was dt v(n-1/2)
        // and the force went linearly from its previous value to this one.
        const double fd = fn - fe;
        w_damp += 0.5 * dt * (fd + hfd[q]) * vn;
        hfd[q] = fd;
      }
      if constexpr (K::kFriction) {
        const Vec3 wj{wx[j], wy[j], wz[j]};
        const double ai = ri - 0.5 * xi, aj = rad[j] - 0.5 * xi;  // centre to contact point
        const Vec3 vc = vrel - cross(ai * wi + aj * wj, nrm);     // contact-point slip velocity
        const Vec3 vt = vc - dot(vc, nrm) * nrm;
        Vec3 s{hsx[q], hsy[q], hsz[q]};
        const double kt = k.tangential.stiffness(k_n[q], sq);
        const Vec3 ft = advance_tangential_spring(k.tangential, s, nrm, vt, kt,
                                                  k.tangential.damping_ratio * gamma, fn, dt);
        hsx[q] = s.x;
        hsy[q] = s.y;
        hsz[q] = s.z;
        f += ft;
        // Torque of f_t at the contact point: -a_i n x f_t on i, -a_j n x f_t on j.
        const Vec3 c = cross(nrm, ft);
        T -= ai * c;
        otx[q] = -aj * c.x;
        oty[q] = -aj * c.y;
        otz[q] = -aj * c.z;
        if constexpr (K::kLedger) {
          w_tan += 0.5 * dt * ((ft.x + hftx[q]) * vc.x + (ft.y + hfty[q]) * vc.y + (ft.z + hftz[q]) * vc.z);
          hftx[q] = ft.x;
          hfty[q] = ft.y;
          hftz[q] = ft.z;
        }
      }
      F += f;
      ofx[q] = -f.x;
      ofy[q] = -f.y;
      ofz[q] = -f.z;
      ovl[q] = xi;
    }
    fx[i] = F.x;
    fy[i] = F.y;
    fz[i] = F.z;
    tx[i] = T.x;
    ty[i] = T.y;
    tz[i] = T.z;
    if constexpr (K::kLedger) {
      led_d[i] += w_damp;
      led_t[i] += w_tan;
    }
  }

  // (2) Gather partner contributions in a fixed order; add body forces.
  const std::int32_t* __restrict ioff = nl.incoming_offsets.data();
  const std::int32_t* __restrict inc = nl.incoming.data();
  const double* __restrict mass = p.mass.data();
  const Vec3 g = in.gravity;
  const double drag = in.background_damping;
  double* __restrict led_b = ledger.background_work.data();
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
  for (std::int32_t i = 0; i < n; ++i) {
    Vec3 F{fx[i], fy[i], fz[i]};
    for (std::int32_t r = ioff[i]; r < ioff[i + 1]; ++r) {
      const std::int32_t q = inc[r];
      F.x += ofx[q];
      F.y += ofy[q];
      F.z += ofz[q];
    }
    if constexpr (K::kFriction) {
      Vec3 T{tx[i], ty[i], tz[i]};
      for (std::int32_t r = ioff[i]; r < ioff[i + 1]; ++r) {
        const std::int32_t q = inc[r];
        T.x += otx[q];
        T.y += oty[q];
        T.z += otz[q];
      }
      tx[i] = T.x;
      ty[i] = T.y;
      tz[i] = T.z;
    }
    F += mass[i] * g;
    if (drag > 0) {
      const Vec3 v{vx[i], vy[i], vz[i]};
      F -= (drag * mass[i]) * v;
      if constexpr (K::kLedger) led_b[i] -= drag * mass[i] * norm2(v) * dt;
    }
    fx[i] = F.x;
    fy[i] = F.y;
    fz[i] = F.z;
  }

  // (3) Walls.
  max_xi = std::max(max_xi, detail::wall_contacts(k, p, nl.bottom_candidates, h.walls[kBottom],
                                                  out.walls[kBottom], ledger, d.bottom_z, 0.0, 0.0, 1.0, dt));
  if (d.has_top()) {
    max_xi = std::max(max_xi, detail::wall_contacts(k, p, nl.top_candidates, h.walls[kTop], out.walls[kTop],
                                                    ledger, d.top.z, d.top.v, d.top.v_predicted, -1.0, dt));
    double up = 0;  // serial sum: same order whatever the thread count
    for (double f : out.walls[kTop].fz) up -= f;
    d.top.grain_force_n = up;
  } else {
    out.walls[kTop].fx.clear();
    out.walls[kTop].fy.clear();
    out.walls[kTop].fz.clear();
    out.walls[kTop].overlap.clear();
    d.top.grain_force_n = 0;
  }
  return ForceSummary{max_xi};
}

}  // namespace regoseis::dem
