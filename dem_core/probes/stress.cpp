#include "dem_core/probes/stress.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace regoseis::dem {

std::array<double, 3> StressTensor::principal() const {
  Eigen::Matrix3d m;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) m(a, b) = 0.5 * (s[3 * a + b] + s[3 * b + a]);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  return {ev(2), ev(1), ev(0)};
}

double StressTensor::asymmetry() const {
  double big = 0, asym = 0;
  for (double v : s) big = std::max(big, std::fabs(v));
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) asym = std::max(asym, std::fabs(s[3 * a + b] - s[3 * b + a]));
  return big > 0 ? asym / big : 0.0;
}

namespace {

// Calls visit(i, j_or_minus1, f_on_i, l) for every touching contact; j = -1 for walls.
template <class Visit>
void for_each_contact(const Simulation& sim, Visit&& visit) {
  const ParticleStore& p = sim.particles();
  const NeighborList& nl = sim.neighbors();
  const ContactForces& f = sim.forces();
  const Domain& d = sim.domain();
  for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i) {
    for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
      if (!(f.overlap[q] > 0)) continue;
      const std::int32_t j = nl.partner[q];
      const Vec3 l{p.x[i] - (p.x[j] + nl.shift_x[q] * d.lx), p.y[i] - (p.y[j] + nl.shift_y[q] * d.ly), p.z[i] - p.z[j]};
      visit(static_cast<std::int32_t>(i), j, Vec3{-f.fx[q], -f.fy[q], -f.fz[q]}, l);
    }
  }
  for (int w = 0; w < 2; ++w) {
    const auto& cand = w == kBottom ? nl.bottom_candidates : nl.top_candidates;
    const WallForces& wf = f.walls[w];
    const double wall_z = w == kBottom ? d.bottom_z : sim.top_wall().z;
    for (std::size_t c = 0; c < wf.overlap.size() && c < cand.size(); ++c) {
      if (!(wf.overlap[c] > 0)) continue;
      const std::int32_t i = cand[c];
      visit(i, -1, Vec3{wf.fx[c], wf.fy[c], wf.fz[c]}, Vec3{0, 0, p.z[i] - wall_z});
    }
  }
}

void add_outer(StressTensor& t, Vec3 f, Vec3 l, double w) {
  const double fv[3] = {f.x, f.y, f.z}, lv[3] = {l.x, l.y, l.z};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) t.s[3 * a + b] += w * fv[a] * lv[b];
}

}  // namespace

StressTensor StressProbe::container(const Simulation& sim) {
  const Domain& d = sim.domain();
  double top = sim.top_wall().z;
  if (!d.has_top()) {
    top = d.bottom_z;
    const ParticleStore& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.z[i] + p.radius[i]);
  }
  const double volume = d.area() * (top - d.bottom_z);
  StressTensor t;
  for_each_contact(sim, [&](std::int32_t, std::int32_t, Vec3 f, Vec3 l) { add_outer(t, f, l, 1.0); });
  for (double& v : t.s) v /= volume;
  return t;
}

std::vector<StressTensor> StressProbe::slices(const Simulation& sim, const SliceGrid& grid) {
  std::vector<StressTensor> out(static_cast<std::size_t>(grid.count));
  const ParticleStore& p = sim.particles();
  for_each_contact(sim, [&](std::int32_t i, std::int32_t j, Vec3 f, Vec3 l) {
    const int a = grid.slice_of(p.z[i]);
    if (j < 0) {
      add_outer(out[a], f, l, 1.0);
      return;
    }
    const int b = grid.slice_of(p.z[j]);
    if (a == b) {
      add_outer(out[a], f, l, 1.0);
    } else {
      add_outer(out[a], f, l, 0.5);
      add_outer(out[b], f, l, 0.5);
    }
  });
  const double volume = sim.domain().area() * grid.thickness;
  for (auto& t : out)
    for (double& v : t.s) v /= volume;
  return out;
}

}  // namespace regoseis::dem
