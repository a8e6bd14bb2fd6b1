// The fits recover the laws synthetic sweeps were drawn from, within the
// uncertainties they state, and those uncertainties are honest (ensembles over
// seeds put about 68% of the estimates within one sigma).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "calibrate/fits.hpp"
#include "common/errors.hpp"
#include "synthetic.hpp"

namespace regoseis::calibrate {
namespace {

using test::only_packing;
using test::SweepModel;
using test::synthetic_case;
using test::synthetic_sweep;

double pull(double estimate, double sigma, double truth) { return (estimate - truth) / sigma; }

/// Fraction of |pulls| below 1 and the ratio of the mean stated sigma to the
/// scatter of the estimates: the two checks of an honest uncertainty.
struct Coverage {
  std::vector<double> estimates, sigmas;
  double truth = 0;
  double within_one_sigma() const {
    int n = 0;
    for (std::size_t i = 0; i < estimates.size(); ++i)
      if (std::fabs(estimates[i] - truth) < sigmas[i]) ++n;
    return static_cast<double>(n) / static_cast<double>(estimates.size());
  }
  double sigma_over_scatter() const {
    double mean = 0, s = 0, ss = 0;
    for (double e : estimates) mean += e;
    mean /= static_cast<double>(estimates.size());
    for (std::size_t i = 0; i < estimates.size(); ++i) {
      ss += (estimates[i] - mean) * (estimates[i] - mean);
      s += sigmas[i];
    }
    const double n = static_cast<double>(estimates.size());
    return (s / n) / std::sqrt(ss / (n - 1));
  }
};

// ---------------------------------------------------------------- LinearFit

TEST(LinearFit, StraightLineMatchesClosedFormCovariance) {
  // y = 1 + 2 x with sigma = 0.5 known: var(b) = s^2 / Sxx,
  // var(a) = s^2 (1/n + xbar^2 / Sxx), cov(a, b) = -s^2 xbar / Sxx.
  const std::vector<double> x{0, 1, 2, 3, 4, 5};
  std::vector<double> y;
  const double offsets[] = {0.1, -0.2, 0.05, 0.3, -0.1, -0.15};
  for (std::size_t i = 0; i < x.size(); ++i) y.push_back(1 + 2 * x[i] + offsets[i]);
  const std::vector<double> sigma(x.size(), 0.5);
  const LinearFit f = fit_line(x, y, sigma, ErrorScale::Absolute);
  ASSERT_TRUE(f.solved);
  const double n = 6, xbar = 2.5, sxx = 17.5, s2 = 0.25;
  EXPECT_NEAR(f.covariance_at(1, 1), s2 / sxx, 1e-14);
  EXPECT_NEAR(f.covariance_at(0, 0), s2 * (1 / n + xbar * xbar / sxx), 1e-14);
  EXPECT_NEAR(f.covariance_at(0, 1), -s2 * xbar / sxx, 1e-14);
  EXPECT_EQ(f.dof, 4);
  // chi2 = sum of squared residuals / s^2; reduced chi2 scaling multiplies the covariance by chi2 / dof.
  const LinearFit rel = fit_line(x, y, sigma, ErrorScale::Relative);
  EXPECT_NEAR(rel.covariance_at(1, 1), f.covariance_at(1, 1) * f.chi2 / 4, 1e-14);
  EXPECT_GT(f.r2, 0.99);
}

TEST(LinearFit, SingularDesignIsNotSolved) {
  const LinearFit f = fit_linear({{1, 1, 1}, {2, 2, 2}}, {1, 2, 3});
  EXPECT_FALSE(f.solved);
  EXPECT_TRUE(std::isnan(f.coefficients[0]));
  EXPECT_FALSE(fit_line({1.0}, {2.0}).solved);  // fewer points than coefficients
}

// ---------------------------------------------------------------- speed vs overburden

TEST(Fits, RecoverPowerLawExponentWithinUncertainty) {
  // v = v0 P^b exactly (no pressure rise to speak of), 2% scatter.
  const double v0 = 12.0, b = 0.25;
  Coverage exponent{{}, {}, b}, prefactor{{}, {}, v0};
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<CaseResult> cases;
    for (double p : {10.0, 30.0, 100.0, 300.0, 1e3, 3e3, 1e4, 3e4, 1e5, 3e5}) {
      CaseResult c = synthetic_case(SweepModel{}, p, "0.5", rng);
      c.pressure_rise_pa = 1e-3;
      c.wave_speed_m_s = v0 * std::pow(p, b) * (1 + 0.02 * g(rng));
      cases.push_back(c);
    }
    const FitReport r = fit_cases(cases);
    const SpeedVsPressure& s = only_packing(r).speed_by_kick.at("0.5");
    ASSERT_TRUE(s.log_fit.solved);
    EXPECT_FALSE(s.fallback_regime);
    EXPECT_EQ(s.log_fit.points, 10);
    if (seed == 1) {
      EXPECT_LT(std::fabs(pull(s.exponent.value, s.exponent.uncertainty, b)), 3.0) << s.exponent.value;
      EXPECT_LT(std::fabs(pull(s.prefactor_m_s.value, s.prefactor_m_s.uncertainty, v0)), 3.0);
      EXPECT_LT(s.exponent.uncertainty, 0.01);
      std::printf("power law, seed 1: b = %.5f +/- %.5f (true %.5f), v0 = %.4f +/- %.4f m/s (true %.4f)\n",
                  s.exponent.value, s.exponent.uncertainty, b, s.prefactor_m_s.value, s.prefactor_m_s.uncertainty, v0);
    }
    exponent.estimates.push_back(s.exponent.value);
    exponent.sigmas.push_back(s.exponent.uncertainty);
    prefactor.estimates.push_back(s.prefactor_m_s.value);
    prefactor.sigmas.push_back(s.prefactor_m_s.uncertainty);
  }
  // Sigma from 8 degrees of freedom: a t-distribution puts 65% within one
  // sigma; 300 seeds give a standard error of 2.8%.
  std::printf("power law over 300 seeds: %.1f%% of b and %.1f%% of v0 within 1 sigma; sigma / scatter %.3f, %.3f\n",
              100 * exponent.within_one_sigma(), 100 * prefactor.within_one_sigma(), exponent.sigma_over_scatter(),
              prefactor.sigma_over_scatter());
  EXPECT_NEAR(exponent.within_one_sigma(), 0.66, 0.09);
  EXPECT_NEAR(prefactor.within_one_sigma(), 0.66, 0.09);
  EXPECT_NEAR(exponent.sigma_over_scatter(), 1.0, 0.15);
  EXPECT_NEAR(prefactor.sigma_over_scatter(), 1.0, 0.15);
}

TEST(Fits, PowerLawUsesTheHighPressureRegimeOnly) {
  SweepModel m;
  m.kicks = {"0.5"};
  m.r0_pa = 150.0;  // dP = 75 Pa: the regime is P > 225 Pa, clear of the grid's 100 and 300
  const FitReport r = fit_cases(synthetic_sweep(m, 3));
  const SpeedVsPressure& s = only_packing(r).speed_by_kick.at("0.5");
  EXPECT_DOUBLE_EQ(s.power_law_min_pressure_pa, 300.0);
  EXPECT_EQ(s.log_fit.points, 6);  // 300 ... 1e5
  EXPECT_FALSE(s.fallback_regime);
}

TEST(Fits, PowerLawFallsBackToTheUpperHalfOfThePressures) {
  SweepModel m;
  m.kicks = {"0.5"};
  m.r0_pa = 3e4;  // dP = 1.5e4 Pa: only 1e5 exceeds 3 dP
  const FitReport r = fit_cases(synthetic_sweep(m, 3));
  const SpeedVsPressure& s = only_packing(r).speed_by_kick.at("0.5");
  EXPECT_TRUE(s.fallback_regime);
  EXPECT_DOUBLE_EQ(s.power_law_min_pressure_pa, 300.0);  // 11 pressures: the upper 6
  EXPECT_EQ(s.log_fit.points, 6);
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || w.find("upper half") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Fits, PlateauOnsetEqualsThePressureRise) {
  // v^2 = B (P + dP)^n with A = 0: the speed levels off below P ~ dP.
  SweepModel m;
  m.a_m2_s2 = 0.0;
  m.pressures_pa = {0.1, 0.3, 1, 3, 10, 30, 100, 300, 1e3, 3e3, 1e4, 3e4, 1e5};
  m.kicks = {"0.05", "0.5"};  // dP = 10 and 100 Pa
  const FitReport r = fit_cases(synthetic_sweep(m, 11));
  const PackingFits& p = only_packing(r);
  for (const std::string k : {"0.05", "0.5"}) {
    const SpeedVsPressure& s = p.speed_by_kick.at(k);
    const double dp = m.rise_pa(std::stod(k));
    // The onset is the kick's mean pressure rise (eq. 3); that mean is within
    // its standard error of the true rise.
    EXPECT_DOUBLE_EQ(s.plateau_onset_pa, s.pressure_rise_pa.value);
    EXPECT_LT(std::fabs(pull(s.pressure_rise_pa.value, s.pressure_rise_pa.uncertainty, dp)), 3.0);
    // The plateau's speed is the speed at the pressure rise alone, sqrt(B dP^n),
    // to within the curvature below the onset (P < dP adds at most a factor
    // 2^(n/2) = 1.19).
    const double plateau = std::sqrt(m.b() * std::pow(dp, m.n));
    EXPECT_GT(s.plateau_speed_m_s.value, 0.97 * plateau);
    EXPECT_LT(s.plateau_speed_m_s.value, 1.03 * plateau * std::pow(2.0, m.n / 2));
    // Cross-check: the high-pressure power law meets the plateau near P = dP.
    EXPECT_GT(s.plateau_crossing_pa, 0.5 * dp);
    EXPECT_LT(s.plateau_crossing_pa, 2.0 * dp);
    // The power law's exponent is close to n / 2 above 3 dP.
    EXPECT_NEAR(s.exponent.value, m.n / 2, 0.03);
    std::printf("kick %s: onset %.2f +/- %.2f Pa (true dP %.1f), crossing %.2f Pa, plateau %.2f m/s (sqrt(B dP^n) %.2f), b %.4f\n",
                k.c_str(), s.plateau_onset_pa, s.pressure_rise_pa.uncertainty, dp, s.plateau_crossing_pa,
                s.plateau_speed_m_s.value, plateau, s.exponent.value);
  }
}

TEST(Fits, PressureRiseLawRecoversCoefficientAndExponent) {
  SweepModel m;
  m.r0_pa = 150.0;
  m.r1 = 1.2;
  const PackingFits p = only_packing(fit_cases(synthetic_sweep(m, 5)));
  const LinearFit& f = p.pressure_rise_law;
  ASSERT_TRUE(f.solved);
  EXPECT_LT(std::fabs(pull(f.coefficients[1], f.uncertainty(1), m.r1)), 3.0);
  EXPECT_LT(std::fabs(pull(f.coefficients[0], f.uncertainty(0), std::log(m.r0_pa))), 3.0);
}

// ---------------------------------------------------------------- squared speed

TEST(Fits, SquaredSpeedFitFindsTheGeneratingPowerAndIntercept) {
  for (std::size_t j = 0; j < squared_speed_powers().size(); ++j) {
    SweepModel m;
    m.n = squared_speed_powers()[j];
    const FitReport r = fit_cases(synthetic_sweep(m, 100 + j));
    const PackingFits& p = only_packing(r);
    ASSERT_EQ(p.squared_speed.size(), 3u);
    EXPECT_EQ(p.best_power_index, static_cast<int>(j)) << "generated with n = " << power_label(m.n);
    const LinearFit& f = p.squared_speed[j].fit;
    ASSERT_TRUE(f.solved);
    EXPECT_LT(std::fabs(pull(f.coefficients[0], f.uncertainty(0), m.a_m2_s2)), 3.0)
        << "A = " << f.coefficients[0] << " +/- " << f.uncertainty(0);
    EXPECT_LT(std::fabs(pull(f.coefficients[1], f.uncertainty(1), m.b())), 3.0);
    EXPECT_LT(std::fabs(pull(p.vp_floor_m_s.value, p.vp_floor_m_s.uncertainty, std::sqrt(m.a_m2_s2))), 3.0);
    // K = rho A: the density is known to 0.2% per case, A to a few percent.
    EXPECT_NEAR(p.bulk_modulus_pa.value, p.bulk_density_kg_m3.value * f.coefficients[0], 1e-6 * p.bulk_modulus_pa.value);
    EXPECT_LT(std::fabs(pull(p.bulk_modulus_pa.value, p.bulk_modulus_pa.uncertainty, m.density_kg_m3 * m.a_m2_s2)), 3.0);
    std::printf("n = %s: best %s; A = %.1f +/- %.1f m^2/s^2 (true %.1f); vp floor %.2f +/- %.2f m/s; chi2/dof %.3g %.3g %.3g\n",
                power_label(m.n).c_str(), power_label(p.squared_speed[static_cast<std::size_t>(p.best_power_index)].power).c_str(),
                f.coefficients[0], f.uncertainty(0), m.a_m2_s2, p.vp_floor_m_s.value, p.vp_floor_m_s.uncertainty,
                p.squared_speed[0].fit.reduced_chi2(), p.squared_speed[1].fit.reduced_chi2(),
                p.squared_speed[2].fit.reduced_chi2());
  }
}

TEST(Fits, SquaredSpeedInterceptUncertaintyIsHonest) {
  SweepModel m;
  Coverage a{{}, {}, m.a_m2_s2};
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const PackingFits p = only_packing(fit_cases(synthetic_sweep(m, seed)));
    const LinearFit& f = p.squared_speed[0].fit;
    a.estimates.push_back(f.coefficients[0]);
    a.sigmas.push_back(f.uncertainty(0));
  }
  std::printf("intercept A over 200 seeds: %.1f%% within 1 sigma, sigma / scatter %.3f\n", 100 * a.within_one_sigma(),
              a.sigma_over_scatter());
  EXPECT_NEAR(a.within_one_sigma(), 0.68, 0.1);
  EXPECT_NEAR(a.sigma_over_scatter(), 1.0, 0.2);
}

