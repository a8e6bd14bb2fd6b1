// Step 6 of the protocol (docs/method.md §2), the record phase: from the
// settled column, the wave's time step, the kick of the grains beneath the
// piston, and the samples of slice energies, stresses and the energy budget
// on the probe clock.
#include <algorithm>
#include <cmath>

#include "column/phase_runner.hpp"
#include "column/protocol.hpp"
#include "common/errors.hpp"
#include "dem_core/laws/hertz_normal.hpp"
#include "dem_core/probes/energy.hpp"
#include "dem_core/probes/slice_energy.hpp"
#include "dem_core/probes/stress.hpp"
#include "dem_core/timestep.hpp"

namespace regoseis::column {

using namespace dem;

std::vector<double> WaveRecord::container_vertical_stress_pa() const {
  std::vector<double> szz;
  for (std::size_t k = 0; 9 * k + 8 < container_stress_pa.size(); ++k) szz.push_back(container_stress_pa[9 * k + 8]);
  return szz;
}

Checkpoint record_checkpoint(const SettledColumn& settled) {
  Checkpoint ck;
  ck.settings = settled.settings;
  ck.state = settled.state;
  ProtocolCursor& c = ck.cursor;
  c.phase = Phase::record;
  c.column_mass_kg = detail::total_mass(settled.state.particles);
  c.piston_mass_kg = settled.piston_mass_kg;
  c.modes_valid = true;
  c.modes.piston_critical_n_s_m = settled.piston_damping_n_s_m;
  c.phases = settled.phases;
  c.log_time_s = settled.state.time_s;
  c.log_step = settled.state.step;
  c.wall_before_s = settled.settle_wall_time_s;
  return ck;
}

WaveRecord run_wave(const ColumnScene& scene, const SettledColumn& settled, const ProgressCallback& progress,
                    const SnapshotCallback& snapshot, const RunControl& control) {
  const auto start = detail::Clock::now();
  const ProtocolSpec& pr = scene.protocol;
  Simulation sim(settled.settings, settled.state);
  // The wave runs with the scene's Verlet skin: a packing settled with another
  // skin gets its list rebuilt in the first step (springs carry over by identity).
  if (settled.settings.neighbors.skin_m != scene.numerics.skin_m) sim.set_skin(scene.numerics.skin_m);
  sim.set_contact_model(scene.contact_model(scene.contact.wave_restitution, true));

  // The step: the collision time at the kick speed plus the static overlaps'
  // equivalent speed, never above the Rayleigh time; or the scene's override
  // (checked against the stability bound). Then rounded so that the probe
  // interval is a whole number of steps.
  const ParticleStore& p0 = sim.particles();
  double xi = 0;
  for (double o : sim.forces().overlap) xi = std::max(xi, o);
  const double r_min = sim.smallest_radius();
  const double kn_min = HertzNormal::stiffness(scene.material.effective_modulus_pa(), 0.5 * r_min);
  const double v_static = speed_for_overlap(0.5 * sphere_mass(r_min, scene.material.density_kg_m3), kn_min, xi);
  const TimeStepChoice choice =
      automatic_time_step(p0, scene.material, pr.kick_speed_m_s + v_static, scene.numerics.time_step_fraction);
  double dt = choice.time_step_s;
  if (scene.numerics.time_step_s) {
    check_time_step(*scene.numerics.time_step_s, choice);
    dt = *scene.numerics.time_step_s;
  }
  const long per_sample = std::max(1L, static_cast<long>(std::ceil(pr.sample_interval_s / dt - 1e-9)));
  dt = pr.sample_interval_s / static_cast<double>(per_sample);
  sim.set_time_step(dt);

  // The kick: every grain whose centre lies within kick_depth_radii of its own
  // radii of the piston moves down at the kick speed.
  WaveRecord rec;
  {
    const ParticleStore& p = sim.particles();
    const double top = sim.top_wall().z;
    double zsum = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (top - p.z[i] < pr.kick_depth_radii * p.radius[i]) {
        const double before = 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
        sim.add_velocity({static_cast<std::int32_t>(i)}, Vec3{-p.vx[i], -p.vy[i], -pr.kick_speed_m_s - p.vz[i]});
        rec.kick_energy_j += 0.5 * p.mass[i] * pr.kick_speed_m_s * pr.kick_speed_m_s - before;
        zsum += p.z[i];
        ++rec.kicked_grains;
      }
    }
    if (rec.kicked_grains == 0)
      throw SimulationError("no grain lies within " + format_value(pr.kick_depth_radii) + " radii of the piston",
                            sim.step_count(), {}, "Check protocol.kick_depth_radii and that the column is settled");
    rec.kick_height_m = zsum / rec.kicked_grains;
  }

