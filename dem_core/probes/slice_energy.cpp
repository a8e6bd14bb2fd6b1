#include "dem_core/probes/slice_energy.hpp"

namespace regoseis::dem {

std::vector<double> SliceEnergyProbe::sample(const ParticleStore& p) const {
  std::vector<double> e(static_cast<std::size_t>(slices.count), 0.0);
  // Serial sum in index order: reproducible for any thread count.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    const double w2 = p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i];
    const double inertia = p.inv_inertia[i] > 0 ? 1.0 / p.inv_inertia[i] : 0.0;
    e[slices.slice_of(p.z[i])] += 0.5 * p.mass[i] * v2 + 0.5 * inertia * w2;
  }
  return e;
}

}  // namespace regoseis::dem