TEST(Fits, NonPositiveInterceptGivesNoFloorAndAWarning) {
  SweepModel m;
  m.a_m2_s2 = -2000.0;  // unphysical, but a fit can land there
  m.pressures_pa = {100, 300, 1e3, 3e3, 1e4, 3e4, 1e5};
  const FitReport r = fit_cases(synthetic_sweep(m, 2));
  const PackingFits& p = only_packing(r);
  EXPECT_TRUE(std::isnan(p.vp_floor_m_s.value));
  EXPECT_TRUE(std::isnan(p.bulk_modulus_pa.value));
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || w.find("not positive") != std::string::npos;
  EXPECT_TRUE(warned);
}

// ---------------------------------------------------------------- attenuation

TEST(Fits, StudyAndPeakAttenuationEachRecoverTheirOwnQuantity) {
  // A case whose dissipation (the study's a = 0.2 per metre: the energy the
  // wave carries) and whose pulse spreading (the peak energy falls 20 times
  // faster, a_peak = 0.01 per metre) are both known.
  SweepModel m;
  m.c0 = std::log(0.2);
  m.c_v = m.c_p = 0.0;
  m.spreading = 0.05;
  Coverage study{{}, {}, 0.2}, peak{{}, {}, 0.01};
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    std::mt19937_64 rng(seed);
    const CaseResult c = synthetic_case(m, 100.0, "0.1", rng);
    const StudyAttenuationFit sf = fit_study_attenuation(c);
    const PeakAttenuationFit pf = fit_peak_attenuation(c);
    ASSERT_TRUE(sf.fit.solved) << sf.problem;
    ASSERT_TRUE(pf.fit.solved);
    // The study's fit uses every slice the pulse passed (the kicked one has
    // no peak time), the bottom one included; the peak fit leaves out the
    // kicked region and the floor.
    EXPECT_EQ(sf.slices, m.slices - 1);
    EXPECT_EQ(pf.slices, m.slices - 2);
    EXPECT_NEAR(sf.depth_m.max, m.bottom_depth_m(), 1e-12);
    study.estimates.push_back(sf.a_per_m.value);
    study.sigmas.push_back(sf.a_per_m.uncertainty);
    peak.estimates.push_back(pf.a_per_m.value);
    peak.sigmas.push_back(pf.a_per_m.uncertainty);
    // Neither stands in for the other: they differ by the spreading, far
    // beyond either's uncertainty.
    EXPECT_GT(sf.a_per_m.value, 5 * pf.a_per_m.value);
  }
  std::printf("study a over 300 seeds: %.1f%% within 1 sigma, sigma / scatter %.3f; peak a: %.1f%%, %.3f\n",
              100 * study.within_one_sigma(), study.sigma_over_scatter(), 100 * peak.within_one_sigma(),
              peak.sigma_over_scatter());
  for (const Coverage* c : {&study, &peak}) {
    EXPECT_NEAR(c->within_one_sigma(), 0.67, 0.09);
    EXPECT_NEAR(c->sigma_over_scatter(), 1.0, 0.15);
  }
}

