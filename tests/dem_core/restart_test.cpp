// A simulation built from a saved state under other settings: the state of a
// run without the energy ledger, continued with it (how the wave run follows a
// packing settled without one), gets the ledger's memory and books every joule.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_core/probes/energy.hpp"
#include "dem_core/timestep.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

using testing::kRadius;

TEST(SimulationRestart, LedgerSwitchedOnForASavedStateClosesTheBudget) {
  // Two frictional grains meet off-centre (normal and tangential dissipation),
  // the state saved in mid-contact: the ledger's first trapezoid needs the
  // dashpot and friction forces of the step before.
  ParticleStore grains;
  const double rho = basalt().density_kg_m3, v = 0.5;
  grains.add(0.1, 0.1, 0.1, kRadius, rho);
  const double offset = 0.5 * kRadius;  // impact parameter
  grains.add(0.1 + std::sqrt(4.0 * kRadius * kRadius - offset * offset) + 1e-4, 0.1 + offset, 0.1, kRadius, rho);
  grains.vx[0] = v;
  grains.vx[1] = -v;
  const double t_c = hertz_collision_time(testing::pair_mass(kRadius), 0.5 * kRadius,
                                          basalt().effective_modulus_pa(), 2.0 * v);
  const double dt = t_c / 50;
  ContactModel quiet = testing::basalt_contacts(0.5, TangentialModel::mindlin);
  quiet.energy_ledger = false;
  Simulation before(testing::cell_settings(0.4, 0.4, quiet, dt), grains);
  auto touching = [&] {
    for (double o : before.forces().overlap)
      if (o > 0) return true;
    return false;
  };
  for (int k = 0; k < 1000 && !touching(); ++k) before.run(1);
  ASSERT_TRUE(touching());
  before.run(static_cast<long>(0.3 * t_c / dt));  // well into the contact
  ASSERT_TRUE(touching());

  SimulationSettings with_ledger = before.settings();
  with_ledger.contact.energy_ledger = true;
  Simulation sim(with_ledger, before.state());
  const EnergyBudget b0 = EnergyProbe::sample(sim);
  sim.run(static_cast<long>(4 * t_c / dt));  // through the rest of the contact and apart
  const EnergyBudget b = EnergyProbe::sample(sim);
  const double lost = b0.mechanical() - b.mechanical();
  // e = 0.5 takes 3/4 of the normal motion's energy; most of the contact is
  // still to come.
  EXPECT_GT(lost, 0.3 * b0.kinetic) << "the collision dissipates";
  EXPECT_LT(b.damping_work, 0.0) << "the normal dashpots' work is booked";
  EXPECT_LT(b.tangential_work, 0.0) << "friction's work is booked";
  // Measured: 2.2e-3 (a whole collision from apart books to 6.9e-4 at t_c/50);
  // a first trapezoid without the previous step's forces gives 1.5e-2.
  EXPECT_NEAR((b.mechanical() - b0.mechanical()) / (b.work() - b0.work()), 1.0, 5e-3)
      << "the ledger started on a saved state books what the grains lost";
}

}  // namespace
}  // namespace regoseis::dem
