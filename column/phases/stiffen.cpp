// Step 6 of the protocol (docs/method.md §2), after a relaxation with the
// modulus lowered (protocol.relax_stiffness_level): the modulus goes back to
// the material's, one e-fold per pressure_ramp_transits column transits,
// under the relaxation's drag. Hertz and Mindlin are homogeneous: with the
// modulus E -> s E, the overlaps and the tangential springs -> s^(-2/3) x
// themselves give the same normal and tangential forces (f_n ~ E xi^(3/2),
// f_t ~ E xi^(1/2) s_t). The springs are scaled at each raise and the overlaps
// follow as the column eases out, so the network keeps its forces and no
// contact is driven towards sliding.
#include <algorithm>
#include <cmath>

#include "column/phases/phases.hpp"

namespace regoseis::column::detail {

dem::ContactModel quiet_contact_model(const PhaseContext& c, double restitution) {
  dem::ContactModel m = c.scene.contact_model(restitution, false);
  m.material.youngs_modulus_pa = c.sim.settings().contact.material.youngs_modulus_pa;
  return m;
}

void stiffen_phase(PhaseContext& c, Dissipation& dissipation) {
  if (c.cur.phase != Phase::stiffen) return;
  const ProtocolSpec& pr = c.scene.protocol;
  ProtocolCursor& cur = c.cur;
  dem::Simulation& sim = c.sim;
  const double full = c.scene.material.youngs_modulus_pa;
  if (!cur.entered) {
    cur.entered = true;
    cur.last_update_s = sim.time();
    sim.set_contact_model(quiet_contact_model(c, c.scene.contact.settle_restitution));
    dissipation.apply_relaxation(pr.overburden_pa);
  }
  c.runner.run(
      Phase::stiffen, 1e9,
      [&](double) {
        const double now = sim.settings().contact.material.youngs_modulus_pa;
        const double next = std::min(full, now * std::exp(ramp_efolds(sim, pr, dissipation, cur)));
        sim.scale_tangential_springs(std::pow(now / next, 2.0 / 3.0));
        dem::ContactModel m = quiet_contact_model(c, c.scene.contact.settle_restitution);
        m.material.youngs_modulus_pa = next;
        sim.set_contact_model(m);
        dissipation.apply_relaxation(pr.overburden_pa);
        c.runner.waiting.waiting_for = {{"contact modulus", "Pa", next, full, true}};
        return next >= full;
      },
      10);
  cur.stiffened = true;
  c.log.done(Phase::stiffen, Phase::relax);
}

}  // namespace regoseis::column::detail