TEST(Fits, StudyAttenuationIsTheRemainingEnergyOverTheDepth) {
  // Noise-free: 80% of the kick's energy dissipated by the time the peak
  // reaches 0.73 m, linearly in ln(E_wave) (the study's reading): a = 0.2^(1/0.73).
  CaseResult c;
  const double z_bottom = 0.73, left = 0.2;
  for (int s = 0; s < 10; ++s) {
    const double z = z_bottom * (s + 1) / 10.0;
    c.slice_depth_m.push_back(z);
    c.slice_dissipated_fraction.push_back(1.0 - std::pow(left, z / z_bottom));
  }
  const StudyAttenuationFit f = fit_study_attenuation(c);
  ASSERT_TRUE(f.fit.solved);
  EXPECT_NEAR(f.a_per_m.value, std::pow(left, 1.0 / z_bottom), 1e-12);
  EXPECT_NEAR(f.a_per_m.value, 0.110, 0.001);  // the study's round 0.1 per metre
}

TEST(Fits, PropagationFitPartsTheEntryLossFromTheLossPerMetre) {
  // Half of the kick's energy lost where the kicked layer strikes the column,
  // then a_prop = 0.3 per metre: the fit with an intercept recovers both, and
  // the study's fit through the origin carries the entry loss as well.
  CaseResult c;
  const double entry = 0.5, a_prop = 0.3;
  for (int s = 0; s < 14; ++s) {
    const double z = 0.075 + 0.05 * s;
    c.slice_depth_m.push_back(z);
    c.slice_dissipated_fraction.push_back(1.0 - entry * std::pow(a_prop, z));
  }
  const StudyAttenuationFit f = fit_study_attenuation(c);
  ASSERT_TRUE(f.propagation.solved);
  EXPECT_NEAR(f.propagation_a_per_m.value, a_prop, 1e-12);
  EXPECT_NEAR(f.entry_fraction.value, entry, 1e-12);
  EXPECT_LT(f.a_per_m.value, 0.5 * a_prop) << "the study's a includes the entry loss";
}

