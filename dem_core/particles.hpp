// Grain state as a structure of arrays, one flat array per quantity, indexed by
// position in the store. Grains keep a stable id across the re-sorting that the
// neighbour search does for locality; index_of(id) maps back.
#pragma once

#include <cstdint>
#include <vector>

#include "dem_core/vec3.hpp"

namespace regoseis::dem {

struct ParticleStore {
  std::vector<std::int64_t> id;         // stable identity, 0..N-1 at creation
  std::vector<double> x, y, z;          // centre [m]; x, y wrapped into the cell at rebuilds
  std::vector<std::int32_t> image_x, image_y;  // periodic images crossed (unwrapped x = x + image_x Lx)
  std::vector<double> vx, vy, vz;       // velocity [m/s]
  std::vector<double> wx, wy, wz;       // angular velocity [rad/s]
  std::vector<double> fx, fy, fz;       // total force of the last evaluation [N]
  std::vector<double> tx, ty, tz;       // total torque of the last evaluation [N m]
  std::vector<double> radius;           // [m]
  std::vector<double> mass;             // [kg]
  std::vector<double> inv_mass;         // 1/m [1/kg]; 0 freezes translation
  std::vector<double> inv_inertia;      // 1/I = 1/(2/5 m R^2) [1/(kg m^2)]; 0 freezes rotation

  std::size_t size() const { return id.size(); }

  /// Appends a grain of the given radius and density at rest at (px, py, pz).
  void add(double px, double py, double pz, double r, double density_kg_m3);

  /// Reorders every per-grain array: new index k holds old index order[k].
  void permute(const std::vector<std::int32_t>& order);

  /// index_of[id] = current index (ids are 0..N-1).
  std::vector<std::int32_t> index_of_ids() const;

  Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  Vec3 spin(std::size_t i) const { return {wx[i], wy[i], wz[i]}; }
  void set_velocity(std::size_t i, Vec3 v) { vx[i] = v.x; vy[i] = v.y; vz[i] = v.z; }
  void set_spin(std::size_t i, Vec3 w) { wx[i] = w.x; wy[i] = w.y; wz[i] = w.z; }

  /// Applies f(name, array) to every per-grain array: the one list of fields,
  /// so that permute, checkpoints and comparisons never miss one.
  template <class F>
  void for_each_named_array(F&& f) {
    f("id", id); f("x", x); f("y", y); f("z", z); f("image_x", image_x); f("image_y", image_y);
    f("vx", vx); f("vy", vy); f("vz", vz); f("wx", wx); f("wy", wy); f("wz", wz);
    f("fx", fx); f("fy", fy); f("fz", fz); f("tx", tx); f("ty", ty); f("tz", tz);
    f("radius", radius); f("mass", mass); f("inv_mass", inv_mass); f("inv_inertia", inv_inertia);
  }
  template <class F>
  void for_each_array(F&& f) {
    for_each_named_array([&f](const char*, auto& a) { f(a); });
  }
  template <class F>
  void for_each_array(F&& f) const {
    const_cast<ParticleStore*>(this)->for_each_array(
        [&f](auto& a) { f(static_cast<const std::decay_t<decltype(a)>&>(a)); });
  }
};

}  // namespace regoseis::dem
