#include "dem_core/parallel.hpp"
#include "dem_core/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace regoseis::dem {

namespace {

struct CellGrid {
  int nx = 0, ny = 0, nz = 0;
  double cx = 0, cy = 0, cz = 0;  // cell edge lengths [m]
  double z0 = 0;                  // bottom of the grid [m]
  int cell_of(double x, double y, double z) const {
    int ix = static_cast<int>(x / cx), iy = static_cast<int>(y / cy), iz = static_cast<int>((z - z0) / cz);
    ix = std::clamp(ix, 0, nx - 1);
    iy = std::clamp(iy, 0, ny - 1);
    iz = std::clamp(iz, 0, nz - 1);
    return (iz * ny + iy) * nx + ix;
  }
};

CellGrid make_grid(const ParticleStore& p, const Domain& d, double cutoff) {
  CellGrid g;
  g.nx = static_cast<int>(std::floor(d.lx / cutoff));
  g.ny = static_cast<int>(std::floor(d.ly / cutoff));
  if (g.nx < 3 || g.ny < 3) {
    // Three cells across guarantee that the 27-cell stencil holds distinct
    // cells and that every pair touches through one periodic image only, so a
    // contact is identified by its two grains (contact history keys on that).
    throw ConfigError(g.nx < 3 ? "domain.cell_x_m" : "domain.cell_y_m",
                      "a periodic cell at least 3 x (largest diameter + skin) = " +
                          format_value(3 * cutoff) + " m wide",
                      format_value(g.nx < 3 ? d.lx : d.ly) + " m");
  }
  g.cx = d.lx / g.nx;
  g.cy = d.ly / g.ny;
  double zmin = d.bottom_z, zmax = d.bottom_z;
  for (std::size_t i = 0; i < p.size(); ++i) {
    zmin = std::min(zmin, p.z[i]);
    zmax = std::max(zmax, p.z[i]);
  }
  g.z0 = zmin;
  g.cz = cutoff;
  g.nz = std::max(1, static_cast<int>(std::floor((zmax - zmin) / cutoff)) + 1);
  return g;
}

}  // namespace

double neighbor_cutoff(const ParticleStore& p, const NeighborSettings& s) {
  double rmax = 0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  return 2 * rmax + s.skin_m;
}

std::vector<std::int32_t> sort_by_cell(ParticleStore& p, const Domain& d, const NeighborSettings& s) {
  const std::size_t n = p.size();
  // Wrap into [0, L): the image counters keep the unwrapped coordinate.
  for (std::size_t i = 0; i < n; ++i) {
    const double fx = std::floor(p.x[i] / d.lx), fy = std::floor(p.y[i] / d.ly);
    if (fx != 0.0) {
      p.x[i] -= fx * d.lx;
      p.image_x[i] += static_cast<std::int32_t>(fx);
    }
    if (fy != 0.0) {
      p.y[i] -= fy * d.ly;
      p.image_y[i] += static_cast<std::int32_t>(fy);
    }
    // floor() can leave x == L after rounding: fold it back.
    if (p.x[i] >= d.lx) p.x[i] -= d.lx, ++p.image_x[i];
    if (p.y[i] >= d.ly) p.y[i] -= d.ly, ++p.image_y[i];
  }
  const CellGrid g = make_grid(p, d, neighbor_cutoff(p, s));
  const int ncell = g.nx * g.ny * g.nz;
  std::vector<std::int32_t> count(ncell + 1, 0), cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = g.cell_of(p.x[i], p.y[i], p.z[i]);
    ++count[cell[i] + 1];
  }
  for (int c = 0; c < ncell; ++c) count[c + 1] += count[c];
  std::vector<std::int32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[count[cell[i]]++] = static_cast<std::int32_t>(i);
  p.permute(order);
  return order;
}

