// The column protocol (docs/method.md §2) as a sequence of phases: the
// settling of a fresh column (settle_column), the same column moved to another
// pressure (repressurize). The phases are in column/phases/, their shared
// machinery in phase_runner and dissipation, the wave in phases/wave.cpp.
#include "column/protocol.hpp"

#include <string>

#include "column/phases/phases.hpp"
#include "common/errors.hpp"

namespace regoseis::column {

using namespace dem;
using detail::Clock;

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::settle: return "settle";
    case Phase::ramp: return "gravity ramp";
    case Phase::decompress: return "decompress";
    case Phase::relax: return "relax";
    case Phase::wait: return "wait";
    case Phase::record: return "record";
    case Phase::done: return "done";
  }
  return "?";
}

namespace {

/// Steps 3 to 5, from a column loaded without gravity: to P (already there
/// after the gravity ramp: the decompression is empty), relax, wait, and relax
/// again while the wait finds the column not at rest.
void bring_to_pressure(detail::PhaseContext& c, detail::Dissipation& dissipation) {
  detail::decompress_phase(c, dissipation);
  do detail::relax_phase(c, dissipation);
  while (detail::wait_phase(c, dissipation));
}

SettledColumn finish(const Simulation& sim, const ColumnScene& scene, const ProtocolCursor& cur,
                     detail::Clock::time_point start) {
  SettledColumn out;
  out.settings = sim.settings();
  out.state = sim.state();
  out.report = report_packing(sim, scene);
  if (cur.rest_attempts > 0 && !out.report.steady)
    out.report.diagnosis += "; not at rest after " + std::to_string(cur.rest_attempts + 1) +
                            " relaxations and waits (protocol.rest_attempts = " +
                            std::to_string(scene.protocol.rest_attempts) + ")";
  out.settle_wall_time_s = cur.wall_before_s + detail::seconds_since(start);
  out.settle_steps = sim.step_count();
  out.piston_mass_kg = cur.piston_mass_kg;
  out.piston_damping_n_s_m = cur.modes.piston_critical_n_s_m;
  out.phases = cur.phases;
  return out;
}

}  // namespace

SettledColumn settle_column(const ColumnScene& scene, const ProgressCallback& progress, const RunControl& control,
                            const Checkpoint* resume) {
  const auto start = Clock::now();
  ProtocolCursor cur;
  Simulation sim = resume ? Simulation(resume->settings, resume->state) : detail::initial_simulation(scene, cur);
  if (resume) cur = resume->cursor;
  detail::Steering steering(control, start);
  detail::PhaseRunner runner{sim, scene, progress, start, detail::QuietStepper(scene, sim.particles()), cur, steering};
  detail::PhaseLog log(sim, scene, cur, resume == nullptr);
  detail::PhaseContext c{sim, scene, cur, runner, log};
  detail::settle_phase(c);
  // The dissipation measures the column's modes as the settling left it.
  detail::Dissipation dissipation(sim, scene, cur);
  detail::gravity_ramp_phase(c, dissipation);
  bring_to_pressure(c, dissipation);
  return finish(sim, scene, cur, start);
}

SettledColumn repressurize(const ColumnScene& scene, const SettledColumn& from, const ProgressCallback& progress,
                           const RunControl& control) {
  if (scene.packing.kind == PackingKind::file || from.settings.domain.top.mode != TopWallMode::piston)
    throw ConfigError("packing.kind", "a packing settled beneath a piston (rcp or hcp) to change its pressure",
                      "a given packing between fixed walls");
  const auto start = Clock::now();
  Simulation sim(from.settings, from.state);
  // Back to the settling restitution for the pressure change and the relaxation.
  sim.set_contact_model(scene.contact_model(scene.contact.settle_restitution, false));
  ProtocolCursor cur;
  cur.phase = Phase::decompress;
  cur.column_mass_kg = detail::total_mass(sim.particles());
  cur.piston_mass_kg = from.piston_mass_kg;
  cur.start_pressure_pa = from.state.top.piston.pressure_pa;
  // A path step is not checkpointed: stopped, it is rerun from the cached
  // packing it started from.
  RunControl stop_only;
  stop_only.stop_requested = control.stop_requested;
  stop_only.resume_hint = control.resume_hint;
  detail::Steering steering(stop_only, start);
  detail::PhaseRunner runner{sim, scene, progress, start, detail::QuietStepper(scene, sim.particles()), cur, steering};
  detail::PhaseLog log(sim, scene, cur, true);
  detail::PhaseContext c{sim, scene, cur, runner, log};
  detail::Dissipation dissipation(sim, scene, cur);
  bring_to_pressure(c, dissipation);
  SettledColumn out = finish(sim, scene, cur, start);
  out.settle_steps = sim.step_count() - from.state.step;
  return out;
}

}  // namespace regoseis::column