TEST(Fits, StudyAttenuationNeedsThreeSlicesAndEnergyLeft) {
  SweepModel m;
  std::mt19937_64 rng(4);
  CaseResult c = synthetic_case(m, 100.0, "0.1", rng);
  for (std::size_t s = 3; s < c.slice_dissipated_fraction.size(); ++s) c.slice_dissipated_fraction[s] = std::nan("");
  StudyAttenuationFit f = fit_study_attenuation(c);
  EXPECT_EQ(f.slices, 3);
  EXPECT_TRUE(f.fit.solved);
  c.slice_dissipated_fraction[2] = std::nan("");
  f = fit_study_attenuation(c);
  EXPECT_TRUE(std::isnan(f.a_per_m.value));
  EXPECT_NE(f.problem.find("3 are needed"), std::string::npos) << f.problem;
  c.slice_dissipated_fraction[1] = 1.2;  // more booked than the kick gave
  f = fit_study_attenuation(c);
  EXPECT_TRUE(std::isnan(f.a_per_m.value));
  EXPECT_NE(f.problem.find("all of the kick's energy"), std::string::npos) << f.problem;
}

TEST(Fits, QualityFactorIsTheLossPerPulseLength) {
  // ln a = -2 pi / (Q L): a shorter pulse of the same Q loses more per metre.
  SweepModel m;
  m.c_v = m.c_p = 0.0;
  std::mt19937_64 rng(9);
  const CaseResult c = synthetic_case(m, 100.0, "0.1", rng);
  const StudyAttenuationFit sf = fit_study_attenuation(c);
  const QualityFactorFit q = quality_factor(c, sf.propagation_a_per_m);
  ASSERT_TRUE(q.problem.empty()) << q.problem;
  EXPECT_NEAR(q.q.value, -2 * std::numbers::pi / (c.pulse_length_m * std::log(sf.propagation_a_per_m.value)),
              1e-9 * q.q.value);
  EXPECT_LT(std::fabs(pull(q.q.value, q.q.uncertainty, m.quality_factor(0.1, 100.0))), 3.0);
  // No pulse length, or no attenuation: no Q, and the reason in words.
  CaseResult bare = c;
  bare.pulse_length_m = std::nan("");
  EXPECT_FALSE(quality_factor(bare, sf.propagation_a_per_m).problem.empty());
  EXPECT_FALSE(quality_factor(c, laws::Estimate{1.0, 0.1}).problem.empty());
}

