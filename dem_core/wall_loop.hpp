// The wall loop: the contacts of grains with the flat bottom and top walls,
// through the pair loop's laws.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "dem_core/contact_forces.hpp"
#include "dem_core/contact_history.hpp"
#include "dem_core/contact_kernel.hpp"
#include "dem_core/grain_kinematics.hpp"
#include "dem_core/particles.hpp"
#include "dem_core/vec3.hpp"

namespace regoseis::dem {
namespace detail {

/// Contacts of grains with one flat wall (a sphere of infinite radius and mass:
/// R* = R_i, m* = m_i). `dir` = +1 for the bottom wall (normal +z, pointing
/// into the grains), -1 for the top wall. The laws are the pair loop's, called
/// with the wall's geometry; walls do not cohere. One thread takes a wall: it
/// touches one layer of grains (90 to 180 in the study's columns).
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
}  // namespace regoseis::dem
