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

/// Pair q's contact: its geometry, the kernel's laws and the stores; returns
/// the overlap [m]. The pair loop's body is this one call. The laws return
/// small structs, and a struct declared in the body of an `omp simd` loop
/// becomes a per-lane array that the vectoriser cannot use (GCC 12: "not
/// suitable for scatter store"; docs/performance.md): here, outside the loop's
/// body and inlined into it after OpenMP lowering, they are plain values
/// again. Written without branches (apart, sliding and the clamp are
/// selections, inside the laws too), so that the loop runs in vector lanes. A
/// pair apart produces zero force and clears its memory: a new contact starts
/// a new spring.
template <class K>
[[gnu::always_inline]] inline double pair_contact(const K k, const PairStreams s, double lx, double ly, double dt,
                                                  std::int32_t q) {
  const GrainKinematics& gi = s.kin[s.row[q]];
  const GrainKinematics& gj = s.kin[s.partner[q]];
  // Image first, then the difference: near the seam both terms are small,
  // so wrapping a grain (x -> x - L, exact) leaves dx bit-identical.
  const double dx = gi.x - (gj.x + s.shx[q] * lx);
  const double dy = gi.y - (gj.y + s.shy[q] * ly);
  const double dz = gi.z - gj.z;
  const double r2 = dx * dx + dy * dy + dz * dz;
  const double rsum = gi.radius + gj.radius;
  const bool touching = r2 < rsum * rsum;
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const Vec3 n{dx * inv_r, dy * inv_r, dz * inv_r};  // unit normal from j to i
  const double xi = touching ? rsum - r : 0.0;
  // The dashpot and the spring act on the relative velocity now, predicted
  // to second order.
  const Vec3 du{gi.ux - gj.ux, gi.uy - gj.uy, gi.uz - gj.uz};
  const typename K::Normal::PairConstants law{s.k_n[q], s.damp_base[q]};
  const NormalContact fn = k.normal.evaluate(law, xi, dot(du, n));
  double fnet = fn.force;
  if constexpr (K::kCohesion) fnet -= k.cohesion.evaluate({s.coh_plateau[q], s.coh_inv_width[q]}, xi);
  Vec3 f = fnet * n;
  if constexpr (K::kLedger) s.damping_power[q] = fn.damping_power;
  if constexpr (K::kFriction) {
    const double ai = gi.radius - 0.5 * xi, aj = gj.radius - 0.5 * xi;  // centre to contact point
    // Slip velocity of the contact points: translation minus (a_i w_i + a_j w_j) x n.
    const Vec3 arm_spin{ai * gi.uwx + aj * gj.uwx, ai * gi.uwy + aj * gj.uwy, ai * gi.uwz + aj * gj.uwz};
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

/// Contacts of grains with one flat wall (a sphere of infinite radius and mass:
/// R* = R_i, m* = m_i). `dir` = +1 for the bottom wall (normal +z, pointing
/// into the grains), -1 for the top wall. The laws are the pair loop's, called
/// with the wall's geometry; walls do not cohere.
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
  const typename K::Normal normal = k.normal;
  [[maybe_unused]] const typename K::Tangential tangential = k.tangential;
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
    const typename K::Normal::PairConstants law = normal.pair_constants(ri, p.mass[i]);
    // Velocities predicted to now drive the forces and give their power (see
    // GrainKinematics); the wall moves at its own predicted velocity.
    const Vec3 urel{g.ux, g.uy, g.uz - wall_u};
    const NormalContact fn = normal.evaluate(law, xi, dot(urel, nrm));
    Vec3 f = fn.force * nrm;
    if constexpr (K::kLedger) out.damping_power[c] = fn.damping_power;
    if constexpr (K::kFriction) {
      const double ai = ri - 0.5 * xi;  // centre to contact point
      const Vec3 uc = urel - cross(ai * Vec3{g.uwx, g.uwy, g.uwz}, nrm);
      const Vec3 vt = uc - dot(uc, nrm) * nrm;
      const TangentialContact ft =
          tangential.evaluate(Vec3{mem.sx[i], mem.sy[i], mem.sz[i]}, nrm, vt, law.k_n, fn, dt, true);
      mem.sx[i] = ft.spring.x;
      mem.sy[i] = ft.spring.y;
      mem.sz[i] = ft.spring.z;
      f += ft.force;
      const Vec3 torque = -ai * cross(nrm, ft.force);
      out.tx[c] = torque.x;
      out.ty[c] = torque.y;
      out.tz[c] = torque.z;
      if constexpr (K::kLedger) out.tangential_power[c] = ft.power;
    }
    out.fx[c] = f.x;
    out.fy[c] = f.y;
    out.fz[c] = f.z;
    out.overlap[c] = xi;
  }
  return max_xi;
}

}  // namespace detail

