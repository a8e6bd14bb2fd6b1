#include "dem_core/packing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/errors.hpp"
#include "dem_core/neighbor_list.hpp"

namespace regoseis::dem {

HcpLattice hcp_lattice(int nx, int ny, int layers, double diameter, double spacing, double bottom_gap,
                       double density_kg_m3) {
  if (nx < 1 || ny < 2 || ny % 2 != 0 || layers < 1)
    throw ConfigError("packing.hcp_sites", "nx >= 1, an even ny >= 2 and layers >= 1",
                      std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(layers));
  HcpLattice h;
  const double a = spacing, row = a * std::sqrt(3.0) / 2.0;
  h.layer_spacing = a * std::sqrt(2.0 / 3.0);
  h.lx = nx * a;
  h.ly = ny * row;
  const double r = 0.5 * diameter;
  for (int k = 0; k < layers; ++k) {
    // B layers sit over the centroids of A-layer triangles: offset (a/2, row/3).
    const double ox = (k % 2) ? 0.5 * a : 0.0, oy = (k % 2) ? row / 3.0 : 0.0;
    const double zc = r + bottom_gap + k * h.layer_spacing;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double x = (i + 0.5 * (j % 2)) * a + ox + 0.25 * a, y = (j + 0.25) * row + oy;
        x = std::fmod(x, h.lx);
        y = std::fmod(y, h.ly);
        h.grains.add(x, y, zc, r, density_kg_m3);
      }
    h.top_z = zc + r;
  }
  return h;
}

ParticleStore random_insertion(int count, double d_min, double d_max, double lx, double ly, double z_bottom,
                               double height, double density_kg_m3, Rng& rng) {
  if (!(d_min > 0 && d_max >= d_min))
    throw ConfigError("packing.diameter_m", "0 < minimum <= maximum diameter [m]",
                      format_value(d_min) + " to " + format_value(d_max));
  // A grid of cells no smaller than d_max: an overlap can only involve the 27
  // cells around a candidate.
  const double cell = d_max;
  const int nx = std::max(1, static_cast<int>(lx / cell)), ny = std::max(1, static_cast<int>(ly / cell));
  const int nz = std::max(1, static_cast<int>(height / cell) + 1);
  const double cx = lx / nx, cy = ly / ny;
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(nx) * ny * nz);
  ParticleStore p;
  auto cell_index = [&](double x, double y, double z) {
    const int ix = std::clamp(static_cast<int>(x / cx), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>(y / cy), 0, ny - 1);
    const int iz = std::clamp(static_cast<int>((z - z_bottom) / cell), 0, nz - 1);
    return std::array<int, 3>{ix, iy, iz};
  };
  const long max_attempts = 2000L * count + 100000L;
  long attempts = 0;
  while (static_cast<int>(p.size()) < count) {
    if (++attempts > max_attempts)
      throw ConfigError("packing.grains", "a number of grains that fits loosely in the insertion box (" +
                                              format_value(lx) + " x " + format_value(ly) + " x " +
                                              format_value(height) + " m)",
                        std::to_string(count) + " grains (placed " + std::to_string(p.size()) + ")");
    const double d = rng.uniform(d_min, d_max), r = 0.5 * d;
    if (height < d)
      throw ConfigError("packing.insertion_height_m", "an insertion box taller than a grain", format_value(height));
    const double x = rng.uniform(0, lx), y = rng.uniform(0, ly), z = rng.uniform(z_bottom + r, z_bottom + height - r);
    const auto c = cell_index(x, y, z);
    bool free = true;
    for (int dz = -1; dz <= 1 && free; ++dz) {
      const int kz = c[2] + dz;
      if (kz < 0 || kz >= nz) continue;
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const int kx = (c[0] + dx + nx) % nx, ky = (c[1] + dy + ny) % ny;
          for (int j : cells[(static_cast<std::size_t>(kz) * ny + ky) * nx + kx]) {
            double ddx = x - p.x[j], ddy = y - p.y[j];
            ddx -= lx * std::round(ddx / lx);
            ddy -= ly * std::round(ddy / ly);
            const double ddz = z - p.z[j], reach = r + p.radius[j];
            if (ddx * ddx + ddy * ddy + ddz * ddz < reach * reach) {
              free = false;
              break;
            }
          }
        }
    }
    if (!free) continue;
    cells[(static_cast<std::size_t>(c[2]) * ny + c[1]) * nx + c[0]].push_back(static_cast<int>(p.size()));
    p.add(x, y, z, r, density_kg_m3);
  }
  return p;
}

