// The seismic-energy source and the loss per wavelength: the crater-scaling
// law against the SCI crater it was fitted to reproduce, the ground speed at
// the source against the energy it carries, the Q law against its closed form,
// and the regimes, thresholds and observations built on them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calibrate/laws/laws.hpp"
#include "common/errors.hpp"
#include "law_helpers.hpp"
#include "mission/crater_scaling.hpp"
#include "mission/mission_parts.hpp"
#include "mission/source_model.hpp"
#include "mission/thresholds.hpp"

namespace regoseis::mission {
namespace {

using test::constant_pressure;

CraterInput sci_crater() {
  CraterInput c;
  c.impactor_mass_kg = 2.0;
  c.impactor_density_kg_m3 = 8960.0;
  c.speed_m_s = 2000.0;
  c.target_density_kg_m3 = 1190.0;
  c.gravity_m_s2 = 1.27e-4;
  c.material = crater_material("sand", "test");
  return c;
}

TEST(CraterScaling, SandInTheGravityRegimeGivesTheSciCraterItsRadius) {
  // Arakawa et al. 2020: an apparent diameter of 14.5 +/- 0.8 m.
  const CraterEstimate e = crater_radius(sci_crater());
  EXPECT_TRUE(e.gravity_regime);
  EXPECT_GT(e.radius_m, 0.5 * (14.5 - 0.8) * 0.95);
  EXPECT_LT(e.radius_m, 0.5 * (14.5 + 0.8) * 1.05);
  EXPECT_NEAR(e.impactor_radius_m, std::cbrt(3 * 2.0 / (4 * std::numbers::pi * 8960.0)), 1e-15);
}

TEST(CraterScaling, GravityRadiusFollowsItsExponents) {
  // R ~ m^(1/3) pi2^(-mu/(2+mu)): doubling U at fixed m multiplies R by
  // 4^(mu/(2+mu)); eight times the mass at the same density (a doubles)
  // multiplies it by 2 * 2^(-mu/(2+mu)).
  const CraterInput base = sci_crater();
  const double mu = base.material.mu, r0 = crater_radius(base).radius_m;
  CraterInput fast = base;
  fast.speed_m_s *= 2;
  EXPECT_NEAR(crater_radius(fast).radius_m / r0, std::pow(4.0, mu / (2 + mu)), 1e-12);
  CraterInput heavy = base;
  heavy.impactor_mass_kg *= 8;
  EXPECT_NEAR(crater_radius(heavy).radius_m / r0, 2.0 * std::pow(2.0, -mu / (2 + mu)), 1e-12);
}

TEST(CraterScaling, AStrongTargetStopsTheCraterAtItsStrengthLimit) {
  CraterInput c = sci_crater();
  c.material = crater_material("sand_fly_ash", "test");  // Y = 4 kPa, strength class
  const CraterEstimate e = crater_radius(c);
  EXPECT_FALSE(e.gravity_regime);
  EXPECT_LT(e.radius_m, 2.0) << "a 4 kPa target holds the SCI crater to about a metre";
  EXPECT_THROW(crater_material("mud", "source.crater_material"), ConfigError);
}

laws::PackingLaws q_law(double q, double v_exp = 0.0) {
  laws::PackingLaws p = test::law_with(std::log(0.1), 0.0, 0.0);
  laws::QualityFactorLaw law;
  law.coefficients = {std::log(q), v_exp, 0.0};
  law.kick_speed_m_s = {1e-6, 10.0};
  law.pressure_pa = {0.01, 1e5};
  p.quality_factor = law;
  return p;
}

Source seismic(double v_s, double length_m, double rs) {
  Source s{2000.0, rs, SeismicStart{{v_s, v_s, v_s}, length_m}};
  return s;
}

TEST(SeismicPropagation, AConstantQGivesTheClosedFormOfALossPerWavelength) {
  // ln v = ln v_s - (pi / (Q lambda)) (R - R_s) - ln(R / R_s).
  const double q = 20, lambda = 7.0, rs = 7.0, vs = 3e-3;
  const Propagation p(q_law(q), seismic(vs, lambda, rs), constant_pressure(0.2), 500.0);
  EXPECT_TRUE(p.closed_form());
  for (double r : {7.0, 10.0, 50.0, 300.0}) {
    const double want = std::log(vs) - std::numbers::pi / (q * lambda) * (r - rs) - std::log(r / rs);
    EXPECT_NEAR(p.ln_ground_speed(r), want, 1e-12) << r;
  }
  // The integrator reproduces the closed form.
  PropagationOptions o;
  o.closed_form_when_exact = false;
  const Propagation integrated(q_law(q), seismic(vs, lambda, rs), constant_pressure(0.2), 500.0, o);
  for (double r : {10.0, 50.0, 300.0}) EXPECT_NEAR(integrated.ln_ground_speed(r), p.ln_ground_speed(r), 1e-8);
}

TEST(SeismicPropagation, ALongerPulseLosesLessPerMetreInProportion) {
  // Same Q, twice the wavelength: half the loss per metre.
  const Propagation short_pulse(q_law(10), seismic(1e-3, 2.0, 2.0), constant_pressure(1.0), 400.0);
  const Propagation long_pulse(q_law(10), seismic(1e-3, 4.0, 2.0), constant_pressure(1.0), 400.0);
  EXPECT_NEAR(long_pulse.ln_a_source(), 0.5 * short_pulse.ln_a_source(), 1e-15);
  EXPECT_GT(long_pulse.ln_ground_speed(100.0), short_pulse.ln_ground_speed(100.0));
}

TEST(SeismicPropagation, ALawWithoutAQualityFactorIsRefusedForTheSeismicModel) {
  laws::PackingLaws none = test::law_with(std::log(0.1), 0.0, 0.0);
  EXPECT_THROW(Propagation(none, seismic(1e-3, 2.0, 2.0), constant_pressure(1.0), 100.0), ConfigError);
}

TEST(SeismicSource, TheGroundSpeedAtTheSourceCarriesTheRadiatedEnergy) {
  // E_s = k 2 pi R_s^2 rho c tau v_s^2 with tau = R_s / c: the flux through
  // the hemisphere integrated over the pulse returns eta E_k.
  Event e;
  e.mass_kg = 2.0;
  e.speed_m_s = 2000.0;
  e.source_radius_m = 7.25;
  e.source_radius_stated = true;
  SourceSpec spec;
  spec.model = SourceModel::SeismicEnergy;
  spec.efficiency = {1e-5, 1e-8, 1e-3, "test"};
  spec.wave_speed_m_s = 104.0;
  BodyInput bi;
  bi.name = "test";
  bi.mass_kg = 4.5e11;
  bi.radius_m = 448.0;
  const Body b = derive_body(bi);
  const SourceDescription d = describe_source(e, spec, b, b.gravity_m_s2, constant_pressure(0.18), q_law(20));
  ASSERT_TRUE(d.propagation.seismic.has_value());
  EXPECT_NEAR(d.pulse_duration_s, 7.25 / 104.0, 1e-15);
  EXPECT_NEAR(d.pulse_length_m, 7.25, 1e-12);
  for (std::size_t k = 0; k < 3; ++k) {
    const double v = d.propagation.seismic->speed_m_s[k];
    const double flux = kGaussianPulseShape * 2 * std::numbers::pi * 7.25 * 7.25 * b.bulk_density_kg_m3 * 104.0 *
                        d.pulse_duration_s * v * v;
    EXPECT_NEAR(flux / d.seismic_energy_j[k], 1.0, 1e-12);
  }
  EXPECT_NEAR(d.seismic_energy_j[1], 1e-5 * 4e6, 1e-9);
  // No radius and no crater material: the model says what it needs.
  e.source_radius_stated = false;
  EXPECT_THROW(describe_source(e, spec, b, b.gravity_m_s2, constant_pressure(0.18), q_law(20)), ConfigError);
}

TEST(SeismicSource, GaussianPulseConstantsAreTheirIntegrals) {
  // k_shape: int exp(-t^2 / (2 s^2)) dt over the FWHM 2 s sqrt(2 ln 2);
  // k_accel: max |d/dt exp(-t^2 / (2 s_v^2))| with s_v = FWHM_energy / (2 sqrt(ln 2)).
  const double s = 1.0, fwhm = 2 * s * std::sqrt(2 * std::log(2.0));
  EXPECT_NEAR(std::sqrt(2 * std::numbers::pi) * s / fwhm, kGaussianPulseShape, 1e-15);
  const double tau = 1.0, sv = tau / (2 * std::sqrt(std::log(2.0)));
  EXPECT_NEAR(std::exp(-0.5) / sv * tau, kPeakAccelerationFactor, 1e-15);
}

TEST(Thresholds, BoulderAndAccelerationSpeedsFollowTheirCriteria) {
  ThresholdSpec in;
  ThresholdSite site{0.37, 1.27e-4, 0.07};
  in.grain_diameter_m = 0.025;
  in.boulder_sizes_m = {0.3};
  in.friction_coefficient = 0.6;
  in.displacement_m = 0.01;
  const std::vector<Threshold> t = build_thresholds(in, site);
  const auto speed = [&](Threshold::Kind k) {
    for (const Threshold& x : t)
      if (x.kind == k) return x.speed_m_s;
    ADD_FAILURE() << threshold_kind_name(k);
    return 0.0;
  };
  const double g = 1.27e-4;
  EXPECT_NEAR(speed(Threshold::Kind::GrainHop), std::sqrt(2 * g * 0.025), 1e-15);
  EXPECT_NEAR(speed(Threshold::Kind::Acceleration), g * 0.07 / kPeakAccelerationFactor, 1e-18);
  EXPECT_NEAR(speed(Threshold::Kind::BoulderLift), std::sqrt(2 * g * 0.3), 1e-15);
  EXPECT_NEAR(speed(Threshold::Kind::BoulderSlide), std::sqrt(2 * 0.6 * g * 0.3), 1e-15);
  EXPECT_NEAR(speed(Threshold::Kind::Displacement), std::sqrt(2 * 0.6 * g * 0.01), 1e-15);
  for (std::size_t k = 1; k < t.size(); ++k) EXPECT_GE(t[k - 1].speed_m_s, t[k].speed_m_s) << "fastest first";
  // A spin that outruns gravity leaves no gravity-based threshold.
  site.effective_gravity_m_s2 = -1e-6;
  for (const Threshold& x : build_thresholds(in, site)) EXPECT_EQ(x.kind, Threshold::Kind::EscapeSpeed);
}

TEST(Body, TheSpinReducesTheEffectiveGravityAtTheEquatorOnly) {
  BodyInput bi;
  bi.name = "Didymos";
  bi.mass_kg = 5.2e11;
  bi.radius_m = 382.5;
  bi.spin_period_h = 2.26;
  const Body b = derive_body(bi);
  const double omega = 2 * std::numbers::pi / (2.26 * 3600);
  EXPECT_NEAR(b.effective_gravity_m_s2(0.0), b.gravity_m_s2 - omega * omega * 382.5, 1e-18);
  EXPECT_NEAR(b.effective_gravity_m_s2(90.0), b.gravity_m_s2, 1e-18);
  EXPECT_LT(b.effective_gravity_m_s2(0.0), 0.1 * b.gravity_m_s2) << "Didymos's equator is nearly unbound";
}

}  // namespace
}  // namespace regoseis::mission