/// Evaluates all forces and torques for the current positions and predicted
/// velocities (above), advancing the contact memory by one step `in.dt`. Also updates
/// the top wall's grain force. Contract: `nl` was built for the current order of
/// `p`; memory arrays are sized for `nl` and `p`.
/// (1) The pair phase of compute_forces: every listed pair's contact, stored
/// per pair in `out` (sized here); springs advanced by `dt`. `kin` holds the
/// grains' packed kinematics (pack_kinematics). Returns the largest overlap [m].
template <class K>
double pair_forces(const K& k, const NeighborList& nl, ContactHistory& h, ContactForces& out, const Domain& d,
                   double dt, const GrainKinematics* __restrict kin) {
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

  const detail::PairStreams streams{kin,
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
  const K laws = k;  // the laws' constants, by value (registers in the loop)
  const double lx = d.lx, ly = d.ly;
  const auto npairs = static_cast<std::int32_t>(np);
  double max_xi = 0;

  // (1) Pairs: one independent evaluation per pair (detail::pair_contact), in
  // vector lanes: four or eight pairs an instruction (docs/performance.md).
#pragma omp parallel for simd schedule(static) reduction(max : max_xi) if (npairs >= kMinParallelItems)
  for (std::int32_t q = 0; q < npairs; ++q)
    max_xi = std::max(max_xi, detail::pair_contact(laws, streams, lx, ly, dt, q));
  return max_xi;
}

template <class K>
ForceSummary compute_forces(const K& k, ParticleStore& p, const NeighborList& nl, ContactHistory& h,
                            ContactForces& out, EnergyLedger& ledger, Domain& d, const ForceInputs& in,
                            ForceWorkspace& ws) {
  const auto n = static_cast<std::int32_t>(p.size());
  if (!ws.packed) pack_kinematics(p, in.dt, ws);
  ws.packed = false;  // a new step's motion invalidates it
  const GrainKinematics* __restrict kin = ws.kin.data();
  const double dt = in.dt;
  double max_xi = pair_forces(k, nl, h, out, d, dt, kin);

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
  const double* __restrict ofx = out.fx.data();
  const double* __restrict ofy = out.fy.data();
  const double* __restrict ofz = out.fz.data();
  [[maybe_unused]] const double* __restrict otix = out.tix.data();
  [[maybe_unused]] const double* __restrict otiy = out.tiy.data();
  [[maybe_unused]] const double* __restrict otiz = out.tiz.data();
  [[maybe_unused]] const double* __restrict otjx = out.tjx.data();
  [[maybe_unused]] const double* __restrict otjy = out.tjy.data();
  [[maybe_unused]] const double* __restrict otjz = out.tjz.data();
  [[maybe_unused]] const double* __restrict opd = out.damping_power.data();
  [[maybe_unused]] const double* __restrict opt = out.tangential_power.data();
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

/// The pair phase alone (pair_forces) with the kernel a contact model selected,
/// on the kinematics packed in `ws` (packed here when there are none): what
/// the roofline's pair row times (bench/roofline.cpp). Compiled once, in
/// simulation.cpp.
double compute_pair_forces(const AnyKernel& kernel, const ParticleStore& p, const NeighborList& nl,
                           ContactHistory& h, ContactForces& out, const Domain& d, const ForceInputs& in,
                           ForceWorkspace& ws);

}  // namespace regoseis::dem
