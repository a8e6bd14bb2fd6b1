// Conservation laws over a long run: a random dense packing with e = 1 and no
// friction keeps its energy over 1e5 steps, contacts opening and closing, to a
// small bounded error, and its horizontal momentum to round-off. Labelled long:
// a minute under the sanitizers, which run the shorter conservation tests.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_core/probes/energy.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

struct Totals {
  double energy, px, py, scale;
};

Totals totals(const Simulation& sim) {
  const EnergyBudget e = EnergyProbe::sample(sim);
  const ParticleStore& p = sim.particles();
  Totals t{e.mechanical(), 0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    t.px += p.mass[i] * p.vx[i];
    t.py += p.mass[i] * p.vy[i];
    t.scale += p.mass[i] * std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  }
  return t;
}

TEST(ElasticPacking, EnergyDriftBelow1e4Over1e5StepsAndMomentumToRoundOff) {
  // A random dense packing: 600 polydisperse grains (2-3 cm) packed at random
  // to a packing fraction of 0.58 by overlap removal (packing.hpp), in a
  // 15 x 15 cm periodic cell between fixed walls. The packer leaves overlaps of
  // up to 1e-4 of a radius, so it starts with five contacts per grain and a
  // random prestress that it releases into motion; random velocities of up to
  // 3 mm/s per component on top. e = 1, no friction.
  Rng rng(20261213);
  const double lx = 0.15, ly = 0.15, phi = 0.58;
  const double grain_volume = 600 * 4.0 / 3.0 * 3.14159265 * 2.03e-6;  // <r^3> = 2.03 cm^3 for d in [2, 3] cm
  const double height = grain_volume / (lx * ly * phi);
  ParticleStore p = relaxed_random_packing(600, 0.02, 0.03, lx, ly, 0.0, height, basalt().density_kg_m3, 1e-4, rng);
  double px = 0, py = 0, mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = rng.uniform(-0.003, 0.003);
    p.vy[i] = rng.uniform(-0.003, 0.003);
    p.vz[i] = rng.uniform(-0.003, 0.003);
    px += p.mass[i] * p.vx[i];
    py += p.mass[i] * p.vy[i];
    mass += p.mass[i];
  }
  for (std::size_t i = 0; i < p.size(); ++i) {  // no net horizontal drift
    p.vx[i] -= px / mass;
    p.vy[i] -= py / mass;
  }
  SimulationSettings s = testing::cell_settings(lx, ly, testing::basalt_contacts(1.0), 1e-6);
  s.domain.top.mode = TopWallMode::fixed;
  s.domain.top.z = height;
  // The step follows the largest relative speed expected: the static overlaps'
  // equivalent speed (timestep.hpp) plus twice the shaking.
  double xi_max = 0;
  const Simulation probe(s, p);
  for (double xi : probe.forces().overlap) xi_max = std::max(xi_max, xi);
  const double kn = 4.0 / 3.0 * basalt().effective_modulus_pa() * std::sqrt(0.25 * 0.02);
  const double v = speed_for_overlap(testing::pair_mass(0.01), kn, xi_max) + 2 * std::sqrt(3.0) * 0.003;
  const TimeStepChoice dt = automatic_time_step(p, basalt(), v);
  s.time_step_s = dt.time_step_s;
  Simulation sim(s, p);
  const Totals t0 = totals(sim);
  double start_contacts = 0;
  for (double xi : sim.forces().overlap) start_contacts += xi > 0;
  EXPECT_GT(2 * start_contacts / 600, 4.0) << "the packing must start dense: contacts per grain";
  double drift = 0, momentum = 0, contacts = 0;
  const int samples = 100;
  for (int k = 0; k < samples; ++k) {
    sim.run(1000);
    const Totals t = totals(sim);
    drift = std::max(drift, std::fabs(t.energy - t0.energy) / t0.energy);
    momentum = std::max(momentum, std::max(std::fabs(t.px - t0.px), std::fabs(t.py - t0.py)) / t0.scale);
    for (double xi : sim.forces().overlap) contacts += xi > 0;
  }
  EXPECT_EQ(sim.step_count(), 100000);
  EXPECT_LT(drift, 1e-4) << "relative energy drift over 1e5 steps";
  EXPECT_LT(momentum, 1e-13) << "horizontal momentum relative to sum m|v|";
  RecordProperty("energy_drift", std::to_string(drift));
  RecordProperty("momentum_error", std::to_string(momentum));
  RecordProperty("start_coordination", std::to_string(2 * start_contacts / 600));
  RecordProperty("mean_coordination", std::to_string(2 * contacts / samples / 600));
  RecordProperty("time_step_s", std::to_string(dt.time_step_s));
  EXPECT_LT(std::fabs(EnergyProbe::sample(sim).damping_work), 1e-15 * t0.energy) << "e = 1 dissipates nothing";
}

}  // namespace
}  // namespace regoseis::dem