TEST(Fits, AttenuationSummaryLawRecoversItsCoefficients) {
  SweepModel m;
  const FitReport r = fit_cases(synthetic_sweep(m, 21));
  const PackingFits& p = only_packing(r);
  const LinearFit& f = p.attenuation_law;
  ASSERT_TRUE(f.solved);
  ASSERT_EQ(f.coefficients.size(), 3u);
  const double truth[] = {m.c0, m.c_v, m.c_p};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT(std::fabs(pull(f.coefficients[k], f.uncertainty(k), truth[k])), 3.0)
        << "c" << k << " = " << f.coefficients[k] << " +/- " << f.uncertainty(k) << ", true " << truth[k];
    for (std::size_t l = 0; l < 3; ++l) EXPECT_DOUBLE_EQ(f.covariance_at(k, l), f.covariance_at(l, k));
  }
  // The peak-motion law carries the spreading on top: its c0 is ln s lower.
  const LinearFit& pk = p.peak_attenuation_law;
  ASSERT_TRUE(pk.solved);
  EXPECT_LT(std::fabs(pull(pk.coefficients[0], pk.uncertainty(0), m.c0 + std::log(m.spreading))), 3.0);
  std::printf("attenuation law: c0 = %.4f +/- %.4f (%.4f), c_v = %.4f +/- %.4f (%.4f), c_p = %.4f +/- %.4f (%.4f), chi2/dof %.3f\n",
              f.coefficients[0], f.uncertainty(0), m.c0, f.coefficients[1], f.uncertainty(1), m.c_v, f.coefficients[2],
              f.uncertainty(2), m.c_p, f.reduced_chi2());
  EXPECT_EQ(f.points, 44);
  EXPECT_DOUBLE_EQ(p.attenuation_kick_speed_m_s.min, 0.01);
  EXPECT_DOUBLE_EQ(p.attenuation_kick_speed_m_s.max, 0.5);
  EXPECT_DOUBLE_EQ(p.attenuation_pressure_pa.min, 1.0);
  EXPECT_DOUBLE_EQ(p.attenuation_pressure_pa.max, 1e5);
  // Per kick, the weighted mean over the pressures lies within the range of a over them.
  for (const std::string& k : m.kicks) {
    const double v = std::stod(k);
    const double a = p.attenuation_by_kick.at(k).value;
    EXPECT_LT(a, m.a_per_m(v, 1.0));
    EXPECT_GT(a, m.a_per_m(v, 1e5));
  }
  // More dissipation, less energy carried: the sign check passes.
  ASSERT_TRUE(p.attenuation_vs_dissipation.solved);
  EXPECT_LT(p.attenuation_vs_dissipation.coefficients[1], 0.0);
  EXPECT_EQ(p.failed_laws.count("attenuation"), 0u);
}

