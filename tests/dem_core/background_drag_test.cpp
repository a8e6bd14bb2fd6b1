// The relaxation's background drag F = -c m v, T = -c I w: a free grain's speed
// and spin both decay as exp(-c t), and the energy ledger books what they lose.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_core/probes/energy.hpp"
#include "dem_core/simulation.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

TEST(BackgroundDrag, FreeGrainLosesSpeedAndSpinAsExpMinusCt) {
  ParticleStore grains;
  grains.add(0.1, 0.1, 0.1, testing::kRadius, basalt().density_kg_m3);
  grains.vx[0] = 0.3;
  grains.wy[0] = 20.0;
  const double c = 100.0, dt = 1e-6;  // c dt = 1e-4: the scheme's error is of that order
  SimulationSettings s = testing::cell_settings(0.2, 0.2, testing::basalt_contacts(0.5, TangentialModel::mindlin), dt);
  s.background_damping = c;
  Simulation sim(s, grains);
  const double e0 = EnergyProbe::sample(sim).mechanical();
  const long steps = 10000;  // c t = 1
  sim.run(steps);
  const double decay = std::exp(-c * dt * static_cast<double>(steps));
  const ParticleStore& p = sim.particles();
  EXPECT_NEAR(p.vx[0] / 0.3, decay, 1e-3 * decay) << "speed";
  EXPECT_NEAR(p.wy[0] / 20.0, decay, 1e-3 * decay) << "spin";
  double booked = 0;
  for (double w : sim.ledger().background_work) booked += w;
  const double lost = EnergyProbe::sample(sim).mechanical() - e0;
  EXPECT_NEAR(booked / lost, 1.0, 1e-3) << "the ledger books the drag's work on speed and spin";
}

}  // namespace
}  // namespace regoseis::dem
