// The pair loop runs its pairs in blocks (pair_loop.hpp, pair_geometry.hpp):
// every pair of a list longer than several blocks, tail included, gets its own
// contact, computed from its own two grains.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "dem_core/laws/hertz_normal.hpp"
#include "dem_core/pair_geometry.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

using testing::kRadius;

TEST(PairBlocks, EveryPairOfAListOfSeveralBlocksGetsTheHertzForceOfItsOwnOverlap) {
  // 2.3 blocks of isolated pairs at rest on a grid, each pair stacked in z at
  // its own overlap: nothing moves, so each contact is Hertz's elastic force
  // k_n xi^(3/2), with R* = R/2 (Johnson 1985, eq. 4.23).
  const int pairs = 2 * kPairBlock + kPairBlock / 3, side = 18;
  const double spacing = 5 * kRadius, cell = side * spacing, z0 = 0.3;
  ParticleStore p;
  const double rho = basalt().density_kg_m3;
  for (int k = 0; k < pairs; ++k) {
    const double x = (k % side + 0.5) * spacing, y = (k / side + 0.5) * spacing;
    const double xi = 1e-7 * (1 + k);  // every pair's own overlap [m]
    p.add(x, y, z0, kRadius, rho);
    p.add(x, y, z0 + 2 * kRadius - xi, kRadius, rho);
  }
  const ContactModel m = testing::basalt_contacts(0.5);
  const Simulation sim(testing::cell_settings(cell, cell, m, 1e-6), p);
  const NeighborList& nl = sim.neighbors();
  const ParticleStore& g = sim.particles();
  const ContactForces& f = sim.forces();
  ASSERT_EQ(nl.pairs(), static_cast<std::size_t>(pairs)) << "each grain lists its partner only";
  const double k_n = HertzNormal::stiffness(m.material.effective_modulus_pa(), 0.5 * kRadius);
  std::set<long> overlaps_seen;
  for (std::size_t q = 0; q < nl.pairs(); ++q) {
    const auto i = static_cast<std::size_t>(nl.row[q]), j = static_cast<std::size_t>(nl.partner[q]);
    ASSERT_EQ(g.x[i], g.x[j]) << "pair " << q << " joins two stacks";
    const double xi = 2 * kRadius - std::fabs(g.z[i] - g.z[j]);
    EXPECT_NEAR(f.overlap[q], xi, 1e-15) << "pair " << q;
    const double fn = std::sqrt(f.fx[q] * f.fx[q] + f.fy[q] * f.fy[q] + f.fz[q] * f.fz[q]);
    EXPECT_NEAR(fn, k_n * std::pow(xi, 1.5), 1e-9 * k_n * std::pow(xi, 1.5)) << "pair " << q;
    overlaps_seen.insert(std::lround(xi / 1e-7));
  }
  EXPECT_EQ(overlaps_seen.size(), static_cast<std::size_t>(pairs)) << "every pair once";
}

}  // namespace
}  // namespace regoseis::dem
