// The fits of a calibration (SPEC section 3): from a sweep's case results to the
// wave-speed, squared-speed-versus-pressure and attenuation laws, each with its
// uncertainty and goodness of fit, and the summary laws mission/ applies.
// Methods and equations: docs/calibration.md.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "calibrate/case_result.hpp"
#include "calibrate/laws/laws.hpp"

namespace regoseis::calibrate {

/// A weighted linear least-squares fit y = X beta (Eigen), with the
/// coefficients' covariance and the goodness of fit.
struct LinearFit {
  std::vector<double> coefficients;  // beta
  std::vector<double> covariance;    // row-major, k x k; scaled by the reduced chi^2 when no errors are known
  double chi2 = 0;                   // sum of weighted squared residuals
  double r2 = 0;                     // coefficient of determination
  int points = 0;
  int dof = 0;                       // points - coefficients
  double uncertainty(std::size_t k) const;  // sqrt(covariance[k][k])
  // Added for the fits below.
  bool solved = false;               // false: too few points or a singular design; coefficients NaN
  double reduced_chi2() const;       // chi2 / dof (NaN when dof <= 0)
  double covariance_at(std::size_t i, std::size_t j) const;
};

/// How the per-point errors of a fit are to be read.
enum class ErrorScale {
  /// Errors known up to a common factor (or not at all: unit weights). The
  /// covariance (X^T W X)^-1 is scaled by chi^2 / dof.
  Relative,
  /// Errors are one-sigma and absolute: covariance (X^T W X)^-1 as it is.
  Absolute,
  /// Absolute, but scaled by chi^2 / dof when that exceeds 1 (the Birge ratio):
  /// a scatter larger than the errors claim is not hidden.
  AbsoluteOrScatter,
};

/// Weighted least squares y = X beta, X given by its columns (each y.size()
/// long); sigma the per-point one-sigma errors (empty: unit weights, and the
/// scale must then be Relative). Weights w_i = 1 / sigma_i^2; solved by
/// column-pivoting Householder QR of W^1/2 X, covariance P R^-1 R^-T P^T =
/// (X^T W X)^-1. A singular design or fewer points than columns gives
/// solved = false. r2 = 1 - chi2 / sum_i w_i (y_i - ybar_w)^2.
LinearFit fit_linear(const std::vector<std::vector<double>>& columns, const std::vector<double>& y,
                     const std::vector<double>& sigma = {}, ErrorScale scale = ErrorScale::Relative);

/// The straight line y = beta0 + beta1 x (fit_linear with columns {1, x}).
LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& sigma = {}, ErrorScale scale = ErrorScale::Relative);

/// Wave speed against overburden for one packing and kick: a power law
/// v = v0 (P / 1 Pa)^b fitted in logs over the high-pressure regime, and the
/// onset of the low-pressure plateau (the pressure below which the speed stays
/// within its scatter of the lowest-pressure value, or where P equals the
/// wave-induced pressure rise).
/// As implemented: the regime is P > kHighPressureFactor * mean dP (fallback:
/// the upper half of the pressures); the onset is P = mean dP of the kick.
struct SpeedVsPressure {
  LinearFit log_fit;                 // ln v = ln v0 + b ln P over the power-law regime
  laws::Estimate exponent;           // b
  laws::Estimate prefactor_m_s;      // v0
  double power_law_min_pressure_pa = 0;  // lower end of the fitted regime
  laws::Estimate plateau_speed_m_s;  // mean speed on the plateau
  double plateau_onset_pa = 0;       // where the plateau starts (NaN when none is seen)
  laws::Estimate pressure_rise_pa;   // mean wave-induced pressure rise of this kick
  // Added: a cross-check of the onset and the case counts behind the figures.
  double kick_speed_m_s = 0;         // [m/s]
  double plateau_crossing_pa = 0;    // where the power law falls to the plateau speed (NaN if either is missing) [Pa]
  int cases = 0;                     // cases of this kick
  int arrived = 0;                   // of which arrived (the ones the speed figures use)
  bool fallback_regime = false;      // true: fewer than 3 points above the factor, the upper half was fitted
};

/// Squared wave speed against the total pressure (overburden + wave-induced)
/// raised to 1/2, 1/2.5 and 1/3: v^2 = A + B P_tot^n, per packing.
struct SquaredSpeedFit {
  double power = 0;                  // n
  LinearFit fit;                     // coefficients {A, B}
};

