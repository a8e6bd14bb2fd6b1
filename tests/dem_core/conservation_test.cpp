// Conservation laws: with e = 1 and no friction, energy is conserved by the
// integrator to a small bounded error (a lattice whose contacts never open; the
// random packing's 1e5 steps are in elastic_packing_test.cpp, a long test).
#include <gtest/gtest.h>

#include <cmath>

#include "dem_core/probes/energy.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

TEST(ElasticLattice, CompressedLatticeKeepsEnergyWithPermanentContacts) {
  // A dense HCP lattice compressed by 1e-4 of a diameter (xi = 2.5 um, contact
  // forces of 0.2 N: about 1 kPa), jittered and shaken: every grain is in
  // contact all the time.
  const double d = testing::kDiameter, squeeze = 1e-4 * d;
  HcpLattice h = hcp_lattice(4, 4, 8, d, d - squeeze, 0.0, basalt().density_kg_m3);
  Rng rng(7);
  for (std::size_t i = 0; i < h.grains.size(); ++i) {
    h.grains.vx[i] = rng.uniform(-0.05, 0.05);
    h.grains.vy[i] = rng.uniform(-0.05, 0.05);
    h.grains.vz[i] = rng.uniform(-0.05, 0.05);
  }
  // The step follows the stiffest state: the static overlap's equivalent speed.
  const double kn = 4.0 / 3.0 * basalt().effective_modulus_pa() * std::sqrt(0.25 * d);
  const double v_static = speed_for_overlap(testing::pair_mass(0.5 * d), kn, squeeze);
  // Twelve neighbours stiffen the lattice beyond a binary contact: half the
  // default fraction of the collision time.
  const TimeStepChoice dt = automatic_time_step(h.grains, basalt(), v_static + 0.1, 0.01);
  SimulationSettings s = testing::cell_settings(h.lx, h.ly, testing::basalt_contacts(1.0), dt.time_step_s);
  s.domain.bottom_z = -squeeze;
  s.domain.top.mode = TopWallMode::fixed;
  s.domain.top.z = h.top_z + squeeze;
  Simulation sim(s, h.grains);
  const double e0 = EnergyProbe::sample(sim).mechanical();
  double drift = 0;
  for (int k = 0; k < 20; ++k) {
    sim.run(1000);
    drift = std::max(drift, std::fabs(EnergyProbe::sample(sim).mechanical() - e0) / e0);
  }
  EXPECT_LT(drift, 1e-4);
  RecordProperty("energy_drift", std::to_string(drift));
}

}  // namespace
}  // namespace regoseis::dem