TEST(Fits, QualityFactorLawRecoversAPowerLawQ) {
  // With a constant a and a wave speed sqrt(B) P^(n/2) (no floor, a
  // negligible pressure rise), Q = -2 pi / (c tau ln a) goes as P^(-n/2):
  // exactly the law's form, ln Q = c0 + c_p ln P with c_p = -n/2.
  SweepModel m;
  m.a_m2_s2 = 0.0;
  m.r0_pa = 1e-9;
  m.c_v = m.c_p = 0.0;
  const PackingFits p = only_packing(fit_cases(synthetic_sweep(m, 23)));
  const LinearFit& f = p.quality_factor_law;
  ASSERT_TRUE(f.solved);
  EXPECT_LT(std::fabs(pull(f.coefficients[2], f.uncertainty(2), -m.n / 2)), 3.0)
      << f.coefficients[2] << " +/- " << f.uncertainty(2);
  EXPECT_LT(std::fabs(pull(f.coefficients[1], f.uncertainty(1), 0.0)), 3.0);
  laws::QualityFactorLaw law;
  for (std::size_t k = 0; k < 3; ++k) law.coefficients[k] = f.coefficients[k];
  for (double v : {0.01, 0.1, 0.5})
    for (double pr : {1.0, 100.0, 1e4}) EXPECT_NEAR(law.q(v, pr) / m.quality_factor(v, pr), 1.0, 0.05);
}

