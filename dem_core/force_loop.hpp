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

/// The per-grain quantities the pair loop reads for a partner, packed so that a
/// partner costs two or three cache lines instead of a dozen scattered ones.
/// The canonical state stays in ParticleStore's arrays; this hot copy is
/// refreshed at each evaluation.
///
/// Velocities are predicted to the time of the evaluation, u = v(n+1/2) +
/// (dt/2) F(n)/m (likewise the spin): the dashpots and the tangential spring
/// act on the relative velocity *now*. With the half-step velocity they lag by
/// dt/2, which over-damps (e = 0.1 came out 4-6% low at dt = t_c/50). The
/// spring then integrates u dt instead of the displacement v(n+1/2) dt; the
/// two differ by (dt/2) dv over a contact's life, a bounded offset, not a
/// drift. The energy ledger books the power of the forces on these same
/// velocities (EnergyLedger), so it gathers nothing more.
struct alignas(32) GrainKinematics {
  double x, y, z, radius;
  double ux, uy, uz, pad0;     // predicted velocity [m/s]
  double uwx, uwy, uwz, pad1;  // predicted spin [rad/s]
};

/// Scratch memory of the force loop, kept between steps to avoid allocation.
struct ForceWorkspace {
  std::vector<GrainKinematics> kin;
  bool packed = false;  // kin holds the current state (the integrator packs while it drifts)
};

/// The hot copy of grain i for a step of dt: F and torque still hold the
/// previous evaluation, the predictor's slope.
inline GrainKinematics kinematics_of(const ParticleStore& p, std::size_t i, double dt) {
  const double a = 0.5 * dt * p.inv_mass[i], b = 0.5 * dt * p.inv_inertia[i];
  return GrainKinematics{p.x[i], p.y[i], p.z[i], p.radius[i],
                         p.vx[i] + a * p.fx[i], p.vy[i] + a * p.fy[i], p.vz[i] + a * p.fz[i], 0.0,
                         p.wx[i] + b * p.tx[i], p.wy[i] + b * p.ty[i], p.wz[i] + b * p.tz[i], 0.0};
}

inline void pack_kinematics(const ParticleStore& p, double dt, ForceWorkspace& ws) {
  const auto n = static_cast<std::int32_t>(p.size());
  ws.kin.resize(p.size());
  GrainKinematics* __restrict kin = ws.kin.data();
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
  for (std::int32_t i = 0; i < n; ++i) kin[i] = kinematics_of(p, i, dt);
  ws.packed = true;
}

