// The per-grain sum: each grain's share of its pairs' and walls' forces in a
// fixed order, body forces, the energy ledger's trapezoid and the closing
// half kick.
#pragma once

#include <cstdint>

#include "dem_core/box.hpp"
#include "dem_core/contact_forces.hpp"
#include "dem_core/contact_history.hpp"
#include "dem_core/neighbor_list.hpp"
#include "dem_core/parallel.hpp"
#include "dem_core/particles.hpp"
#include "dem_core/vec3.hpp"

namespace regoseis::dem {

/// What a force evaluation needs beyond the grains and their contacts: the
/// step, the body forces and the closing kick (Simulation::step fills it).
struct ForceInputs {
  double dt = 0;                   // step [s]; springs advance by v_t dt
  Vec3 gravity;                    // [m/s^2]
  double background_damping = 0;   // drag rate c [1/s]: F -= c m v (relaxation only)
  double kick = 0;                 // closing half kick to apply with the new forces [s]; dt/2 in a step
};

namespace detail {

/// (2) Per grain of block `b`, in a fixed order: its own pairs, those where it
/// is the partner, its walls; body forces; then the closing half kick of the
/// step (in.kick = dt/2; 0 outside a step), fused here to sweep memory once.
template <class K>
void sum_and_kick(ParticleStore& p, const NeighborList& nl, const ContactForces& out, EnergyLedger& ledger,
                  const ForceInputs& in, bool has_top, Block b) {
  const double dt = in.dt;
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
  const int nwalls = has_top ? 2 : 1;
  for (std::int32_t i = b.begin; i < b.end; ++i) {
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
}

/// The grains' force on the top wall [N, upward]: a serial sum, the same order
/// whatever the thread count.
inline double top_wall_grain_force(const ContactForces& out) {
  double up = 0;
  for (double f : out.walls[kTop].fz) up -= f;
  return up;
}

}  // namespace detail
}  // namespace regoseis::dem
