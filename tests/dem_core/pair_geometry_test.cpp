// The pair loop's first pass (pair_geometry.hpp) copies each pair's geometry
// into its slot of the block: four pairs at a time through transposed records,
// the block's last one to three pairs through the same path. Whatever the
// block's length, every slot must hold its own pair's values, as the
// definitions give them one pair at a time.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "dem_core/pair_geometry.hpp"

namespace regoseis::dem {
namespace {

TEST(PairGeometry, EverySlotHoldsItsOwnPairsGeometryForEveryBlockLength) {
  // Grains whose every field differs from every other grain's, pairs joining
  // arbitrary grains through all nine periodic images.
  constexpr int kGrains = 37;
  std::vector<GrainKinematics> kin(kGrains);
  for (int i = 0; i < kGrains; ++i) {
    const double a = 1.0 + 0.013 * i;
    kin[i] = GrainKinematics{a, 2 * a + 0.1, 3 * a - 0.2, 0.01 + 1e-4 * i, -a, 0.5 * a, 0.25 - a, 0.0,
                             7 * a, -3 * a, 0.125 * a, 0.0};
  }
  constexpr int kPairs = kPairBlock + 9;
  std::vector<std::int32_t> row(kPairs), partner(kPairs);
  std::vector<std::int8_t> shx(kPairs), shy(kPairs);
  std::uint32_t state = 12345;  // a linear congruential sequence (Numerical Recipes' constants)
  auto next_grain = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<std::int32_t>(state >> 16) % kGrains;
  };
  for (int q = 0; q < kPairs; ++q) {
    row[q] = next_grain();
    partner[q] = next_grain();
    shx[q] = static_cast<std::int8_t>(q % 3 - 1);
    shy[q] = static_cast<std::int8_t>(q / 3 % 3 - 1);
  }
  const double lx = 0.275, ly = 0.3125;
  const PairIndices s{kin.data(), row.data(), partner.data(), shx.data(), shy.data()};
  for (const std::int32_t q0 : {0, 5}) {
    for (std::int32_t m = 1; m <= kPairBlock && q0 + m <= kPairs; ++m) {
      PairGeometry g;
      gather_pair_geometry(s, lx, ly, q0, m, g);
      for (std::int32_t l = 0; l < m; ++l) {
        const std::int32_t q = q0 + l;
        const GrainKinematics &a = kin[row[q]], &b = kin[partner[q]];
        SCOPED_TRACE(::testing::Message() << "block of " << m << " from pair " << q0 << ", slot " << l);
        // Exact: the same operations on the same values, in the same order.
        ASSERT_EQ(g.dx[l], a.x - (b.x + shx[q] * lx));
        ASSERT_EQ(g.dy[l], a.y - (b.y + shy[q] * ly));
        ASSERT_EQ(g.dz[l], a.z - b.z);
        ASSERT_EQ(g.ri[l], a.radius);
        ASSERT_EQ(g.rj[l], b.radius);
        ASSERT_EQ(g.dux[l], a.ux - b.ux);
        ASSERT_EQ(g.duy[l], a.uy - b.uy);
        ASSERT_EQ(g.duz[l], a.uz - b.uz);
        ASSERT_EQ(g.wix[l], a.uwx);
        ASSERT_EQ(g.wiy[l], a.uwy);
        ASSERT_EQ(g.wiz[l], a.uwz);
        ASSERT_EQ(g.wjx[l], b.uwx);
        ASSERT_EQ(g.wjy[l], b.uwy);
        ASSERT_EQ(g.wjz[l], b.uwz);
      }
    }
  }
}

}  // namespace
}  // namespace regoseis::dem
