// The column before it settles (docs/method.md §2, step 1): the packing as
// generated or given, its periodic cell, and the piston sized for it.
#include "column/protocol.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "column/phase_runner.hpp"
#include "common/errors.hpp"
#include "dem_core/laws/hertz_normal.hpp"
#include "dem_core/packing.hpp"

namespace regoseis::column {

using namespace dem;

namespace {

/// The scene's mean grain diameter [m].
double mean_diameter(const ColumnScene& s) {
  if (s.packing.kind == PackingKind::file) return detail::mean_grain_diameter(s.packing.data->grains);
  return s.packing.kind == PackingKind::rcp ? 0.5 * (s.packing.diameter_min_m + s.packing.diameter_max_m)
                                            : s.packing.diameter_m;
}

/// Wave speed of an HCP crystal of diameter d under vertical stress P, from
/// its Hertz contacts: a grain carries P (sqrt(3)/2) d^2 on three contacts at
/// cos(theta) = sqrt(2/3); k_eff = (3/2) k_n xi^(1/2); c = d sqrt(k_eff / m).
/// An estimate for sizing dampers, not a result.
double crystal_wave_speed(const Material& m, double d, double pressure) {
  const double r = 0.5 * d;
  const double kn = HertzNormal::stiffness(m.effective_modulus_pa(), 0.5 * r);
  const double f = pressure * std::sqrt(3.0) / 2 * d * d / (3 * std::sqrt(2.0 / 3.0));
  const double xi = HertzNormal::overlap_at_force(kn, f);
  return d * std::sqrt(HertzNormal::contact_stiffness(kn, xi) / sphere_mass(r, m.density_kg_m3));
}

}  // namespace

InitialColumn build_initial_column(const ColumnScene& scene) {
  scene.validate();
  const PackingSpec& p = scene.packing;
  const double rho = scene.material.density_kg_m3;
  InitialColumn c;
  if (p.kind == PackingKind::file) {
    // The given grains as they stand (positions, radii, velocities, images),
    // with masses from the scene's density (validate() checked that the file's
    // agree), the cell shifted to start at x = y = 0 (no shift when it does:
    // the grains stay bit for bit those of the file).
    const ParticleStore& g = p.data->grains;
    const LammpsBox& b = p.data->box;
    c.lx = b.xhi - b.xlo;
    c.ly = b.yhi - b.ylo;
    c.top_z = p.top_wall_z_m;
    for (std::size_t i = 0; i < g.size(); ++i) {
      c.grains.add(b.xlo == 0 ? g.x[i] : g.x[i] - b.xlo, b.ylo == 0 ? g.y[i] : g.y[i] - b.ylo, g.z[i], g.radius[i], rho);
      const std::size_t k = c.grains.size() - 1;
      c.grains.image_x[k] = g.image_x[i], c.grains.image_y[k] = g.image_y[i];
      c.grains.vx[k] = g.vx[i], c.grains.vy[k] = g.vy[i], c.grains.vz[k] = g.vz[i];
      c.grains.wx[k] = g.wx[i], c.grains.wy[k] = g.wy[i], c.grains.wz[k] = g.wz[i];
    }
  } else if (p.kind == PackingKind::hcp) {
    // Exactly touching lattice, bottom layer on the bottom wall.
    HcpLattice h = hcp_lattice(p.sites_x, p.sites_y, p.layers, p.diameter_m, p.diameter_m, 0.0, rho);
    c.grains = std::move(h.grains);
    c.lx = h.lx;
    c.ly = h.ly;
    c.top_z = h.top_z;
  } else {
    // Size a square cell so that the settled column stands about the target
    // height, then pack the grains at random, a little looser (0.58), in a taller box.
    const double volume = random_grain_volume_m3(p);
    const double area = volume / (p.settled_packing_fraction * p.target_height_m);
    c.lx = c.ly = cell_width_m(scene);  // sqrt(area)
    const double reach = 3 * (p.diameter_max_m + scene.numerics.skin_m);
    if (c.lx < reach)
      throw ConfigError("packing.grains", "enough grains for a periodic cell at least " + format_value(reach) +
                                              " m wide at the target height (three neighbour cells)",
                        std::to_string(p.grains) + " grains give a cell of " + format_value(c.lx) + " m");
    const double start_fraction = std::min(0.58, p.settled_packing_fraction - 0.02);
    c.top_z = volume / (area * start_fraction);
    Rng rng(p.seed);
    c.grains = relaxed_random_packing(p.grains, p.diameter_min_m, p.diameter_max_m, c.lx, c.ly, 0.0, c.top_z,
                                      rho, 1e-3, rng);
  }
  return c;
}

PistonChoice choose_piston(const ColumnScene& scene, const InitialColumn& column) {
  PistonChoice c;
  const double d = mean_diameter(scene);
  const double m_col = detail::total_mass(column.grains);
  const double height = column.top_z;
  c.mass_kg = scene.protocol.piston_mass_kg > 0 ? scene.protocol.piston_mass_kg : m_col * d / height;
  c.wave_speed_m_s = crystal_wave_speed(scene.material, d, scene.protocol.overburden_pa);
  // The column as a bar fixed at the bottom with the piston on top: stiffness
  // A rho c^2 / H = m_col c^2 / H^2, effective mass M + m_col/3; critical damping
  // 2 sqrt(K M_eff). Its quarter-wave frequency pi c / (2 H) sets the drag.
  const double k_col = m_col * c.wave_speed_m_s * c.wave_speed_m_s / (height * height);
  c.damping_n_s_m = 2 * std::sqrt(k_col * (c.mass_kg + m_col / 3));
  c.lowest_mode_rad_s = std::numbers::pi * c.wave_speed_m_s / (2 * height);
  return c;
}

}  // namespace regoseis::column
