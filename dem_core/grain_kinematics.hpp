// The grains' kinematics as the force loops read them: a packed hot copy with
// the velocities predicted to the time of the evaluation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem_core/parallel.hpp"
#include "dem_core/particles.hpp"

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

}  // namespace regoseis::dem