TEST(Fits, AttenuationLawWithOneKickAndPressureIsConstant) {
  SweepModel m;
  m.kicks = {"0.1"};
  m.pressures_pa = {100.0};
  std::mt19937_64 rng(8);
  std::vector<CaseResult> cases;
  for (int i = 0; i < 5; ++i) cases.push_back(synthetic_case(m, 100.0, "0.1", rng, static_cast<std::uint64_t>(i)));
  const FitReport r = fit_cases(cases);
  const PackingFits& p = only_packing(r);
  const laws::Calibration cal = calibration_from_fits(r, cases, "test", "test");
  const laws::AttenuationLaw& law = cal.packings.front().attenuation;
  EXPECT_TRUE(law.is_constant());
  EXPECT_NEAR(law.a_per_m(0.1, 100.0), m.a_per_m(0.1, 100.0), 4 * p.attenuation_by_kick.at("0.1").uncertainty);
  for (std::size_t k = 3; k < 9; ++k) EXPECT_EQ(law.covariance[k], 0.0);
}

// ---------------------------------------------------------------- dissipated fraction

TEST(Fits, DissipatedFractionRisesWithTheKickWhenFasterKicksAttenuateMore) {
  SweepModel m;  // c_v < 0: faster kicks keep less energy
  const PackingFits p = only_packing(fit_cases(synthetic_sweep(m, 31)));
  const LinearFit& f = p.dissipated_vs_kick;
  ASSERT_TRUE(f.solved);
  EXPECT_GT(f.coefficients[1], 0.0);
  for (const std::string& k : m.kicks) {
    // The model's own mean over the pressures: 1 - a(v, P)^z at the bottom.
    double truth = 0;
    for (double pr : m.pressures_pa) truth += 1 - std::pow(m.a_per_m(std::stod(k), pr), m.bottom_depth_m());
    truth /= static_cast<double>(m.pressures_pa.size());
    const laws::Estimate e = p.dissipated_by_kick.at(k);
    EXPECT_LT(std::fabs(pull(e.value, e.uncertainty, truth)), 3.0) << k;
  }
}

