// Hertz's elastic normal force between two spheres (or a sphere and a flat wall):
// f_e = k_n xi^(3/2), k_n = (4/3) E* sqrt(R*), always repulsive (SPEC section 1).
#pragma once

#include <cmath>

namespace regoseis::dem {

struct HertzNormal {
  /// k_n = (4/3) E* sqrt(R*) [N m^-3/2]; e_star = E* [Pa], r_eff = R* [m]
  /// (R* = R_i R_j / (R_i + R_j); R* = R_i against a wall). Johnson eq. 4.23.
  static double stiffness(double e_star, double r_eff) { return 4.0 / 3.0 * e_star * std::sqrt(r_eff); }
  /// f_e = k_n xi^(3/2) [N]; the caller passes sqrt(xi), which the damping and
  /// Mindlin laws reuse (xi^(3/2) written as xi*sqrt(xi), never pow).
  static double force(double k_n, double xi, double sqrt_xi) { return k_n * xi * sqrt_xi; }
  /// Stored elastic energy U = (2/5) k_n xi^(5/2) [J], the potential of force().
  static double energy(double k_n, double xi) { return 0.4 * k_n * xi * xi * std::sqrt(xi); }
};

}  // namespace regoseis::dem