struct ForceInputs {
  double dt = 0;                   // step [s]; springs advance by v_t dt
  Vec3 gravity;                    // [m/s^2]
  double background_damping = 0;   // drag rate c [1/s]: F -= c m v (relaxation only)
  double kick = 0;                 // closing half kick to apply with the new forces [s]; dt/2 in a step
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
double wall_contacts(const K& k, const ParticleStore& p, const GrainKinematics* kin,
                     const std::vector<std::int32_t>& cand, ContactMemory& mem, WallForces& out,
                     double wall_z, double wall_u, double dir, double dt) {
  const auto nc = static_cast<std::int32_t>(cand.size());
  for (auto* v : {&out.fx, &out.fy, &out.fz, &out.tx, &out.ty, &out.tz, &out.overlap}) v->assign(cand.size(), 0.0);
  if constexpr (K::kLedger) {
    out.damping_power.assign(cand.size(), 0.0);
    out.tangential_power.assign(cand.size(), 0.0);
  }
  double max_xi = 0;
#pragma omp parallel for schedule(static) reduction(max : max_xi) if (nc >= kMinParallelWallItems)
  for (std::int32_t c = 0; c < nc; ++c) {
    const std::int32_t i = cand[c];
    const double ri = p.radius[i];
    const GrainKinematics& g = kin[i];
    const double xi = ri - dir * (g.z - wall_z);
    if (!(xi > 0)) {
      if constexpr (K::kFriction) mem.sx[i] = mem.sy[i] = mem.sz[i] = 0;
      continue;
    }
    max_xi = std::max(max_xi, xi);
    const Vec3 nrm{0, 0, dir};
    const double sq = std::sqrt(xi);
    const double kn = HertzNormal::stiffness(k.e_star, ri);
    // Velocities predicted to now drive the forces and give their power (see
    // GrainKinematics); the wall moves at its own predicted velocity.
    const Vec3 urel{g.ux, g.uy, g.uz - wall_u};
    const double un = dot(urel, nrm);
    const double fe = HertzNormal::force(kn, xi, sq);
    const double gamma = k.damping.coefficient(std::sqrt(p.mass[i] * kn), sq);
    const double fn = std::max(0.0, fe - gamma * un);  // the dashpot never pulls
    Vec3 f = fn * nrm;
    if constexpr (K::kLedger) out.damping_power[c] = (fn - fe) * un;
    if constexpr (K::kFriction) {
      const double ai = ri - 0.5 * xi;
      const Vec3 uc = urel - cross(ai * Vec3{g.uwx, g.uwy, g.uwz}, nrm);
      const Vec3 vt = uc - dot(uc, nrm) * nrm;
      Vec3 s{mem.sx[i], mem.sy[i], mem.sz[i]};
      const double kt = k.tangential.stiffness(kn, sq);
      const Vec3 ft = advance_tangential_spring(k.tangential, s, nrm, vt, kt,
                                                k.tangential.damping_ratio * gamma, fn, dt);
      mem.sx[i] = s.x;
      mem.sy[i] = s.y;
      mem.sz[i] = s.z;
      f += ft;
      const Vec3 torque = -ai * cross(nrm, ft);
      out.tx[c] = torque.x;
      out.ty[c] = torque.y;
      out.tz[c] = torque.z;
      if constexpr (K::kLedger) out.tangential_power[c] = dot(ft, vt);  // f_t is tangential: f_t.v_c = f_t.v_t
    }
    out.fx[c] = f.x;
    out.fy[c] = f.y;
    out.fz[c] = f.z;
    out.overlap[c] = xi;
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
                            ContactForces& out, EnergyLedger& ledger, Domain& d, const ForceInputs& in,
                            ForceWorkspace& ws) {
  const auto n = static_cast<std::int32_t>(p.size());
  if (!ws.packed) pack_kinematics(p, in.dt, ws);
  ws.packed = false;  // a new step's motion invalidates it
  const GrainKinematics* __restrict kin = ws.kin.data();
  const std::size_t np = nl.pairs();
  out.fx.resize(np);
  out.fy.resize(np);
  out.fz.resize(np);
  out.overlap.resize(np);
  if constexpr (K::kFriction) {
    for (auto* v : {&out.tix, &out.tiy, &out.tiz, &out.tjx, &out.tjy, &out.tjz}) v->resize(np);
  }
  if constexpr (K::kLedger) {
    out.damping_power.resize(np);
    out.tangential_power.resize(np);
  }

  const std::int32_t* __restrict row = nl.row.data();
  const std::int32_t* __restrict partner = nl.partner.data();
  const std::int8_t* __restrict shx = nl.shift_x.data();
  const std::int8_t* __restrict shy = nl.shift_y.data();
  const double* __restrict k_n = nl.k_n.data();
  const double* __restrict damp_base = nl.damp_base.data();
  [[maybe_unused]] const double* __restrict coh_f = nl.coh_plateau.data();
  [[maybe_unused]] const double* __restrict coh_iw = nl.coh_inv_width.data();
  double* __restrict ofx = out.fx.data();
  double* __restrict ofy = out.fy.data();
  double* __restrict ofz = out.fz.data();
  double* __restrict ovl = out.overlap.data();
  [[maybe_unused]] double* __restrict otix = out.tix.data();
  [[maybe_unused]] double* __restrict otiy = out.tiy.data();
  [[maybe_unused]] double* __restrict otiz = out.tiz.data();
  [[maybe_unused]] double* __restrict otjx = out.tjx.data();
  [[maybe_unused]] double* __restrict otjy = out.tjy.data();
  [[maybe_unused]] double* __restrict otjz = out.tjz.data();
  [[maybe_unused]] double* __restrict opd = out.damping_power.data();
  [[maybe_unused]] double* __restrict opt = out.tangential_power.data();
  [[maybe_unused]] double* __restrict hsx = h.pairs.sx.data();
  [[maybe_unused]] double* __restrict hsy = h.pairs.sy.data();
  [[maybe_unused]] double* __restrict hsz = h.pairs.sz.data();
  const double lx = d.lx, ly = d.ly, dt = in.dt;
  const double alpha = k.damping.alpha;
  [[maybe_unused]] const double mu = [&] {
    if constexpr (K::kFriction) return k.tangential.mu;
    return 0.0;
  }();
  [[maybe_unused]] const double t_damp = [&] {
    if constexpr (K::kFriction) return k.tangential.damping_ratio;
    return 0.0;
  }();
  const auto npairs = static_cast<std::int32_t>(np);
  double max_xi = 0;

  // (1) Pairs: one independent evaluation per pair, written without branches
  // (apart, sliding and the clamp are selections) so that the compiler runs
  // it in vector lanes (four pairs an instruction with GCC 12's 256-bit
  // vectors on AVX-512; docs/performance.md). A pair apart produces zero force
  // and clears its memory: a new contact starts a new spring.
#pragma omp parallel for simd schedule(static) reduction(max : max_xi) if (npairs >= kMinParallelItems)
  for (std::int32_t q = 0; q < npairs; ++q) {
    const GrainKinematics& gi = kin[row[q]];
    const GrainKinematics& gj = kin[partner[q]];
    // Image first, then the difference: near the seam both terms are small,
    // so wrapping a grain (x -> x - L, exact) leaves dx bit-identical.
    const double dx = gi.x - (gj.x + shx[q] * lx);
    const double dy = gi.y - (gj.y + shy[q] * ly);
    const double dz = gi.z - gj.z;
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double rsum = gi.radius + gj.radius;
    const bool touching = r2 < rsum * rsum;
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / r;
    const double nx = dx * inv_r, ny = dy * inv_r, nz = dz * inv_r;  // unit normal from j to i
    const double xi = touching ? rsum - r : 0.0;
    const double sq = std::sqrt(xi);
    max_xi = std::max(max_xi, xi);
    // The dashpot acts on the relative speed now, predicted to second order.
    const double un = (gi.ux - gj.ux) * nx + (gi.uy - gj.uy) * ny + (gi.uz - gj.uz) * nz;
    const double fe = HertzNormal::force(k_n[q], xi, sq);
    const double gamma = alpha * damp_base[q] * std::sqrt(sq);  // TsujiDamping::coefficient
    const double fn = std::max(0.0, fe - gamma * un);         // clamp: the dashpot never pulls
    double fnet = fn;
    if constexpr (K::kCohesion) fnet -= K::Cohesion::force(coh_f[q], coh_iw[q], xi);
    double fx_ = fnet * nx, fy_ = fnet * ny, fz_ = fnet * nz;
    // The dashpot's power on the pair, f_d u_n = -gamma u_n^2 (or -f_e u_n
    // where clamped): never positive. The ledger integrates it per grain.
    if constexpr (K::kLedger) opd[q] = (fn - fe) * un;
    if constexpr (K::kFriction) {
      // advance_tangential_spring (laws/tangential_spring.hpp), spelled out
      // with selections in place of its branches.
      const double ai = gi.radius - 0.5 * xi, aj = gj.radius - 0.5 * xi;  // centre to contact point
      // Slip velocity of the contact points: translation minus (a_i w_i + a_j w_j) x n.
      const double ox = ai * gi.uwx + aj * gj.uwx, oy = ai * gi.uwy + aj * gj.uwy, oz = ai * gi.uwz + aj * gj.uwz;
      const double vcx = (gi.ux - gj.ux) - (oy * nz - oz * ny);
      const double vcy = (gi.uy - gj.uy) - (oz * nx - ox * nz);
      const double vcz = (gi.uz - gj.uz) - (ox * ny - oy * nx);
      const double vcn = vcx * nx + vcy * ny + vcz * nz;
      const double vtx = vcx - vcn * nx, vty = vcy - vcn * ny, vtz = vcz - vcn * nz;
      double sx = hsx[q], sy = hsy[q], sz = hsz[q];
      const double sn = sx * nx + sy * ny + sz * nz;
      const double s2 = sx * sx + sy * sy + sz * sz;
      const double turn = 1.0 + 0.5 * sn * sn / std::max(s2, 1e-300);  // keep |s| as the frame turns
      sx = turn * (sx - sn * nx) + dt * vtx;
      sy = turn * (sy - sn * ny) + dt * vty;
      sz = turn * (sz - sn * nz) + dt * vtz;
      const double kt = k.tangential.stiffness(k_n[q], sq), gt = t_damp * gamma;
      double ftx = -kt * sx - gt * vtx, fty = -kt * sy - gt * vty, ftz = -kt * sz - gt * vtz;
      const double f2 = ftx * ftx + fty * fty + ftz * ftz, limit = mu * fn;
      const bool slide = f2 > limit * limit;
      const double scale = slide ? limit / std::sqrt(std::max(f2, 1e-300)) : 1.0;
      ftx *= scale;
      fty *= scale;
      ftz *= scale;
      // Sliding: the spring holds only the stretch that gives the limit force.
      const double inv_kt = kt > 0.0 ? 1.0 / kt : 0.0;
      sx = slide ? -(ftx + gt * vtx) * inv_kt : sx;
      sy = slide ? -(fty + gt * vty) * inv_kt : sy;
      sz = slide ? -(ftz + gt * vtz) * inv_kt : sz;
      hsx[q] = touching ? sx : 0.0;
      hsy[q] = touching ? sy : 0.0;
      hsz[q] = touching ? sz : 0.0;
      ftx = touching ? ftx : 0.0;
      fty = touching ? fty : 0.0;
      ftz = touching ? ftz : 0.0;
      fx_ += ftx;
      fy_ += fty;
      fz_ += ftz;
      // Torque of f_t at the contact point: -a_i n x f_t on i, -a_j n x f_t on j.
      const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;
      otix[q] = -ai * cx;
      otiy[q] = -ai * cy;
      otiz[q] = -ai * cz;
      otjx[q] = -aj * cx;
      otjy[q] = -aj * cy;
      otjz[q] = -aj * cz;
      // Power of f_t and its torques on the pair, f_t . v_c = f_t . v_t (f_t
      // lies in the tangent plane): springs, slip and the tangential dashpot.
      if constexpr (K::kLedger) opt[q] = ftx * vtx + fty * vty + ftz * vtz;
    }
    ofx[q] = -fx_;
    ofy[q] = -fy_;
    ofz[q] = -fz_;
    ovl[q] = xi;
  }

  // (2) Walls, per candidate grain.
  max_xi = std::max(max_xi, detail::wall_contacts(k, p, kin, nl.bottom_candidates, h.walls[kBottom],
                                                  out.walls[kBottom], d.bottom_z, 0.0, 1.0, dt));
  if (d.has_top()) {
    max_xi = std::max(max_xi, detail::wall_contacts(k, p, kin, nl.top_candidates, h.walls[kTop], out.walls[kTop],
                                                    d.top.z, d.top.v_predicted, -1.0, dt));
    double up = 0;  // serial sum: same order whatever the thread count
    for (double f : out.walls[kTop].fz) up -= f;
    d.top.grain_force_n = up;
  } else {
    detail::wall_contacts(k, p, kin, {}, h.walls[kTop], out.walls[kTop], 0.0, 0.0, -1.0, dt);
    d.top.grain_force_n = 0;
  }

  // (3) Per grain, in a fixed order: its own pairs, those where it is the
  // partner, its walls; body forces; then the closing half kick of the step
  // (in.kick = dt/2; 0 outside a step), fused here to sweep memory once.
  const std::int32_t* __restrict off = nl.offsets.data();
  const std::int32_t* __restrict ioff = nl.incoming_offsets.data();
  const std::int32_t* __restrict inc = nl.incoming.data();
  const std::int32_t* __restrict slot[2] = {nl.bottom_slot.data(), nl.top_slot.data()};
  const WallForces* walls = out.walls.data();
  const double* __restrict mass = p.mass.data();
  const double* __restrict im = p.inv_mass.data();
  const double* __restrict ii = p.inv_inertia.data();
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict vz = p.vz.data();
  double* __restrict wx = p.wx.data();
  double* __restrict wy = p.wy.data();
  double* __restrict wz = p.wz.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  double* __restrict tx = p.tx.data();
  double* __restrict ty = p.ty.data();
  double* __restrict tz = p.tz.data();
  [[maybe_unused]] double* __restrict led_d = ledger.normal_damping_work.data();
  [[maybe_unused]] double* __restrict led_t = ledger.tangential_work.data();
  [[maybe_unused]] double* __restrict led_pd = ledger.normal_damping_power.data();
  [[maybe_unused]] double* __restrict led_pt = ledger.tangential_power.data();
  [[maybe_unused]] const double half_dt = 0.5 * in.dt;
  double* __restrict led_b = ledger.background_work.data();
  const Vec3 g = in.gravity;
  const double drag = in.background_damping, kick = in.kick;
  const int nwalls = d.has_top() ? 2 : 1;
#pragma omp parallel for schedule(static) if (n >= kMinParallelItems)
  for (std::int32_t i = 0; i < n; ++i) {
    Vec3 F{}, T{};
    [[maybe_unused]] double p_damp = 0, p_tan = 0;
    for (std::int32_t q = off[i]; q < off[i + 1]; ++q) {
      F.x -= ofx[q];
      F.y -= ofy[q];
      F.z -= ofz[q];
      if constexpr (K::kFriction) {
        T.x += otix[q];
        T.y += otiy[q];
        T.z += otiz[q];
      }
      if constexpr (K::kLedger) {
        p_damp += opd[q];
        if constexpr (K::kFriction) p_tan += opt[q];
      }
    }
    for (std::int32_t r = ioff[i]; r < ioff[i + 1]; ++r) {
      const std::int32_t q = inc[r];
      F.x += ofx[q];
      F.y += ofy[q];
      F.z += ofz[q];
      if constexpr (K::kFriction) {
        T.x += otjx[q];
        T.y += otjy[q];
        T.z += otjz[q];
      }
    }
    for (int w = 0; w < nwalls; ++w) {
      const std::int32_t c = slot[w][i];
      if (c < 0) continue;
      F.x += walls[w].fx[c];
      F.y += walls[w].fy[c];
      F.z += walls[w].fz[c];
      if constexpr (K::kFriction) {
        T.x += walls[w].tx[c];
        T.y += walls[w].ty[c];
        T.z += walls[w].tz[c];
      }
      if constexpr (K::kLedger) {
        p_damp += walls[w].damping_power[c];
        if constexpr (K::kFriction) p_tan += walls[w].tangential_power[c];
      }
    }
    if constexpr (K::kLedger) {
      // The work of the step just taken, the trapezoid of the contacts' power
      // at its two ends: (P(n) + P(n+1)) dt/2, second order like the step.
      led_d[i] += half_dt * (led_pd[i] + p_damp);
      led_t[i] += half_dt * (led_pt[i] + p_tan);
      led_pd[i] = p_damp;
      led_pt[i] = p_tan;
    }
    F += mass[i] * g;
    if (drag > 0) {
      // The drag acts on spin as well (T -= c I w): without it a grain rocking
      // on its tangential springs keeps its energy through the relaxation (no
      // normal dashpot sees that motion), and hands it back to the network once
      // the drag is off.
      const Vec3 v{vx[i], vy[i], vz[i]}, w{wx[i], wy[i], wz[i]};
      const double inertia = ii[i] > 0 ? 1.0 / ii[i] : 0.0;
      F -= (drag * mass[i]) * v;
      T -= (drag * inertia) * w;
      if constexpr (K::kLedger) led_b[i] -= drag * (mass[i] * norm2(v) + inertia * norm2(w)) * dt;
    }
    fx[i] = F.x;
    fy[i] = F.y;
    fz[i] = F.z;
    tx[i] = T.x;
    ty[i] = T.y;
    tz[i] = T.z;
    vx[i] += kick * F.x * im[i];
    vy[i] += kick * F.y * im[i];
    vz[i] += kick * F.z * im[i];
    wx[i] += kick * T.x * ii[i];
    wy[i] += kick * T.y * ii[i];
    wz[i] += kick * T.z * ii[i];
  }
  return ForceSummary{max_xi};
}

/// compute_forces with the kernel a contact model selected (select_kernel).
/// Compiled once, in simulation.cpp, for every kernel: callers outside the
/// step (the microbenchmarks) time the library's own code and do not compile
/// the kernels again.
ForceSummary compute_forces(const AnyKernel& kernel, ParticleStore& p, const NeighborList& nl, ContactHistory& h,
                            ContactForces& out, EnergyLedger& ledger, Domain& d, const ForceInputs& in,
                            ForceWorkspace& ws);

}  // namespace regoseis::dem
