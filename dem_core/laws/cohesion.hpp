// Grain-grain cohesion parameterised by the bulk tensile strength sigma_t of the
// packing (0 to 1000 Pa). Rumpf's relation (Rumpf 1962) links the two:
//   sigma_t = phi Z F_p / (pi d^2)  =>  F_p = pi d^2 sigma_t / (phi Z),
// F_p the pull-off force of one contact, phi the packing fraction, Z the
// coordination number, d = 4 R* the diameter (equal spheres: R* = R/2).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace regoseis::dem {

struct NoCohesion {
  static constexpr bool enabled = false;
};

/// Force law: an attraction f_c = F_c min(1, xi / w) while the grains overlap,
/// zero once apart. It is conservative (potential continuous at xi = 0, so
/// cohesion creates no energy) and continuous (no kick on contact). The ramp
/// width w = lambda (F_c / k_n)^(2/3) is a fraction lambda of the overlap at
/// which Hertz balances F_c. Pulling a contact apart, the net attraction
/// F_c xi/w - k_n xi^(3/2) peaks at xi = w (for lambda <= (2/3)^(2/3)), so the
/// pull-off force is F_c (1 - lambda^(3/2)); we set F_c = F_p / (1 - lambda^(3/2))
/// so that the pull-off force is exactly Rumpf's F_p.
struct RumpfCohesion {
  static constexpr bool enabled = true;
  static constexpr double kRampFraction = 0.1;  // lambda [-]

  double tensile_strength_pa = 0;   // sigma_t [Pa], in [0, 1000]
  double packing_fraction = 0.6;    // phi in Rumpf's relation [-]
  double coordination = 6.0;        // Z in Rumpf's relation [-]

  /// Pull-off force of a contact with reduced radius r_eff [N].
  double pull_off_force(double r_eff) const {
    const double d = 4.0 * r_eff;
    return std::numbers::pi * d * d * tensile_strength_pa / (packing_fraction * coordination);
  }
  /// Plateau force F_c [N] for a contact of stiffness k_n and reduced radius r_eff.
  double plateau_force(double r_eff) const {
    return pull_off_force(r_eff) / (1.0 - kRampFraction * std::sqrt(kRampFraction));
  }
  /// Ramp width w [m].
  double ramp_width(double plateau, double k_n) const {
    return kRampFraction * std::cbrt((plateau / k_n) * (plateau / k_n));
  }
  /// Attractive force magnitude at overlap xi, given F_c and 1/w.
  static double force(double plateau, double inv_width, double xi) {
    return plateau * std::min(1.0, xi * inv_width);
  }
  /// Potential energy of the attraction at overlap xi (negative) [J].
  static double energy(double plateau, double inv_width, double xi) {
    const double w = 1.0 / inv_width;
    return xi < w ? -0.5 * plateau * xi * xi * inv_width : -plateau * (xi - 0.5 * w);
  }
};

}  // namespace regoseis::dem
