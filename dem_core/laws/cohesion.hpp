// Grain-grain cohesion parameterised by the bulk tensile strength sigma_t of the
// packing (0 to 1000 Pa). Rumpf's relation (Rumpf 1962) links the two:
//   sigma_t = phi Z F_p / (pi d^2)  =>  F_p = pi d^2 sigma_t / (phi Z),
// F_p the pull-off force of one contact, phi the packing fraction, Z the
// coordination number, d = 4 R* the diameter (equal spheres: R* = R/2).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "dem_core/contact_model.hpp"

namespace regoseis::dem {

struct NoCohesion {
  static constexpr bool enabled = false;
  static constexpr std::string_view kName = "cohesionless";
  static bool chosen_by(const ContactModel& m) { return !m.cohesive(); }
  static NoCohesion from_model(const ContactModel& /*m*/) { return {}; }
};

/// Force law: an attraction f_c = F_c min(1, xi / w) while the grains overlap,
/// zero once apart. It is conservative (potential continuous at xi = 0, so
/// cohesion creates no energy) and continuous (no kick on contact). The ramp
/// width w = lambda (F_c / k_n)^(2/3) is a fraction lambda of the overlap at
/// which Hertz balances F_c. Pulling a contact apart, the net attraction
/// F_c xi/w - k_n xi^(3/2) peaks at xi = w (for lambda <= (2/3)^(2/3)), so the
/// pull-off force is F_c (1 - lambda^(3/2)); we set F_c = F_p / (1 - lambda^(3/2))
/// so that the pull-off force is exactly Rumpf's F_p. Grain-grain only: walls
/// do not cohere.
struct RumpfCohesion {
  static constexpr bool enabled = true;
  static constexpr std::string_view kName = "rumpf-cohesion";
  static constexpr double kRampFraction = 0.1;  // lambda [-]

  /// The law's constants of one pair, from R* and the normal law's k_n.
  struct PairConstants {
    double plateau = 0;    // F_c [N]
    double inv_width = 0;  // 1/w [1/m]
  };

  double tensile_strength_pa = 0;   // sigma_t [Pa], in [0, 1000]
  double packing_fraction = 0.6;    // phi in Rumpf's relation [-]
  double coordination = 6.0;        // Z in Rumpf's relation [-]

  static bool chosen_by(const ContactModel& m) { return m.cohesive(); }
  static RumpfCohesion from_model(const ContactModel& m) {
    RumpfCohesion law;
    law.tensile_strength_pa = m.tensile_strength_pa;
    return law;
  }

  /// Pull-off force of a contact with reduced radius r_eff [N].
  double pull_off_force(double r_eff) const {
    const double d = 4.0 * r_eff;
    return std::numbers::pi * d * d * tensile_strength_pa / (packing_fraction * coordination);
  }
  /// Plateau force F_c [N] for a contact of reduced radius r_eff [m].
  double plateau_force(double r_eff) const {
    return pull_off_force(r_eff) / (1.0 - kRampFraction * std::sqrt(kRampFraction));
  }
  /// Ramp width w [m] for F_c [N] against the Hertz constant k_n [N m^-3/2].
  double ramp_width(double plateau, double k_n) const {
    return kRampFraction * std::cbrt((plateau / k_n) * (plateau / k_n));
  }
  /// r_eff = R* [m]; k_n [N m^-3/2] the normal law's constant of the pair.
  PairConstants pair_constants(double r_eff, double k_n) const {
    const double plateau = plateau_force(r_eff);
    return PairConstants{plateau, 1.0 / ramp_width(plateau, k_n)};
  }
  /// Attractive force magnitude at overlap xi [m] (0 when apart) [N].
  /// Branch-free (the ramp is a min).
  [[gnu::always_inline]] static double evaluate(PairConstants c, double xi) { return c.plateau * std::min(1.0, xi * c.inv_width); }
  /// Potential energy of the attraction at overlap xi (negative) [J]: minus
  /// the integral of evaluate() from 0.
  static double energy(PairConstants c, double xi) {
    const double w = 1.0 / c.inv_width;
    return xi < w ? -0.5 * c.plateau * xi * xi * c.inv_width : -c.plateau * (xi - 0.5 * w);
  }
  /// d(attraction)/dxi [N/m] at overlap xi: F_c / w on the ramp, 0 on the plateau.
  static double stiffness(PairConstants c, double xi) { return xi < 1.0 / c.inv_width ? c.plateau * c.inv_width : 0.0; }
};

}  // namespace regoseis::dem
