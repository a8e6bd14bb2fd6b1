// Step 5 of the protocol (docs/method.md §2): drag off, the wave's
// restitution, wait. The piston keeps its damping: it stands for the
// overburden above the column. A column that is not at rest after the wait
// (near its isostatic limit a random packing the drag held can creep once it
// is off) goes back to the relaxation, up to rest_attempts times: the kick
// must find the column at rest under the wave's own dissipation, not the
// relaxation's.
#include "column/phases/phases.hpp"

namespace regoseis::column::detail {

bool wait_phase(PhaseContext& c, Dissipation& dissipation) {
  if (c.cur.phase != Phase::wait) return false;
  const ColumnScene& scene = c.scene;
  ProtocolCursor& cur = c.cur;
  if (!cur.entered) {
    cur.entered = true;
    c.sim.set_background_damping(0.0);
    c.sim.set_contact_model(scene.contact_model(scene.contact.wave_restitution, false));
  }
  c.runner.run(Phase::wait, scene.protocol.wait_s, [](double) { return false; });
  if (cur.rest_attempts < scene.protocol.rest_attempts && !report_packing(c.sim, scene).steady) {
    // Back to the relaxation's restitution and drag, from the column as it stands.
    ++cur.rest_attempts;
    c.sim.set_contact_model(scene.contact_model(scene.contact.settle_restitution, false));
    dissipation.apply_relaxation(scene.protocol.overburden_pa);
    c.log.done(Phase::wait, Phase::relax);
    return true;
  }
  c.log.done(Phase::wait, Phase::record);
  dissipation.modes();  // the piston's critical damping at the kick, for the record
  return false;
}

}  // namespace regoseis::column::detail
