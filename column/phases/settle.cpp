// Step 1 and 2 of the protocol (docs/method.md §2): the column settles under
// gravity beneath a falling lid, then gravity is released slowly.
#include <algorithm>
#include <cmath>

#include "column/phases/phases.hpp"
#include "dem_core/probes/energy.hpp"
#include "dem_core/timestep.hpp"

namespace regoseis::column::detail {

using namespace dem;

namespace {

/// A given packing (kind file) starts at the wait: walls fixed at the scene's
/// heights, no gravity, no drag, no piston, the wave's restitution; the
/// settling phases are not run (their cursor says they are done).
Simulation given_packing_simulation(const ColumnScene& scene, ProtocolCursor& cur) {
  InitialColumn column = build_initial_column(scene);
  SimulationSettings s;
  s.contact = scene.contact_model(scene.contact.wave_restitution, false);
  s.domain.lx = column.lx;
  s.domain.ly = column.ly;
  s.domain.bottom_z = scene.packing.bottom_wall_z_m;
  s.domain.top.mode = TopWallMode::fixed;
  s.domain.top.z = scene.packing.top_wall_z_m;
  s.neighbors.skin_m = scene.numerics.skin_m;
  s.gravity = Vec3{0, 0, 0};
  s.background_damping = 0;
  s.time_step_s = automatic_time_step(column.grains, scene.material, 1.0, scene.numerics.time_step_fraction).time_step_s;
  Simulation sim(s, std::move(column.grains));
  cur = ProtocolCursor{};
  cur.phase = Phase::wait;
  cur.column_mass_kg = total_mass(sim.particles());
  cur.piston_mass_kg = 0;
  cur.initial_top_m = scene.packing.top_wall_z_m;
  cur.start_pressure_pa = scene.protocol.overburden_pa;
  return sim;
}

}  // namespace

Simulation initial_simulation(const ColumnScene& scene, ProtocolCursor& cur) {
  if (scene.packing.kind == PackingKind::file) return given_packing_simulation(scene, cur);
  InitialColumn column = build_initial_column(scene);
  const PistonChoice piston = choose_piston(scene, column);
  const ProtocolSpec& pr = scene.protocol;
  SimulationSettings s;
  s.contact = scene.contact_model(scene.contact.settle_restitution, false);
  s.domain.lx = column.lx;
  s.domain.ly = column.ly;
  s.domain.bottom_z = 0;
  s.domain.top.mode = TopWallMode::piston;
  s.domain.top.z = column.top_z;
  // While settling the piston is a lid that falls with the grains (it feels
  // gravity and is not damped: a damped lid could not follow a compacting
  // random column down, and at low P the pressure alone would move it far too
  // slowly).
  s.domain.top.piston = Piston{pr.overburden_pa, piston.mass_kg, 0.0, true};
  s.neighbors.skin_m = scene.numerics.skin_m;
  s.gravity = Vec3{0, 0, -pr.gravity_m_s2};
  // A light drag under gravity: the e = 0.1 contacts do most of the damping; a
  // drag tuned to the column's stiffness would freeze grains mid-fall (terminal
  // speed g/c) and leave the column loose.
  s.background_damping = pr.settle_drag_per_s;
  s.time_step_s = automatic_time_step(column.grains, scene.material, 1.0, scene.numerics.time_step_fraction).time_step_s;
  Simulation sim(s, std::move(column.grains));
  cur = ProtocolCursor{};
  cur.column_mass_kg = total_mass(sim.particles());  // in the simulation's order, as summed before
  cur.piston_mass_kg = piston.mass_kg;
  cur.initial_top_m = column.top_z;
  cur.start_pressure_pa = pr.overburden_pa;
  return sim;
}

// At least settle_time_s, then on until the grains are quiet (kinetic energy
// below 1e-6 of the column's weight times its height), up to twice
// settle_time_s. (The release of gravity that follows goes on dissipating;
// rattlers alone can keep a random column above any stricter limit for a long
// time.) A chunk interrupted mid-way is finished on resume before the energy
// is looked at again.
void settle_phase(PhaseContext& c) {
  if (c.cur.phase != Phase::settle) return;
  const ProtocolSpec& pr = c.scene.protocol;
  ProtocolCursor& cur = c.cur;
  if (cur.settle_stage == 0) {
    c.runner.run(Phase::settle, pr.settle_time_s, [](double) { return false; });
    cur.settle_stage = 1;
  }
  const double quiet = 1e-6 * cur.column_mass_kg * std::max(pr.gravity_m_s2, 1.0) * cur.initial_top_m;
  const double chunk = std::max(0.01, 0.25 * pr.settle_time_s);
  while (cur.settle_stage <= 4 && (cur.loop_active || EnergyProbe::sample(c.sim).kinetic > quiet)) {
    c.runner.run(Phase::settle, chunk, [](double) { return false; });
    ++cur.settle_stage;
  }
  c.log.done(Phase::settle, Phase::ramp);
}

// g decays exponentially, one e-fold per pressure_ramp_transits column transit
// times at the column's mean pressure (the overburden plus half the weight
// still acting), until the weight is a thousandth of P x area; then g = 0. The
// bottom decompresses quasi-statically from the gravity load to P, and the
// loose top is never squeezed (a handover of the weight to the piston
// compressed it tenfold and broke the network). Released at once, the stored
// compression launches the grains and at low P the column flies apart
// (coordination ~0, as seen in LAMMPS).
void gravity_ramp_phase(PhaseContext& c, Dissipation& dissipation) {
  if (c.cur.phase != Phase::ramp) return;
  const ProtocolSpec& pr = c.scene.protocol;
  ProtocolCursor& cur = c.cur;
  Simulation& sim = c.sim;
  const double g = pr.gravity_m_s2;
  if (!cur.entered) {
    cur.entered = true;
    cur.gravity_now_m_s2 = g;
    cur.last_update_s = sim.time();
  }
  if (g > 0) {
    const double weight_per_area = (0.5 * cur.column_mass_kg + cur.piston_mass_kg) / sim.domain().area();
    c.runner.run(
        Phase::ramp, 1e9,
        [&](double) {
          cur.gravity_now_m_s2 *= std::exp(-ramp_efolds(sim, pr, dissipation, cur));
          const bool gone = weight_per_area * cur.gravity_now_m_s2 < 1e-3 * pr.overburden_pa ||
                            cur.gravity_now_m_s2 < 1e-9 * g;
          if (gone) cur.gravity_now_m_s2 = 0;
          sim.set_gravity(Vec3{0, 0, -cur.gravity_now_m_s2});
          c.runner.waiting.waiting_for = {{"weight on the column / (P x area)", "",
                                           weight_per_area * cur.gravity_now_m_s2 / pr.overburden_pa, 1e-3}};
          dissipation.apply(pr.overburden_pa, !gone);
          return gone;
        },
        10);
  }
  sim.set_gravity(Vec3{0, 0, 0});
  c.log.done(Phase::ramp, Phase::decompress);
}

}  // namespace regoseis::column::detail
