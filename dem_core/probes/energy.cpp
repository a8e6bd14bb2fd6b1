#include "dem_core/probes/energy.hpp"

#include <cmath>

#include "dem_core/laws/cohesion.hpp"
#include "dem_core/laws/hertz_normal.hpp"

namespace regoseis::dem {

namespace {
double tangential_stiffness(const ContactModel& m, double k_n, double xi) {
  if (m.tangential == TangentialModel::linear) return m.linear_stiffness_n_m;
  const Material& mat = m.material;
  return 6.0 * mat.effective_shear_modulus_pa() / mat.effective_modulus_pa() * k_n * std::sqrt(xi);
}
}  // namespace

EnergyBudget EnergyProbe::sample(const Simulation& sim) {
  EnergyBudget e;
  const ParticleStore& p = sim.particles();
  const NeighborList& nl = sim.neighbors();
  const ContactForces& f = sim.forces();
  const ContactHistory& h = sim.history();
  const SimulationSettings& s = sim.settings();
  const Domain& d = sim.domain();
  const bool friction = s.contact.frictional();
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.kinetic += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    if (p.inv_inertia[i] > 0)
      e.rotational += 0.5 / p.inv_inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    const double ux = p.x[i] + p.image_x[i] * d.lx, uy = p.y[i] + p.image_y[i] * d.ly;
    e.gravitational -= p.mass[i] * (s.gravity.x * ux + s.gravity.y * uy + s.gravity.z * p.z[i]);
  }
  for (std::size_t q = 0; q < nl.pairs(); ++q) {
    const double xi = f.overlap[q];
    if (!(xi > 0)) continue;
    e.elastic += HertzNormal::energy(nl.k_n[q], xi);
    if (s.contact.cohesive()) e.cohesive += RumpfCohesion::energy(nl.coh_plateau[q], nl.coh_inv_width[q], xi);
    if (friction) {
      const double s2 = h.pairs.sx[q] * h.pairs.sx[q] + h.pairs.sy[q] * h.pairs.sy[q] + h.pairs.sz[q] * h.pairs.sz[q];
      e.spring += 0.5 * tangential_stiffness(s.contact, nl.k_n[q], xi) * s2;
    }
  }
  const double e_star = s.contact.material.effective_modulus_pa();
  for (int w = 0; w < 2; ++w) {
    const auto& cand = w == kBottom ? nl.bottom_candidates : nl.top_candidates;
    const auto& ov = f.walls[w].overlap;
    for (std::size_t c = 0; c < ov.size() && c < cand.size(); ++c) {
      if (!(ov[c] > 0)) continue;
      const std::int32_t i = cand[c];
      const double kn = HertzNormal::stiffness(e_star, p.radius[i]);
      e.elastic += HertzNormal::energy(kn, ov[c]);
      if (friction) {
        const auto& m = h.walls[w];
        e.spring += 0.5 * tangential_stiffness(s.contact, kn, ov[c]) *
                    (m.sx[i] * m.sx[i] + m.sy[i] * m.sy[i] + m.sz[i] * m.sz[i]);
      }
    }
  }
  const TopWall& top = sim.top_wall();
  if (top.mode == TopWallMode::piston) {
    e.piston = 0.5 * top.piston.mass_kg * top.v * top.v + top.piston.pressure_pa * d.area() * top.z;
    if (top.piston.feels_gravity) e.gravitational -= top.piston.mass_kg * s.gravity.z * top.z;
  }
  const EnergyLedger& l = sim.ledger();
  for (double v : l.normal_damping_work) e.damping_work += v;
  for (double v : l.tangential_work) e.tangential_work += v;
  for (double v : l.background_work) e.background_work += v;
  e.piston_damping_work = l.piston_damping_work;
  e.external_work = l.external_work;
  return e;
}

}  // namespace regoseis::dem
