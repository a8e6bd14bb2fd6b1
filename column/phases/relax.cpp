// Step 4 of the protocol (docs/method.md §2): relax at P under the drag until
// the column is steady and jammed (three checks in a row, one per transit
// time), or give up after relaxation_limit_s, and the report says so.
#include <algorithm>

#include "column/phases/phases.hpp"

namespace regoseis::column::detail {

void relax_phase(PhaseContext& c, Dissipation& dissipation) {
  if (c.cur.phase != Phase::relax) return;
  ProtocolCursor& cur = c.cur;
  if (!cur.entered) {
    cur.entered = true;
    cur.steady_checks = 0;
    cur.check_interval_s = std::max(5e-4, dissipation.modes().transit_s);
    cur.next_check_s = 0;
  }
  const double limit = relaxation_limit_s(c.scene.protocol, c.scene.protocol.overburden_pa,
                                          c.scene.material.density_kg_m3, mean_grain_diameter(c.sim.particles()));
  c.runner.run(Phase::relax, limit, [&](double t) {
    if (t < cur.next_check_s) return false;
    cur.next_check_s = t + cur.check_interval_s;
    const PackingReport now = report_packing(c.sim, c.scene);
    cur.steady_checks = now.steady ? cur.steady_checks + 1 : 0;
    c.runner.waiting.waiting_for = now.criteria;
    c.runner.waiting.steady_in_a_row = cur.steady_checks, c.runner.waiting.steady_needed = 3;
    return cur.steady_checks >= 3;
  });
  c.log.done(Phase::relax, Phase::wait);
}

}  // namespace regoseis::column::detail
