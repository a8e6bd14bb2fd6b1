// A pressure-controlled top wall: the packing beneath it carries the set
// pressure down to the bottom wall, and its stress tensor agrees.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_core/probes/packing.hpp"
#include "dem_core/probes/stress.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

struct PistonResult {
  double top, bottom, stress_zz, asymmetry, unbalanced;
};

/// An HCP lattice of 4 x 4 x 6 touching 2.5 cm grains under a piston at P,
/// no gravity, relaxed with background drag until at rest.
PistonResult press(double pressure) {
  const double d = testing::kDiameter;
  HcpLattice h = hcp_lattice(4, 4, 6, d, d, 0.0, basalt().density_kg_m3);
  const double area = h.lx * h.ly;
  // Stiffest state expected: the contact overlap under P, as a speed.
  const double force = pressure * area / 16 / 3 / std::sqrt(2.0 / 3.0);  // per contact, 3 below each grain
  const double kn = 4.0 / 3.0 * basalt().effective_modulus_pa() * std::sqrt(0.25 * d);
  const double xi = std::cbrt((force / kn) * (force / kn));
  const double dt = automatic_time_step(h.grains, basalt(), speed_for_overlap(testing::pair_mass(0.5 * d), kn, xi) + 1e-3).time_step_s;
  SimulationSettings s = testing::cell_settings(h.lx, h.ly, testing::basalt_contacts(0.5, TangentialModel::mindlin), dt);
  s.domain.top.mode = TopWallMode::piston;
  s.domain.top.z = h.top_z;
  const double column_mass = 96 * h.grains.mass[0];
  s.domain.top.piston = Piston{pressure, column_mass, 0.0};
  // The column's lowest mode: stiffness ~ area * rho v^2 / H with v from the
  // contacts; critical damping of the piston against it.
  const double v_wave = d * std::sqrt(1.5 * kn * std::sqrt(xi) / h.grains.mass[0]);
  const double k_col = h.grains.mass[0] / (d * d * d) * v_wave * v_wave * area / h.top_z;
  s.domain.top.piston.damping_n_s_m = 2 * std::sqrt(k_col * 2 * column_mass);
  s.background_damping = 2 * v_wave / h.top_z;  // of the order of the lowest mode's frequency
  Simulation sim(s, h.grains);
  const long steps = static_cast<long>(40 * h.top_z / v_wave / dt);
  sim.run(steps);
  const PackingState ps = PackingProbe::sample(sim);
  const StressTensor st = StressProbe::container(sim);
  return {ps.top_force_n / area, ps.bottom_force_n / area, st.zz(), st.asymmetry(), ps.unbalanced_force_ratio};
}

TEST(Piston, PackingReachesSetPressureAt1PaAnd10kPa) {
  for (double p : {1.0, 1e4}) {
    const PistonResult r = press(p);
    EXPECT_NEAR(r.top / p, 1.0, 0.01) << "top wall at " << p << " Pa";
    EXPECT_NEAR(r.bottom / p, 1.0, 0.01) << "bottom wall at " << p << " Pa";
  }
}

TEST(StressProbe, StaticPackingHasVerticalStressPAndIsSymmetric) {
  for (double p : {1.0, 1e4}) {
    const PistonResult r = press(p);
    EXPECT_NEAR(r.stress_zz / p, 1.0, 0.02) << p << " Pa";
    EXPECT_LT(r.asymmetry, 0.02) << p << " Pa";
  }
}

// Static equilibrium: every grain's contact forces cancel, so the mean
// unbalanced force is a small fraction of the mean contact force (7e-8 at 1 Pa
// and 3e-10 at 10 kPa after this relaxation; a creeping random column is at
// 1e-3 and above).
TEST(UnbalancedForce, StaticPackingUnderPressureIsInEquilibrium) {
  for (double p : {1.0, 1e4}) EXPECT_LT(press(p).unbalanced, 1e-6) << p << " Pa";
}

// Two overlapping grains and nothing else: each feels its one contact force
// unopposed, so the mean unbalanced force equals the mean contact force.
TEST(UnbalancedForce, LonePairIsEntirelyUnbalanced) {
  ParticleStore grains;
  const double rho = basalt().density_kg_m3, r = testing::kRadius;
  grains.add(0.1, 0.1, 0.1, r, rho);
  grains.add(0.1, 0.1 + 2 * r - 1e-6, 0.1, r, rho);  // touching sideways, 1 um overlap
  Simulation sim(testing::cell_settings(0.2, 0.2, testing::basalt_contacts(0.5), 1e-7), grains);
  const PackingState ps = PackingProbe::sample(sim);
  EXPECT_NEAR(ps.unbalanced_force_ratio, 1.0, 1e-12);
  EXPECT_NEAR(ps.coordination, 1.0, 1e-12);
}

}  // namespace
}  // namespace regoseis::dem
