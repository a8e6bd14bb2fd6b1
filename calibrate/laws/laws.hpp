// The result types of a calibration: the laws that the mission module applies.
// This header is all that mission/ may see of calibrate/; it knows no DEM.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace regoseis::laws {

/// A fitted figure and its one-standard-error uncertainty.
struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double uncertainty = std::numeric_limits<double>::quiet_NaN();
};

/// Closed interval of validity of a law in one variable.
struct Interval {
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  bool contains(double x) const { return x >= min && x <= max; }
};

/// Energy attenuation per metre: E(z) = E0 a^z (the study's law, SPEC section 3).
/// The summary law over a sweep is linear in logarithms,
///   ln a = c0 + c_v ln(v / 1 m/s) + c_p ln(P / 1 Pa),
/// v the kick (shaking) speed, P the overburden. A constant law has c_v = c_p = 0.
struct AttenuationLaw {
  std::array<double, 3> coefficients{std::log(0.1), 0.0, 0.0};  // c0, c_v, c_p
  std::array<double, 9> covariance{};  // row-major 3x3 covariance of the coefficients
  Interval kick_speed_m_s;             // where the sweep had data [m/s]
  Interval pressure_pa;                // [Pa]

  /// a [1/m] at shaking speed v [m/s] and pressure p [Pa]; v, p > 0.
  double a_per_m(double v, double p) const;
  /// One-sigma uncertainty of ln a at (v, p), from the covariance.
  double ln_a_uncertainty(double v, double p) const;
  /// ln a from ln v and ln p: the same law in log space, for callers that carry
  /// logarithms (a ground speed far from the source underflows a double long
  /// before its logarithm does). A term whose coefficient is zero is skipped, so
  /// the constant law accepts any v and p, even 0.
  double ln_a_at_logs(double ln_v, double ln_p) const;
  /// One-sigma uncertainty of ln a from ln v and ln p; a variable whose row of
  /// the covariance is zero contributes nothing, whatever its value.
  double ln_a_uncertainty_at_logs(double ln_v, double ln_p) const;
  bool is_constant() const { return coefficients[1] == 0.0 && coefficients[2] == 0.0; }
  /// Inside the sweep's range (a constant law with no range is valid everywhere).
  bool covers(double v, double p) const;
};

/// P-wave speed against pressure: the linear fit of squared speed against a power
/// of the total pressure, v^2 = A + B (P + dP(v_kick))^n (SPEC section 3), where
/// the wave's own pressure rise is dP = r0 (v_kick / 1 m/s)^r1.
struct WaveSpeedLaw {
  double power = 0.5;         // n: 1/2, 1/2.5 or 1/3, whichever fitted best
  Estimate intercept_m2_s2;   // A = v_p^2 as P -> 0: the lower bound of v_p squared
  Estimate slope;             // B [m^2 s^-2 Pa^-n]
  double rise_coefficient_pa = 0.0;  // r0 [Pa]
  double rise_exponent = 1.0;        // r1 [-]
  Interval pressure_pa;              // overburden range of the sweep [Pa]
  Interval kick_speed_m_s;           // kick range of the sweep [m/s]

  double pressure_rise_pa(double kick_m_s) const;
  /// v_p [m/s] at overburden p [Pa] for a wave of shaking speed kick_m_s [m/s].
  double speed_m_s(double p, double kick_m_s) const;
  bool covers(double p, double kick_m_s) const;
};

/// Everything calibrated for one packing ("rcp" or "hcp").
struct PackingLaws {
  std::string packing;
  AttenuationLaw attenuation;
  std::optional<WaveSpeedLaw> wave_speed;  // absent for the round law
  Estimate bulk_modulus_pa;                // K = rho v_p^2 as P -> 0
  Estimate vp_floor_m_s;                   // sqrt(A): lower bound of the P-wave speed
};

/// A set of laws and where they came from.
struct Calibration {
  std::string source;      // file it was read from, or "built-in study round law"
  std::string provenance;  // version, commit, date, sweep: one line for reports
  bool round_law = false;
  std::vector<PackingLaws> packings;

  /// The laws for a packing; throws ConfigError naming the available ones.
  const PackingLaws& packing(const std::string& name) const;
};

/// The study's round law: a = 0.1 per metre everywhere, R^-2 spreading, no wave speed.
Calibration study_round_law();

}  // namespace regoseis::laws
