#include "dem_core/box.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace regoseis::dem {

double WallPath::position(double t) const {
  if (time_s.empty()) return 0.0;
  if (t <= time_s.front()) return z_m.front();
  if (t >= time_s.back()) return z_m.back();
  const auto it = std::upper_bound(time_s.begin(), time_s.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - time_s.begin());
  const double f = (t - time_s[k - 1]) / (time_s[k] - time_s[k - 1]);
  return z_m[k - 1] + f * (z_m[k] - z_m[k - 1]);
}

double WallPath::velocity(double t) const {
  if (time_s.size() < 2 || t < time_s.front() || t >= time_s.back()) return 0.0;
  const auto it = std::upper_bound(time_s.begin(), time_s.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - time_s.begin());
  return (z_m[k] - z_m[k - 1]) / (time_s[k] - time_s[k - 1]);
}

void WallPath::validate() const {
  if (time_s.size() != z_m.size() || time_s.empty())
    throw ConfigError("top_wall.path", "equally many times and heights, at least one",
                      std::to_string(time_s.size()) + " times and " + std::to_string(z_m.size()) + " heights");
  for (std::size_t k = 0; k < time_s.size(); ++k) {
    if (!std::isfinite(time_s[k]) || !std::isfinite(z_m[k]))
      throw ConfigError("top_wall.path", "finite times and heights", "a non-finite knot");
    if (k > 0 && !(time_s[k] > time_s[k - 1]))
      throw ConfigError("top_wall.path.time_s", "strictly increasing times [s]",
                        format_value(time_s[k]) + " after " + format_value(time_s[k - 1]));
  }
}

void Domain::validate() const {
  if (!(std::isfinite(lx) && lx > 0)) throw ConfigError("domain.cell_x_m", "a cell width > 0 [m]", format_value(lx));
  if (!(std::isfinite(ly) && ly > 0)) throw ConfigError("domain.cell_y_m", "a cell width > 0 [m]", format_value(ly));
  if (!std::isfinite(bottom_z)) throw ConfigError("domain.bottom_z_m", "a finite height [m]", format_value(bottom_z));
  if (top.mode == TopWallMode::none) return;
  if (!(std::isfinite(top.z) && top.z > bottom_z))
    throw ConfigError("top_wall.z_m", "a top wall above the bottom wall [m]", format_value(top.z));
  if (top.mode == TopWallMode::path) top.path.validate();
  if (top.mode == TopWallMode::piston) {
    const Piston& p = top.piston;
    if (!(std::isfinite(p.pressure_pa) && p.pressure_pa >= 0))
      throw ConfigError("piston.pressure_pa", "a pressure >= 0 [Pa]", format_value(p.pressure_pa));
    if (!(std::isfinite(p.mass_kg) && p.mass_kg > 0))
      throw ConfigError("piston.mass_kg", "a piston mass > 0 [kg]", format_value(p.mass_kg));
    if (!(std::isfinite(p.damping_n_s_m) && p.damping_n_s_m >= 0))
      throw ConfigError("piston.damping_n_s_m", "a damping >= 0 [N s/m]", format_value(p.damping_n_s_m));
  }
}

}  // namespace regoseis::dem
