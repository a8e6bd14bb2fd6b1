#include "dem_core/particles.hpp"

#include "dem_core/material.hpp"

namespace regoseis::dem {

void ParticleStore::add(double px, double py, double pz, double r, double density_kg_m3) {
  const double m = sphere_mass(r, density_kg_m3);
  id.push_back(static_cast<std::int64_t>(id.size()));
  x.push_back(px); y.push_back(py); z.push_back(pz);
  image_x.push_back(0); image_y.push_back(0);
  vx.push_back(0); vy.push_back(0); vz.push_back(0);
  wx.push_back(0); wy.push_back(0); wz.push_back(0);
  fx.push_back(0); fy.push_back(0); fz.push_back(0);
  tx.push_back(0); ty.push_back(0); tz.push_back(0);
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));  // solid sphere, I = 2/5 m R^2
}

void ParticleStore::permute(const std::vector<std::int32_t>& order) {
  for_each_array([&order](auto& a) {
    auto copy = a;
    for (std::size_t k = 0; k < order.size(); ++k) a[k] = copy[static_cast<std::size_t>(order[k])];
  });
}

std::vector<std::int32_t> ParticleStore::index_of_ids() const {
  std::vector<std::int32_t> map(size(), -1);
  for (std::size_t i = 0; i < size(); ++i) map[static_cast<std::size_t>(id[i])] = static_cast<std::int32_t>(i);
  return map;
}

}  // namespace regoseis::dem
