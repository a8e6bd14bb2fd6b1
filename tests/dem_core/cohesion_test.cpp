// Rumpf cohesion: a contact holds up to its pull-off force pi d^2 sigma_t /
// (phi Z) and no more; the attraction is conservative (creates no energy).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem_core/laws/cohesion.hpp"
#include "dem_core/laws/hertz_normal.hpp"
#include "dem_core/probes/energy.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

using testing::kRadius;

/// Grain B hangs below a fixed grain A, held by cohesion alone against a pull
/// of `load` newtons (gravity on B). B starts at rest at the overlap where the
/// attraction balances Hertz and the load, F_c = k_n xi^(3/2) + load, beyond
/// the ramp, so a load below the pull-off force is a true equilibrium and a
/// load above it has none. Returns the gap (negative = overlap) after 4 ms.
double gap_after_load(double tensile_pa, double load) {
  const double mass = sphere_mass(kRadius, basalt().density_kg_m3);
  RumpfCohesion law;
  law.tensile_strength_pa = tensile_pa;
  const double r_eff = 0.5 * kRadius;
  const double k_n = HertzNormal::stiffness(basalt().effective_modulus_pa(), r_eff);
  const double f_c = tensile_pa > 0 ? law.plateau_force(r_eff) : 0.0;
  // With a load beyond F_c - k_n w^(3/2) (the pull-off force) no balance exists;
  // start at the ramp's edge, where the attraction is strongest.
  const double w = tensile_pa > 0 ? law.ramp_width(f_c, k_n) : 0.0;
  const double xi0 = std::max(w, std::cbrt(std::pow(std::max(f_c - load, 0.0) / k_n, 2.0)));

  ParticleStore p;
  p.add(0.05, 0.05, 0.08, kRadius, basalt().density_kg_m3);                    // A, frozen
  p.add(0.05, 0.05, 0.08 - 2 * kRadius + xi0, kRadius, basalt().density_kg_m3);  // B
  p.inv_mass[0] = 0;
  p.inv_inertia[0] = 0;
  ContactModel m = testing::basalt_contacts(0.5);
  m.tensile_strength_pa = tensile_pa;
  SimulationSettings s = testing::cell_settings(0.1, 0.1, m, 2e-7);
  s.gravity = Vec3{0, 0, -load / mass};
  Simulation sim(s, p);
  sim.run(20000);  // 4 ms: hundreds of periods of the bound pair
  const auto idx = sim.particles().index_of_ids();
  return (sim.particles().z[idx[0]] - sim.particles().z[idx[1]]) - 2 * kRadius;
}

TEST(RumpfCohesion, ContactHoldsBelowPullOffForceAndLetsGoAbove) {
  const double sigma = 1000.0;
  RumpfCohesion law;
  law.tensile_strength_pa = sigma;
  const double pull_off = law.pull_off_force(0.5 * kRadius);
  // Rumpf: F_p = pi d^2 sigma / (phi Z) with d = 2R, phi = 0.6, Z = 6.
  EXPECT_NEAR(pull_off, std::numbers::pi * 4 * kRadius * kRadius * sigma / 3.6, 1e-12);
  EXPECT_LT(gap_after_load(sigma, 0.97 * pull_off), 0) << "3% below the pull-off force it holds";
  // Once free, B falls under the load: after 4 ms it is far beyond any overlap.
  EXPECT_GT(gap_after_load(sigma, 1.03 * pull_off), 1e-6) << "3% above it lets go";
  EXPECT_GT(gap_after_load(0.0, 1.03 * pull_off), 1e-6) << "without cohesion nothing holds";
}

TEST(RumpfCohesion, AttractionCreatesNoEnergy) {
  // Two cohesive grains colliding elastically, again and again (a cohesive
  // pair bound by the attraction oscillates): e = 1, no friction, so kinetic +
  // Hertz + cohesive energy must stay constant.
  ParticleStore p;
  p.add(0.05 - kRadius, 0.05, 0.05, kRadius, basalt().density_kg_m3);
  p.add(0.05 + kRadius, 0.05, 0.05, kRadius, basalt().density_kg_m3);
  p.vx[0] = 2e-4;
  p.vx[1] = -2e-4;
  ContactModel m = testing::basalt_contacts(1.0);
  m.tensile_strength_pa = 1000.0;
  Simulation sim(testing::cell_settings(0.1, 0.1, m, 1e-7), p);
  const EnergyBudget e0 = EnergyProbe::sample(sim);
  double worst = 0, least_cohesive = 0;
  for (int k = 0; k < 200; ++k) {
    sim.run(500);
    const EnergyBudget e = EnergyProbe::sample(sim);
    worst = std::max(worst, std::fabs(e.mechanical() - e0.mechanical()));
    least_cohesive = std::min(least_cohesive, e.cohesive);
  }
  EXPECT_LT(least_cohesive, 0) << "the pair must be held by cohesion for the test to mean anything";
  EXPECT_LT(worst, 1e-3 * e0.kinetic) << "energy drift relative to the pair's kinetic energy";
}

}  // namespace
}  // namespace regoseis::dem
