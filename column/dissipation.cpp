#include "column/dissipation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "column/phase_runner.hpp"
#include "column/protocol.hpp"
#include "dem_core/laws/hertz_normal.hpp"

namespace regoseis::column {

using namespace dem;

double rearrangement_rate_per_s(double pressure_pa, double density_kg_m3, double mean_diameter_m) {
  return std::sqrt(pressure_pa / density_kg_m3) / mean_diameter_m;
}

double relaxation_drag_per_s(const ProtocolSpec& pr, double lowest_mode_rad_s, double pressure_pa,
                             double density_kg_m3, double mean_diameter_m) {
  const double drag = pr.drag_mode_fraction * lowest_mode_rad_s;
  if (pr.drag_rearrangement_fraction == 0) return drag;
  return std::min(drag, pr.drag_rearrangement_fraction *
                            rearrangement_rate_per_s(pressure_pa, density_kg_m3, mean_diameter_m));
}

double relaxation_limit_s(const ProtocolSpec& pr, double pressure_pa, double density_kg_m3, double mean_diameter_m) {
  return std::max(pr.relax_max_s, pr.relax_max_rearrangement_times /
                                      rearrangement_rate_per_s(pressure_pa, density_kg_m3, mean_diameter_m));
}

namespace detail {

/// The affine (Voigt) constrained modulus C = (1/V) sum k l^2 n_z^4 over
/// touching pairs, with k = (3/2) k_n xi^(1/2) the contact stiffness, l the
/// branch length and n_z the normal's vertical component (Walton 1987, the
/// effective-medium estimate); then the wave speed c = sqrt(C / rho_bulk), the
/// quarter-wave mode pi c / (2 H), the piston's critical damping on the column
/// 2 sqrt(K (M + m_col/3)) with K = A C / H, and the transit time H / c. A
/// crystal formula overestimates a random packing's stiffness many times over;
/// these follow the packing as it is.
ColumnModes measured_modes(const Simulation& sim, double m_col, double m_piston) {
  const ParticleStore& p = sim.particles();
  const NeighborList& nl = sim.neighbors();
  const ContactForces& f = sim.forces();
  const Domain& d = sim.domain();
  const double height = sim.top_wall().z - d.bottom_z, volume = d.area() * height;
  double c_zzzz = 0;
  for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i)
    for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
      const double xi = f.overlap[q];
      if (!(xi > 0)) continue;
      const std::int32_t j = nl.partner[q];
      const double l = p.radius[i] + p.radius[j] - xi, nz = (p.z[i] - p.z[j]) / l;
      c_zzzz += HertzNormal::contact_stiffness(nl.k_n[q], xi) * l * l * nz * nz * nz * nz;
    }
  c_zzzz /= volume;
  const double rho = m_col / volume;
  const double c = std::sqrt(std::max(c_zzzz, 1e-12) / rho);
  const double k_col = d.area() * c_zzzz / height;
  return {std::numbers::pi * c / (2 * height), 2 * std::sqrt(k_col * (m_piston + m_col / 3)), height / c};
}

Dissipation::Dissipation(Simulation& sim, const ColumnScene& scene, ProtocolCursor& cur)
    : sim_(sim),
      pr_(scene.protocol),
      cur_(cur),
      density_(scene.material.density_kg_m3),
      diameter_(mean_grain_diameter(sim.particles())) {
  if (!cur_.modes_valid) measure();
}

const ColumnModes& Dissipation::modes() {
  if (sim_.step_count() - cur_.modes_step >= 200) measure();
  return cur_.modes;
}

void Dissipation::apply_relaxation(double pressure) {
  apply(pressure, false, relaxation_drag_per_s(pr_, modes().lowest_rad_s, pressure, density_, diameter_));
}

void Dissipation::apply(double pressure, bool weight, double drag) {
  const ColumnModes& m = modes();
  sim_.set_background_damping(drag);
  Piston pp = sim_.top_wall().piston;
  pp.pressure_pa = pressure;
  pp.damping_n_s_m = pr_.piston_damping_fraction * m.piston_critical_n_s_m;
  pp.feels_gravity = weight;
  sim_.set_piston(pp);
}

void Dissipation::measure() {
  cur_.modes = measured_modes(sim_, cur_.column_mass_kg, cur_.piston_mass_kg);
  cur_.modes_step = sim_.step_count();
  cur_.modes_valid = true;
}

double ramp_efolds(const Simulation& sim, const ProtocolSpec& pr, Dissipation& dissipation, ProtocolCursor& cur) {
  const double elapsed = sim.time() - cur.last_update_s;
  cur.last_update_s = sim.time();
  return elapsed / (pr.pressure_ramp_transits * dissipation.modes().transit_s);
}

}  // namespace detail
}  // namespace regoseis::column