// ---------------------------------------------------------------- the gates

TEST(Fits, CalibrationFromFitsCarriesTheLawsPerPacking) {
  SweepModel rcp, hcp;
  hcp.packing = "hcp";
  hcp.a_m2_s2 = 6400;
  hcp.c0 = std::log(0.2);
  std::vector<CaseResult> cases = synthetic_sweep(rcp, 51);
  for (const CaseResult& c : synthetic_sweep(hcp, 52)) cases.push_back(c);
  const FitReport r = fit_cases(cases);
  ASSERT_EQ(r.packings.size(), 2u);
  EXPECT_EQ(r.packings[0].packing, "rcp");
  EXPECT_EQ(r.packings[1].packing, "hcp");
  const laws::Calibration cal = calibration_from_fits(r, cases, "sweep.h5", "regoseis test");
  EXPECT_EQ(cal.source, "sweep.h5");
  EXPECT_EQ(cal.provenance, "regoseis test");
  EXPECT_FALSE(cal.round_law);
  ASSERT_EQ(cal.packings.size(), 2u);
  for (const SweepModel* m : {&rcp, &hcp}) {
    const laws::PackingLaws& pl = cal.packing(m->packing);
    ASSERT_TRUE(pl.wave_speed.has_value());
    const laws::WaveSpeedLaw& w = *pl.wave_speed;
    EXPECT_DOUBLE_EQ(w.power, 0.5);
    EXPECT_NEAR(w.rise_exponent, m->r1, 0.05);
    EXPECT_NEAR(w.rise_coefficient_pa, m->r0_pa, 0.1 * m->r0_pa);
    EXPECT_DOUBLE_EQ(w.pressure_pa.min, 1.0);
    EXPECT_DOUBLE_EQ(w.kick_speed_m_s.max, 0.5);
    // The law gives back the speeds it was fitted to, to about the noise.
    for (double p : {1.0, 100.0, 1e4})
      for (double v : {0.01, 0.5}) EXPECT_NEAR(w.speed_m_s(p, v) / m->speed_m_s(p, v), 1.0, 0.03);
    EXPECT_NEAR(pl.attenuation.a_per_m(0.1, 100.0) / m->a_per_m(0.1, 100.0), 1.0, 0.05);
    EXPECT_TRUE(pl.attenuation.covers(0.1, 100.0));
    EXPECT_FALSE(pl.attenuation.covers(1.0, 100.0));
    EXPECT_NEAR(pl.vp_floor_m_s.value, std::sqrt(m->a_m2_s2), 3 * pl.vp_floor_m_s.uncertainty);
  }
}

TEST(Fits, CalibrationWithoutAnyAttenuationFitIsRefused) {
  SweepModel m;
  std::vector<CaseResult> cases = synthetic_sweep(m, 61);
  for (CaseResult& c : cases) c.slice_dissipated_fraction.assign(c.slice_dissipated_fraction.size(), std::nan(""));
  const FitReport r = fit_cases(cases);
  EXPECT_THROW(calibration_from_fits(r, cases, "x", "y"), ConfigError);
}

TEST(Fits, FitsAreDeterministic) {
  SweepModel m;
  const std::vector<CaseResult> cases = synthetic_sweep(m, 71);
  const FitReport a = fit_cases(cases), b = fit_cases(cases);
  EXPECT_EQ(a.packings[0].attenuation_law.coefficients, b.packings[0].attenuation_law.coefficients);
  EXPECT_EQ(a.packings[0].squared_speed[1].fit.covariance, b.packings[0].squared_speed[1].fit.covariance);
  EXPECT_EQ(a.warnings, b.warnings);
}

}  // namespace
}  // namespace regoseis::calibrate
