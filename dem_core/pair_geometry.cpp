// Compiled without loop vectorisation (dem_core/CMakeLists.txt): see
// gather_pair_geometry.
#include "dem_core/pair_geometry.hpp"

namespace regoseis::dem {

void gather_pair_geometry(const PairIndices s, double lx, double ly, std::int32_t q0, std::int32_t m,
                          PairGeometry& g) {
  for (std::int32_t l = 0; l < m; ++l) {
    const std::int32_t q = q0 + l;
    const GrainKinematics& gi = s.kin[s.row[q]];
    const GrainKinematics& gj = s.kin[s.partner[q]];
    // Image first, then the difference: near the seam both terms are small,
    // so wrapping a grain (x -> x - L, exact) leaves dx bit-identical.
    g.dx[l] = gi.x - (gj.x + s.shx[q] * lx);
    g.dy[l] = gi.y - (gj.y + s.shy[q] * ly);
    g.dz[l] = gi.z - gj.z;
    g.ri[l] = gi.radius;
    g.rj[l] = gj.radius;
    g.dux[l] = gi.ux - gj.ux;
    g.duy[l] = gi.uy - gj.uy;
    g.duz[l] = gi.uz - gj.uz;
    g.wix[l] = gi.uwx;
    g.wiy[l] = gi.uwy;
    g.wiz[l] = gi.uwz;
    g.wjx[l] = gj.uwx;
    g.wjy[l] = gj.uwy;
    g.wjz[l] = gj.uwz;
  }
}

}  // namespace regoseis::dem
