// Compiled without loop vectorisation (dem_core/CMakeLists.txt): its vectors
// are written out, four pairs to a register (gather_pair_geometry).
#include "dem_core/pair_geometry.hpp"

#include <algorithm>
#include <cstring>

namespace regoseis::dem {
namespace {

// Four doubles in one register (GCC's and Clang's vector extensions: one AVX
// register on x86-64, two halves where vectors are narrower). A grain's
// GrainKinematics record is three of them: position and radius, velocity,
// spin.
typedef double Four __attribute__((vector_size(32)));
typedef std::int8_t FourShifts __attribute__((vector_size(4)));
static_assert(sizeof(GrainKinematics) == 3 * sizeof(Four) && alignof(GrainKinematics) >= alignof(Four));

/// Row k of a grain's record (0: x, y, z, radius; 1: velocity; 2: spin).
inline Four record_row(const GrainKinematics& g, int k) {
  Four v;
  std::memcpy(&v, reinterpret_cast<const char*>(&g) + sizeof(Four) * k, sizeof v);
  return v;
}

/// Four rows as four columns, c_j[l] = a_l[j]: a 4 x 4 transpose in registers.
struct Columns {
  Four c0, c1, c2, c3;
};
inline Columns transpose(Four a0, Four a1, Four a2, Four a3) {
  const Four t0 = __builtin_shufflevector(a0, a1, 0, 4, 2, 6), t1 = __builtin_shufflevector(a0, a1, 1, 5, 3, 7);
  const Four t2 = __builtin_shufflevector(a2, a3, 0, 4, 2, 6), t3 = __builtin_shufflevector(a2, a3, 1, 5, 3, 7);
  return {__builtin_shufflevector(t0, t2, 0, 1, 4, 5), __builtin_shufflevector(t1, t3, 0, 1, 4, 5),
          __builtin_shufflevector(t0, t2, 2, 3, 6, 7), __builtin_shufflevector(t1, t3, 2, 3, 6, 7)};
}

/// Row k of the records of grains idx[0..3], as columns.
inline Columns rows_of(const GrainKinematics* __restrict kin, const std::int32_t* __restrict idx, int k) {
  return transpose(record_row(kin[idx[0]], k), record_row(kin[idx[1]], k), record_row(kin[idx[2]], k),
                   record_row(kin[idx[3]], k));
}

inline Four images(const std::int8_t* __restrict shift) {
  FourShifts c;
  std::memcpy(&c, shift, sizeof c);
  return __builtin_convertvector(c, Four);
}

inline void store(double* __restrict to, Four v) { std::memcpy(to, &v, sizeof v); }

/// Slots [l, l + 4) of `g` for the pairs (row[k], partner[k]), k < 4.
inline void four_pairs(const GrainKinematics* __restrict kin, const std::int32_t* __restrict row,
                       const std::int32_t* __restrict partner, const std::int8_t* __restrict shx,
                       const std::int8_t* __restrict shy, double lx, double ly, PairGeometry& g, std::int32_t l) {
  const Columns pi = rows_of(kin, row, 0), pj = rows_of(kin, partner, 0);
  const Columns ui = rows_of(kin, row, 1), uj = rows_of(kin, partner, 1);
  const Columns wi = rows_of(kin, row, 2), wj = rows_of(kin, partner, 2);
  // Image first, then the difference: near the seam both terms are small,
  // so wrapping a grain (x -> x - L, exact) leaves dx bit-identical.
  store(g.dx + l, pi.c0 - (pj.c0 + images(shx) * lx));
  store(g.dy + l, pi.c1 - (pj.c1 + images(shy) * ly));
  store(g.dz + l, pi.c2 - pj.c2);
  store(g.ri + l, pi.c3);
  store(g.rj + l, pj.c3);
  store(g.dux + l, ui.c0 - uj.c0);
  store(g.duy + l, ui.c1 - uj.c1);
  store(g.duz + l, ui.c2 - uj.c2);
  store(g.wix + l, wi.c0);
  store(g.wiy + l, wi.c1);
  store(g.wiz + l, wi.c2);
  store(g.wjx + l, wj.c0);
  store(g.wjy + l, wj.c1);
  store(g.wjz + l, wj.c2);
}

}  // namespace

void gather_pair_geometry(const PairIndices s, double lx, double ly, std::int32_t q0, std::int32_t m,
                          PairGeometry& g) {
  static_assert(kPairBlock % 4 == 0);
  std::int32_t l = 0;
  for (; l + 4 <= m; l += 4)
    four_pairs(s.kin, s.row + q0 + l, s.partner + q0 + l, s.shx + q0 + l, s.shy + q0 + l, lx, ly, g, l);
  if (l < m) {
    // The block's last one to three pairs, the last of them repeated into the
    // slots after m, which the laws do not read.
    std::int32_t row[4], partner[4];
    std::int8_t shx[4], shy[4];
    for (int k = 0; k < 4; ++k) {
      const std::int32_t q = q0 + std::min(l + k, m - 1);
      row[k] = s.row[q], partner[k] = s.partner[q], shx[k] = s.shx[q], shy[k] = s.shy[q];
    }
    four_pairs(s.kin, row, partner, shx, shy, lx, ly, g, l);
  }
}

}  // namespace regoseis::dem