/// One case's attenuation fit, ln E_peak(z) = ln E0 + z ln a (fit_attenuation_detail).
struct AttenuationCaseFit {
  LinearFit fit;                     // coefficients {ln(E0 / 1 J), ln(a / 1 m^-1)}
  laws::Estimate a_per_m;            // a = exp(beta1) [1/m]
  double ln_e0 = 0;                  // ln(E0 / 1 J), NaN when not solved
  laws::Interval depth_m;            // depths of the slices used [m]
  int slices = 0;                    // slices used
};

struct PackingFits {
  std::string packing;
  std::map<std::string, SpeedVsPressure> speed_by_kick;  // keyed by kick label
  std::vector<SquaredSpeedFit> squared_speed;            // n = 1/2, 1/2.5, 1/3
  int best_power_index = 0;                              // the best of the three (lowest reduced chi^2)
  laws::Estimate bulk_modulus_pa;                        // K = rho_bulk A
  laws::Estimate vp_floor_m_s;                           // sqrt(A)
  // Attenuation: a from E(z) = E0 a^z per case, then per kick (mean over
  // pressures) and the summary law ln a = c0 + c_v ln v + c_p ln P.
  std::vector<laws::Estimate> case_attenuation;          // aligned with the cases of this packing
  std::map<std::string, laws::Estimate> attenuation_by_kick;
  LinearFit attenuation_law;                             // {c0, c_v, c_p}
  std::map<std::string, laws::Estimate> dissipated_by_kick;
  LinearFit dissipated_vs_kick;                          // fraction = d0 + d1 ln v
  LinearFit pressure_rise_law;                           // ln dP = ln r0 + r1 ln v
  // Added: what the figures above were made from.
  std::vector<int> case_index;                           // index into fit_cases' input of each case_attenuation entry
  std::vector<double> case_ln_e0;                        // ln(E0 / 1 J) of each case's attenuation fit
  std::vector<laws::Interval> case_depth_m;              // depths of the slices each case's fit used [m]
  std::map<std::string, double> kick_speed_m_s;          // kick label -> speed [m/s]
  laws::Estimate bulk_density_kg_m3;                     // mean over the packing's cases, with its standard error
  laws::Interval attenuation_kick_speed_m_s;             // kick range of the cases in attenuation_law [m/s]
  laws::Interval attenuation_pressure_pa;                // overburden range of those cases [Pa]
  laws::Interval wave_speed_kick_speed_m_s;              // kick range of the cases in squared_speed [m/s]
  laws::Interval wave_speed_pressure_pa;                 // overburden range of those cases [Pa]
  int cases = 0, arrived = 0, jammed = 0;                // counts over the packing's cases
};

struct FitReport {
  std::vector<PackingFits> packings;
  std::vector<std::string> warnings;  // cases left out and why, fits with too few points
};

/// The high-pressure regime of the power law: P > kHighPressureFactor * dP.
inline constexpr double kHighPressureFactor = 3.0;
/// The squared-speed powers n, in this order: 1/2, 1/2.5, 1/3.
inline const std::vector<double>& squared_speed_powers() {
  static const std::vector<double> powers{1.0 / 2.0, 1.0 / 2.5, 1.0 / 3.0};
  return powers;
}
/// "1/2", "1/2.5", "1/3" for a power of squared_speed_powers(), else "%g".
std::string power_label(double n);

/// Fits every law from the cases (cases that did not arrive are left out of
/// the speed fits and listed in warnings). Deterministic. Packings appear in
/// the order of their first case.
FitReport fit_cases(const std::vector<CaseResult>& cases);

/// The laws mission/ applies, from the fits (one PackingLaws per packing).
/// `cases` must be the vector fit_cases was given. ConfigError when a packing
/// has no attenuation law (no case with three usable slices): a calibration
/// without one would not be readable.
laws::Calibration calibration_from_fits(const FitReport& fits, const std::vector<CaseResult>& cases,
                                        const std::string& source, const std::string& provenance);

/// Attenuation factor a [1/m] of one case: the slope of ln E_peak against depth,
/// over the slices below the kicked region and above the bottom slice (weighted
/// least squares). Needs three slices or more.
/// As implemented: slices deeper than half a slice thickness (the median depth
/// spacing), the deepest slice left out, NaN and non-positive energies skipped;
/// unit weights with the covariance scaled by chi^2 / dof. NaN when fewer than
/// three slices remain.
laws::Estimate fit_attenuation(const CaseResult& c);
/// The same fit with its intercept and the slices it used (for plots and /fits).
AttenuationCaseFit fit_attenuation_detail(const CaseResult& c);

}  // namespace regoseis::calibrate