void build_pairs(const ParticleStore& p, const Domain& d, const NeighborSettings& s, NeighborList& out) {
  const int n = static_cast<int>(p.size());
  const double cutoff = neighbor_cutoff(p, s);
  const CellGrid g = make_grid(p, d, cutoff);
  const int ncell = g.nx * g.ny * g.nz;

  // Cell ranges: grains are sorted by cell, so each cell is an index range.
  std::vector<std::int32_t> cell_start(ncell + 1, 0);
  std::vector<std::int32_t> cell_of(n);
  for (int i = 0; i < n; ++i) {
    cell_of[i] = g.cell_of(p.x[i], p.y[i], p.z[i]);
    ++cell_start[cell_of[i] + 1];
  }
  for (int c = 0; c < ncell; ++c) cell_start[c + 1] += cell_start[c];
  for (int i = 1; i < n; ++i)
    if (cell_of[i] < cell_of[i - 1])
      throw std::logic_error("build_pairs: grains are not sorted by cell");

  const double* x = p.x.data();
  const double* y = p.y.data();
  const double* z = p.z.data();
  const double* rad = p.radius.data();
  const double skin = s.skin_m;

  // Each thread lists the pairs of a contiguous block of i; concatenating the
  // blocks in order gives the same list for any thread count.
  const int nthreads = n >= kMinParallelItems ? omp_get_max_threads() : 1;
  struct Local {
    std::vector<std::int32_t> count;  // pairs per i of the block
    std::vector<std::int32_t> partner;
    std::vector<std::int8_t> sx, sy;
  };
  std::vector<Local> local(nthreads);
  std::vector<int> block_begin(nthreads + 1);
  for (int t = 0; t <= nthreads; ++t) block_begin[t] = static_cast<int>(static_cast<long>(n) * t / nthreads);

#pragma omp parallel num_threads(nthreads)
  {
    const int t = omp_get_thread_num();
    Local& L = local[t];
    const int b0 = block_begin[t], b1 = block_begin[t + 1];
    L.count.assign(b1 - b0, 0);
    L.partner.clear();
    L.sx.clear();
    L.sy.clear();
    for (int i = b0; i < b1; ++i) {
      const int c = cell_of[i];
      const int cx = c % g.nx, cy = (c / g.nx) % g.ny, cz = c / (g.nx * g.ny);
      int found = 0;
      for (int dz = -1; dz <= 1; ++dz) {
        const int kz = cz + dz;
        if (kz < 0 || kz >= g.nz) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          int ky = cy + dy, sy = 0;
          if (ky < 0) ky += g.ny, sy = -1;
          if (ky >= g.ny) ky -= g.ny, sy = 1;
          for (int dx = -1; dx <= 1; ++dx) {
            int kx = cx + dx, sx = 0;
            if (kx < 0) kx += g.nx, sx = -1;
            if (kx >= g.nx) kx -= g.nx, sx = 1;
            const int k = (kz * g.ny + ky) * g.nx + kx;
            const double ox = sx * d.lx, oy = sy * d.ly;
            const int j0 = std::max(cell_start[k], i + 1);
            const int j1 = cell_start[k + 1];
            for (int j = j0; j < j1; ++j) {
              const double ddx = x[i] - (x[j] + ox), ddy = y[i] - (y[j] + oy), ddz = z[i] - z[j];
              const double reach = rad[i] + rad[j] + skin;
              if (ddx * ddx + ddy * ddy + ddz * ddz < reach * reach) {
                L.partner.push_back(j);
                L.sx.push_back(static_cast<std::int8_t>(sx));
                L.sy.push_back(static_cast<std::int8_t>(sy));
                ++found;
              }
            }
          }
        }
      }
      L.count[i - b0] = found;
    }
  }

  // Concatenate into CSR. Within one i, pairs are in stencil order; that order
  // is fixed, so the list (and every sum over it) is reproducible.
  out.offsets.assign(n + 1, 0);
  std::size_t total = 0;
  for (const auto& L : local) total += L.partner.size();
  out.partner.resize(total);
  out.shift_x.resize(total);
  out.shift_y.resize(total);
  std::size_t q = 0;
  for (int t = 0; t < nthreads; ++t) {
    const Local& L = local[t];
    const int b0 = block_begin[t];
    for (std::size_t k = 0; k < L.count.size(); ++k)
      out.offsets[b0 + k + 1] = L.count[k];
    std::copy(L.partner.begin(), L.partner.end(), out.partner.begin() + static_cast<std::ptrdiff_t>(q));
    std::copy(L.sx.begin(), L.sx.end(), out.shift_x.begin() + static_cast<std::ptrdiff_t>(q));
    std::copy(L.sy.begin(), L.sy.end(), out.shift_y.begin() + static_cast<std::ptrdiff_t>(q));
    q += L.partner.size();
  }
  for (int i = 0; i < n; ++i) out.offsets[i + 1] += out.offsets[i];
  out.row.resize(total);
  for (int i = 0; i < n; ++i)
    for (std::int32_t k = out.offsets[i]; k < out.offsets[i + 1]; ++k) out.row[k] = i;

  // Transposed index: for every grain, the pairs in which it is the partner.
  out.incoming_offsets.assign(n + 1, 0);
  for (std::size_t k = 0; k < total; ++k) ++out.incoming_offsets[out.partner[k] + 1];
  for (int i = 0; i < n; ++i) out.incoming_offsets[i + 1] += out.incoming_offsets[i];
  out.incoming.resize(total);
  {
    std::vector<std::int32_t> fill(out.incoming_offsets.begin(), out.incoming_offsets.end() - 1);
    for (std::size_t k = 0; k < total; ++k)
      out.incoming[fill[out.partner[k]]++] = static_cast<std::int32_t>(k);
  }

  // Wall candidates: within a skin of a wall now, so nothing can reach a wall
  // before the next rebuild (grain and wall each move less than skin/2).
  out.bottom_candidates.clear();
  out.top_candidates.clear();
  out.bottom_slot.assign(n, -1);
  out.top_slot.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    if (p.z[i] - p.radius[i] < d.bottom_z + skin) {
      out.bottom_slot[i] = static_cast<std::int32_t>(out.bottom_candidates.size());
      out.bottom_candidates.push_back(i);
    }
    if (d.has_top() && p.z[i] + p.radius[i] > d.top.z - skin) {
      out.top_slot[i] = static_cast<std::int32_t>(out.top_candidates.size());
      out.top_candidates.push_back(i);
    }
  }

  out.ref_x = p.x;
  out.ref_y = p.y;
  out.ref_z = p.z;
  out.ref_top_z = d.top.z;
  ++out.builds;
}

}  // namespace regoseis::dem