ParticleStore relaxed_random_packing(int count, double d_min, double d_max, double lx, double ly,
                                     double z_bottom, double z_top, double density_kg_m3, double tolerance,
                                     Rng& rng) {
  if (!(d_min > 0 && d_max >= d_min))
    throw ConfigError("packing.diameter_m", "0 < minimum <= maximum diameter [m]",
                      format_value(d_min) + " to " + format_value(d_max));
  if (!(z_top - z_bottom > d_max))
    throw ConfigError("packing.height_m", "a box taller than the largest grain", format_value(z_top - z_bottom));
  ParticleStore p;
  for (int k = 0; k < count; ++k) {
    const double r = 0.5 * rng.uniform(d_min, d_max);
    p.add(rng.uniform(0, lx), rng.uniform(0, ly), rng.uniform(z_bottom + r, z_top - r), r, density_kg_m3);
  }
  Domain d;
  d.lx = lx;
  d.ly = ly;
  d.bottom_z = z_bottom;
  const NeighborSettings s{0.1 * d_min};
  std::vector<double> dx(p.size()), dy(p.size()), dz(p.size());
  NeighborList nl;
  for (int sweep = 0; sweep < 20000; ++sweep) {
    if (sweep % 10 == 0) {
      sort_by_cell(p, d, s);
      build_pairs(p, d, s, nl);
    }
    std::fill(dx.begin(), dx.end(), 0.0);
    std::fill(dy.begin(), dy.end(), 0.0);
    std::fill(dz.begin(), dz.end(), 0.0);
    double worst = 0;
    for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i)
      for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
        const std::size_t j = nl.partner[q];
        const double ex = p.x[i] - p.x[j] - nl.shift_x[q] * lx, ey = p.y[i] - p.y[j] - nl.shift_y[q] * ly;
        const double ez = p.z[i] - p.z[j];
        const double r = std::sqrt(ex * ex + ey * ey + ez * ez), xi = p.radius[i] + p.radius[j] - r;
        if (!(xi > 0) || r == 0) continue;
        worst = std::max(worst, xi / std::min(p.radius[i], p.radius[j]));
        // Each grain moves half the overlap (slightly more, to converge
        // without creeping); a grain with several overlaps gets their sum.
        const double push = 0.5 * 1.05 * xi / r;
        dx[i] += push * ex, dy[i] += push * ey, dz[i] += push * ez;
        dx[j] -= push * ex, dy[j] -= push * ey, dz[j] -= push * ez;
      }
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double lo = z_bottom + p.radius[i] - p.z[i], hi = p.z[i] + p.radius[i] - z_top;
      if (lo > 0) dz[i] += 1.05 * lo, worst = std::max(worst, lo / p.radius[i]);
      if (hi > 0) dz[i] -= 1.05 * hi, worst = std::max(worst, hi / p.radius[i]);
    }
    if (worst <= tolerance) return p;
    // Jacobi moves with under-relaxation: several simultaneous pushes on one
    // grain would otherwise overshoot.
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.x[i] += 0.5 * dx[i];
      p.y[i] += 0.5 * dy[i];
      p.z[i] += 0.5 * dz[i];
    }
  }
  throw ConfigError("packing", "a packing fraction the random packer can reach (below about 0.6)",
                    std::to_string(count) + " grains in " + format_value(lx) + " x " + format_value(ly) + " x " +
                        format_value(z_top - z_bottom) + " m");
}

ParticleStore vertical_chain(int count, double radius, double spacing, double x0, double y0, double z_first,
                             double density_kg_m3) {
  ParticleStore p;
  for (int k = 0; k < count; ++k) p.add(x0, y0, z_first + k * spacing, radius, density_kg_m3);
  return p;
}

}  // namespace regoseis::dem
