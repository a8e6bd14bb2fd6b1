// The cell/Verlet list against brute force, and contact history carried over
// rebuilds, re-sorting and the periodic seam.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "common/errors.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

std::set<std::pair<std::int64_t, std::int64_t>> brute_force_pairs(const ParticleStore& p, const Domain& d,
                                                                  double skin) {
  std::set<std::pair<std::int64_t, std::int64_t>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      dx -= d.lx * std::round(dx / d.lx);
      dy -= d.ly * std::round(dy / d.ly);
      const double dz = p.z[i] - p.z[j], reach = p.radius[i] + p.radius[j] + skin;
      if (dx * dx + dy * dy + dz * dz < reach * reach)
        out.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
    }
  return out;
}

TEST(NeighborList, MatchesBruteForceIncludingPeriodicImages) {
  Rng rng(11);
  Domain d;
  d.lx = 0.1;
  d.ly = 0.12;
  ParticleStore p = random_insertion(300, 0.01, 0.03, d.lx, d.ly, 0.0, 0.2, 3200, rng);
  // Shift some grains outside the cell: the build must wrap them.
  for (std::size_t i = 0; i < p.size(); i += 7) p.x[i] += d.lx;
  for (std::size_t i = 3; i < p.size(); i += 11) p.y[i] -= d.ly;
  NeighborSettings s{0.004};
  sort_by_cell(p, d, s);
  NeighborList nl;
  build_pairs(p, d, s, nl);
  std::set<std::pair<std::int64_t, std::int64_t>> listed;
  for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i)
    for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
      const auto j = static_cast<std::size_t>(nl.partner[q]);
      EXPECT_GT(j, i) << "half list: partner after row";
      // The stored image must be the one at which the pair is close.
      const double dx = p.x[i] - p.x[j] - nl.shift_x[q] * d.lx, dy = p.y[i] - p.y[j] - nl.shift_y[q] * d.ly;
      EXPECT_LT(std::hypot(dx, dy), p.radius[i] + p.radius[j] + s.skin_m + 1e-12);
      EXPECT_TRUE(listed.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])}).second)
          << "pair listed twice";
    }
  EXPECT_EQ(listed, brute_force_pairs(p, d, s.skin_m));
  // Incoming index is the transpose.
  std::size_t incoming = 0;
  for (std::size_t j = 0; j + 1 < nl.incoming_offsets.size(); ++j)
    for (std::int32_t r = nl.incoming_offsets[j]; r < nl.incoming_offsets[j + 1]; ++r, ++incoming)
      EXPECT_EQ(static_cast<std::size_t>(nl.partner[nl.incoming[r]]), j);
  EXPECT_EQ(incoming, nl.pairs());
}

TEST(NeighborList, RejectsCellNarrowerThanThreeCutoffs) {
  Rng rng(3);
  Domain d;
  d.lx = 0.05;
  d.ly = 0.2;
  ParticleStore p = random_insertion(20, 0.02, 0.02, d.lx, d.ly, 0.0, 0.2, 3200, rng);
  EXPECT_THROW(sort_by_cell(p, d, NeighborSettings{0.002}), ConfigError);
}

}  // namespace
}  // namespace regoseis::dem
