// Step 3 of the protocol (docs/method.md §2): from a column loaded at
// p_start without gravity, the piston's pressure goes to P quasi-statically,
// ln P moving by one e-fold per pressure_ramp_transits column transits, down
// (after the gravity ramp) or up (a sweep's pressure path). Already at P, the
// phase is empty.
#include <cmath>

#include "column/phases/phases.hpp"

namespace regoseis::column::detail {

void decompress_phase(PhaseContext& c, Dissipation& dissipation) {
  if (c.cur.phase != Phase::decompress) return;
  const ProtocolSpec& pr = c.scene.protocol;
  ProtocolCursor& cur = c.cur;
  dem::Simulation& sim = c.sim;
  const double target = pr.overburden_pa;
  if (!cur.entered) {
    cur.entered = true;
    cur.pressure_now_pa = cur.start_pressure_pa;
    cur.last_update_s = sim.time();
    dissipation.apply(cur.pressure_now_pa, false);
  }
  if (std::fabs(std::log(cur.start_pressure_pa / target)) > 1e-4) {
    const double direction = cur.start_pressure_pa > target ? -1.0 : 1.0;
    c.runner.run(
        Phase::decompress, 1e9,
        [&](double) {
          cur.pressure_now_pa *= std::exp(direction * ramp_efolds(sim, pr, dissipation, cur));
          const bool there = direction < 0 ? cur.pressure_now_pa <= target : cur.pressure_now_pa >= target;
          if (there) cur.pressure_now_pa = target;
          dissipation.apply(cur.pressure_now_pa, false);
          c.runner.waiting.waiting_for = {{"piston pressure", "Pa", cur.pressure_now_pa, target, direction > 0}};
          return there;
        },
        10);
  }
  dissipation.apply_relaxation(target);
  c.log.done(Phase::decompress, Phase::relax);
}

}  // namespace regoseis::column::detail
