#include "dem_core/probes/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace regoseis::dem {

PackingState PackingProbe::sample(const Simulation& sim) {
  PackingState s;
  const ParticleStore& p = sim.particles();
  const NeighborList& nl = sim.neighbors();
  const ContactForces& f = sim.forces();
  const Domain& d = sim.domain();
  std::vector<int> contacts(p.size(), 0);
  const Vec3 g = sim.settings().gravity;
  std::vector<double> ux(p.size()), uy(p.size()), uz(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) ux[i] = p.mass[i] * g.x, uy[i] = p.mass[i] * g.y, uz[i] = p.mass[i] * g.z;
  std::size_t pair_contacts = 0, all_contacts = 0;
  double contact_force_sum = 0, mobilisation_sum = 0;
  std::size_t sliding = 0;
  const ContactModel& model = sim.settings().contact;
  const double mu = model.frictional() ? model.material.friction_coefficient : 0.0;
  for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i)
    for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q)
      if (f.overlap[q] > 0) {
        const std::int32_t j = nl.partner[q];
        ux[i] -= f.fx[q], uy[i] -= f.fy[q], uz[i] -= f.fz[q];
        ux[j] += f.fx[q], uy[j] += f.fy[q], uz[j] += f.fz[q];
        const double f2 = f.fx[q] * f.fx[q] + f.fy[q] * f.fy[q] + f.fz[q] * f.fz[q];
        contact_force_sum += std::sqrt(f2);
        if (mu > 0) {
          // The torque on i is -a_i n x f_t with f_t in the tangent plane, so
          // |f_t| = |t_i| / a_i (a_i = R_i - xi/2), and f_n follows from |f|.
          const double a_i = p.radius[i] - 0.5 * f.overlap[q];
          const double ft = std::sqrt(f.tix[q] * f.tix[q] + f.tiy[q] * f.tiy[q] + f.tiz[q] * f.tiz[q]) / a_i;
          const double fn = std::sqrt(std::max(0.0, f2 - ft * ft));
          const double m = fn > 0 ? ft / (mu * fn) : 0.0;
          mobilisation_sum += m;
          if (m >= 0.999) ++sliding;
        }
        ++pair_contacts;
        ++contacts[i];
        ++contacts[j];
        s.max_overlap_ratio = std::max(s.max_overlap_ratio, f.overlap[q] / std::min(p.radius[i], p.radius[j]));
      }
  for (int w = 0; w < 2; ++w) {
    const auto& cand = w == kBottom ? nl.bottom_candidates : nl.top_candidates;
    const WallForces& wf = f.walls[w];
    for (std::size_t c = 0; c < wf.overlap.size() && c < cand.size(); ++c)
      if (wf.overlap[c] > 0) {
        const std::size_t i = cand[c];
        ux[i] += wf.fx[c], uy[i] += wf.fy[c], uz[i] += wf.fz[c];
        contact_force_sum += std::sqrt(wf.fx[c] * wf.fx[c] + wf.fy[c] * wf.fy[c] + wf.fz[c] * wf.fz[c]);
        ++all_contacts;
        ++contacts[i];
        s.max_overlap_ratio = std::max(s.max_overlap_ratio, wf.overlap[c] / p.radius[i]);
        if (w == kBottom) s.bottom_force_n += wf.fz[c];
        else s.top_force_n -= wf.fz[c];
      }
  }
  all_contacts += pair_contacts;
  const double n = static_cast<double>(p.size());
  double unbalanced_sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) unbalanced_sum += std::sqrt(ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i]);
  if (contact_force_sum > 0)
    s.unbalanced_force_ratio = (unbalanced_sum / n) / (contact_force_sum / static_cast<double>(all_contacts));
  s.coordination = 2.0 * static_cast<double>(pair_contacts) / n;
  if (pair_contacts > 0) {
    s.mean_friction_mobilisation = mobilisation_sum / static_cast<double>(pair_contacts);
    s.sliding_contact_fraction = static_cast<double>(sliding) / static_cast<double>(pair_contacts);
  }
  std::size_t rattlers = 0, nonrattler_contacts = 0;
  for (int c : contacts) {
    if (c < 2) ++rattlers;
    else nonrattler_contacts += static_cast<std::size_t>(c);
  }
  s.rattler_fraction = static_cast<double>(rattlers) / n;
  // Wall contacts count once per grain; the mean is over load-bearing grains.
  s.coordination_nonrattler =
      rattlers < p.size() ? static_cast<double>(nonrattler_contacts) / static_cast<double>(p.size() - rattlers) : 0.0;
  double top = sim.top_wall().z, volume = 0;
  if (!d.has_top()) {
    top = d.bottom_z;
    for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.z[i] + p.radius[i]);
  }
  for (double r : p.radius) volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  s.height_m = top - d.bottom_z;
  s.packing_fraction = volume / (d.area() * s.height_m);
  return s;
}

}  // namespace regoseis::dem
