// The normal law: Hertz's elastic force between two spheres (or a sphere and
// a flat wall), f_e = k_n xi^(3/2) with k_n = (4/3) E* sqrt(R*) (Johnson 1985,
// eq. 4.23), with Tsuji's dashpot (restitution_damping.hpp) and the clamp that
// keeps the sum from pulling (docs/method.md §1). Everything the code knows about
// Hertz is here: the force loops, the energy probe, the time step and the
// column's estimates call these functions and write none of the formulas.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include "dem_core/contact_model.hpp"
#include "dem_core/laws/restitution_damping.hpp"

namespace regoseis::dem {

/// What a normal law's evaluate() gives for one contact, by value.
struct NormalContact {
  double elastic = 0;        // f_e [N], the spring alone
  double force = 0;          // f_n = max(0, f_e - gamma_n u_n) [N], repulsive, >= 0
  double damping = 0;        // gamma_n [kg/s]; the tangential dashpot is a ratio of it
  double sqrt_overlap = 0;   // sqrt(xi) [m^1/2], which Mindlin's stiffness reuses
  double damping_power = 0;  // (f_n - f_e) u_n [W], the dashpot's power on the pair, <= 0
};

struct HertzNormal {
  static constexpr std::string_view kName = "hertz+tsuji";

  /// The law's constants of one pair (or grain and wall), from R* and m*.
  struct PairConstants {
    double k_n = 0;        // (4/3) E* sqrt(R*) [N m^-3/2]
    double damp_base = 0;  // sqrt(m* k_n) [kg m^-1/4 s^-1], Tsuji's prefactor
  };

  double e_star = 0;     // E* [Pa]
  TsujiDamping damping;  // alpha(e) [-]

  static bool chosen_by(const ContactModel& /*m*/) { return true; }  // the one normal law
  /// E* from the material, alpha from the restitution (ConfigError outside (0, 1]).
  static HertzNormal from_model(const ContactModel& m) {
    return HertzNormal{m.material.effective_modulus_pa(), TsujiDamping::from_restitution(m.restitution)};
  }

  /// k_n = (4/3) E* sqrt(R*) [N m^-3/2]; e_star = E* [Pa], r_eff = R* [m]
  /// (R* = R_i R_j / (R_i + R_j); R* = R_i against a wall). Johnson eq. 4.23.
  static double stiffness(double e_star, double r_eff) { return 4.0 / 3.0 * e_star * std::sqrt(r_eff); }
  /// r_eff = R* [m], m_eff = m* [kg] (R_i and m_i against a wall, which is a
  /// sphere of infinite radius and mass).
  PairConstants pair_constants(double r_eff, double m_eff) const {
    const double k = stiffness(e_star, r_eff);
    return PairConstants{k, TsujiDamping::prefactor(m_eff, k)};
  }

  /// f_e = k_n xi^(3/2) [N]; the caller passes sqrt(xi), which the damping and
  /// Mindlin laws reuse (xi^(3/2) written as xi*sqrt(xi), never pow).
  static double force(double k_n, double xi, double sqrt_xi) { return k_n * xi * sqrt_xi; }

  /// The contact at overlap xi [m] (0 when apart) closing at u_n [m/s] (the
  /// normal relative velocity, positive apart): f_e, the Tsuji dashpot
  /// gamma_n = alpha sqrt(m* k_n) xi^(1/4), the clamp f_n = max(0, f_e -
  /// gamma_n u_n) (the dashpot never pulls) and the dashpot's power. Branch-free
  /// (the clamp is a max), so that the pair loop runs it in vector lanes.
  [[gnu::always_inline]] NormalContact evaluate(PairConstants c, double xi, double u_n) const {
    const double sq = std::sqrt(xi);
    const double fe = force(c.k_n, xi, sq);
    const double gamma = damping.coefficient(c.damp_base, sq);
    const double fn = std::max(0.0, fe - gamma * u_n);
    return NormalContact{fe, fn, gamma, sq, (fn - fe) * u_n};
  }

  /// Stored elastic energy U = (2/5) k_n xi^(5/2) [J], the potential of force().
  static double energy(double k_n, double xi) { return 0.4 * k_n * xi * xi * std::sqrt(xi); }
  static double energy(PairConstants c, double xi) { return energy(c.k_n, xi); }

  /// The contact's stiffness dF/dxi = (3/2) k_n xi^(1/2) [N/m] at overlap xi
  /// [m]: what a wave or a mode feels (Walton 1987's contact stiffness).
  static double contact_stiffness(double k_n, double xi) { return 1.5 * k_n * std::sqrt(xi); }
  /// The overlap xi = (f / k_n)^(2/3) [m] at which the spring carries f [N].
  static double overlap_at_force(double k_n, double f) { return std::cbrt((f / k_n) * (f / k_n)); }

  /// Duration of an undamped head-on collision at relative speed v [m/s]:
  ///   t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5)  [s]
  /// (Johnson 1985, sec. 11.4; docs/method.md §1): 3.2181 (3/4)^(2/5), with 3.2181
  /// the dimensionless duration of s'' = -s^(3/2) (tsuji_contact_duration(0)).
  static double collision_time(double m_eff, double r_eff, double e_star, double v) {
    return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2);
  }
  /// The impact speed [m/s] whose head-on collision reaches overlap xi [m]:
  /// 1/2 m* v^2 = U(xi), so v = sqrt(4 k_n xi^(5/2) / (5 m*)) (written in that
  /// order, not from energy(), to keep its rounding).
  static double impact_speed_for_overlap(double m_eff, double k_n, double xi) {
    return std::sqrt(4.0 * k_n * xi * xi * std::sqrt(xi) / (5.0 * m_eff));
  }
};

}  // namespace regoseis::dem