  const SliceGrid grid = make_slices(sim.domain().bottom_z, sim.top_wall().z, scene.probes.slice_thickness_m);
  const SliceEnergyProbe energy{grid};
  rec.slices = grid.count;
  for (int k = 0; k < grid.count; ++k) rec.slice_centre_m.push_back(grid.centre(k));
  const EnergyBudget b0 = EnergyProbe::sample(sim);
  const double work0 = b0.work(), mech0 = b0.mechanical();
  // Dissipated: by the dashpots (grains and piston) and by friction (tangential
  // work not stored in the springs).
  auto dissipated = [](const EnergyBudget& b) {
    return -(b.damping_work + b.tangential_work + b.piston_damping_work + b.background_work) - b.spring;
  };
  const double diss0 = dissipated(b0);

  auto sample = [&] {
    rec.time_s.push_back(static_cast<double>(rec.time_s.size()) * pr.sample_interval_s);
    const auto e = energy.sample(sim.particles());
    rec.slice_energy_j.insert(rec.slice_energy_j.end(), e.begin(), e.end());
    if (scene.probes.stress) {
      const StressTensor c = StressProbe::container(sim);
      rec.container_stress_pa.insert(rec.container_stress_pa.end(), c.s.begin(), c.s.end());
      rec.container_pressure_pa.push_back(c.pressure());
      const auto pr3 = c.principal();
      rec.principal_stress_pa.insert(rec.principal_stress_pa.end(), pr3.begin(), pr3.end());
      for (const auto& t : StressProbe::slices(sim, grid)) rec.slice_vertical_stress_pa.push_back(t.zz());
    }
    rec.piston_force_n.push_back(sim.top_wall().grain_force_n);
    const EnergyBudget b = EnergyProbe::sample(sim);
    rec.dissipated_j.push_back(dissipated(b) - diss0);
    rec.overburden_work_j.push_back(b0.piston - b.piston);
    rec.budget_residual_j.push_back((b.mechanical() - mech0) - (b.work() - work0));
  };
  sample();
  // Snapshots on their own clock, rounded to whole samples.
  const long snapshot_every =
      std::max(1L, std::lround(scene.probes.snapshot_interval_s / pr.sample_interval_s));
  if (snapshot) snapshot(0.0, sim.particles());
  const long samples = std::lround(pr.record_s / pr.sample_interval_s);
  auto last_report = detail::Clock::now();
  const detail::Steering steering(control, start);
  for (long k = 0; k < samples; ++k) {
    for (long j = 0; j < per_sample; ++j) {
      sim.step();
      if (steering.stop_requested()) {
        if (steering.saves()) control.save_checkpoint(record_checkpoint(settled));
        steering.interrupt(sim.step_count(), Phase::record, steering.saves());
      }
    }
    sample();
    if (snapshot && (k + 1) % snapshot_every == 0) snapshot(rec.time_s.back(), sim.particles());
    if (progress && detail::Clock::now() - last_report > std::chrono::milliseconds(200)) {
      progress(Progress{Phase::record, rec.time_s.back(), pr.record_s, sim.step_count(), dt, detail::seconds_since(start)});
      last_report = detail::Clock::now();
    }
  }
  rec.time_step_s = dt;
  rec.steps = samples * per_sample;
  rec.wall_time_s = detail::seconds_since(start);
  return rec;
}

}  // namespace regoseis::column
