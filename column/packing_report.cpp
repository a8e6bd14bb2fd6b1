// The state of the granular network before the kick (docs/method.md §2,
// step 4): coordination, wall pressures, the unbalanced force, and the steady
// verdict that the relaxation waits for.
#include <cmath>
#include <sstream>

#include "column/protocol.hpp"
#include "common/errors.hpp"
#include "dem_core/probes/energy.hpp"
#include "dem_core/probes/packing.hpp"
#include "dem_core/probes/stress.hpp"

namespace regoseis::column {

using namespace dem;

double reference_kick_energy_j(const Simulation& sim, const ProtocolSpec& pr) {
  const ParticleStore& p = sim.particles();
  const double top = sim.top_wall().z;
  const double v = pr.steady_kick_speed_m_s > 0 ? pr.steady_kick_speed_m_s : pr.kick_speed_m_s;
  double mass = 0;  // the grains run_wave would kick
  for (std::size_t i = 0; i < p.size(); ++i)
    if (top - p.z[i] < pr.kick_depth_radii * p.radius[i]) mass += p.mass[i];
  return 0.5 * mass * v * v;
}

PackingReport report_packing(const Simulation& sim, const ColumnScene& scene) {
  PackingReport r;
  const PackingState ps = PackingProbe::sample(sim);
  const Domain& d = sim.domain();
  r.coordination = ps.coordination;
  r.coordination_nonrattler = ps.coordination_nonrattler;
  r.rattler_fraction = ps.rattler_fraction;
  r.packing_fraction = ps.packing_fraction;
  r.height_m = ps.height_m;
  r.top_pressure_pa = ps.top_force_n / d.area();
  r.bottom_pressure_pa = ps.bottom_force_n / d.area();
  r.max_overlap_ratio = ps.max_overlap_ratio;
  r.unbalanced_force_ratio = ps.unbalanced_force_ratio;
  r.mean_friction_mobilisation = ps.mean_friction_mobilisation;
  r.sliding_contact_fraction = ps.sliding_contact_fraction;
  const EnergyBudget energy = EnergyProbe::sample(sim);
  r.kinetic_energy_j = energy.kinetic + energy.rotational;  // a spinning grain is not at rest
  r.piston_speed_m_s = std::fabs(sim.top_wall().v);
  const SliceGrid grid = make_slices(d.bottom_z, sim.top_wall().z, scene.probes.slice_thickness_m);
  const auto stress = StressProbe::slices(sim, grid);
  for (int k = 0; k < grid.count; ++k) {
    r.slice_centre_m.push_back(grid.centre(k));
    r.slice_vertical_stress_pa.push_back(stress[k].zz());
  }
  const ProtocolSpec& pr = scene.protocol;
  const double p = pr.overburden_pa, area = d.area();
  r.reference_kick_energy_j = reference_kick_energy_j(sim, pr);
  const bool quiet = r.kinetic_energy_j < pr.steady_kinetic_fraction * p * area * r.height_m &&
                     (pr.steady_kick_energy_fraction == 0 ||
                      r.kinetic_energy_j < pr.steady_kick_energy_fraction * r.reference_kick_energy_j);
  const bool piston_still = r.piston_speed_m_s < pr.steady_piston_speed_m_s;
  const bool walls_agree = std::fabs(r.top_pressure_pa - r.bottom_pressure_pa) < pr.steady_wall_force_tolerance * p;
  r.jammed = r.coordination > pr.steady_min_coordination;
  const bool balanced =
      pr.steady_unbalanced_force_ratio == 0 || r.unbalanced_force_ratio < pr.steady_unbalanced_force_ratio;
  r.steady = quiet && piston_still && walls_agree && r.jammed && balanced;
  std::ostringstream why;
  if (!quiet)
    why << "kinetic energy " << format_value(r.kinetic_energy_j) << " J above the steady limit (the smaller of "
        << format_value(pr.steady_kinetic_fraction * p * area * r.height_m) << " J from P A H and "
        << format_value(pr.steady_kick_energy_fraction * r.reference_kick_energy_j) << " J from the kick); ";
  if (!piston_still) why << "piston moving at " << format_value(r.piston_speed_m_s) << " m/s; ";
  if (!walls_agree)
    why << "wall pressures differ (top " << format_value(r.top_pressure_pa) << " Pa, bottom "
        << format_value(r.bottom_pressure_pa) << " Pa); ";
  if (!balanced)
    why << "unbalanced force ratio " << format_value(r.unbalanced_force_ratio) << " (needs < "
        << format_value(pr.steady_unbalanced_force_ratio) << "); ";
  if (!r.jammed)
    why << "not jammed: mean coordination " << format_value(r.coordination) << " (needs > "
        << format_value(pr.steady_min_coordination) << "); ";
  r.diagnosis = why.str();
  if (!r.diagnosis.empty()) r.diagnosis.resize(r.diagnosis.size() - 2);
  r.criteria = {{"kinetic energy", "J", r.kinetic_energy_j, pr.steady_kinetic_fraction * p * area * r.height_m},
                {"piston speed", "m/s", r.piston_speed_m_s, pr.steady_piston_speed_m_s},
                {"wall pressure difference", "Pa", std::fabs(r.top_pressure_pa - r.bottom_pressure_pa),
                 pr.steady_wall_force_tolerance * p},
                {"coordination", "", r.coordination, pr.steady_min_coordination, true}};
  if (pr.steady_unbalanced_force_ratio > 0)
    r.criteria.push_back({"unbalanced force ratio", "", r.unbalanced_force_ratio, pr.steady_unbalanced_force_ratio});
  return r;
}

}  // namespace regoseis::column
