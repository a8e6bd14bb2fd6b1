// The physical gates: a case that breaks physics (not steady, not jammed, no
// arrival, an open energy budget, the overburden's work) is left out of every
// fit with its reason, and a law that breaks physics (a speed falling with
// pressure, attenuation rising with dissipation) is failed, not written.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "calibrate/fits.hpp"
#include "common/errors.hpp"
#include "synthetic.hpp"

namespace regoseis::calibrate {
namespace {

using test::only_packing;
using test::SweepModel;
using test::synthetic_sweep;

TEST(Gates, EachUnphysicalCaseIsLeftOutOfEveryFitWithItsReason) {
  SweepModel m;
  std::vector<CaseResult> cases = synthetic_sweep(m, 41);
  const FitReport clean = fit_cases(cases);
  struct Bad {
    std::size_t index;
    std::string reason;
  };
  std::vector<Bad> bad;
  cases[1].steady = false;
  cases[1].settle_diagnosis = "unbalanced force ratio 0.0003 (needs < 0.0001)";
  bad.push_back({1, "not at rest"});
  cases[2].jammed = false;
  bad.push_back({2, "not jammed"});
  cases[3].arrived = false;
  cases[3].wave_speed_m_s = 1e6;  // garbage that must not reach a fit
  bad.push_back({3, "direct pulse"});
  cases[4].dissipated_fraction = 1.4;
  bad.push_back({4, "outside [0, 1]"});
  cases[5].energy_budget_error = 0.05;
  bad.push_back({5, "energy budget"});
  for (double& d : cases[6].slice_dissipated_fraction) d = std::isfinite(d) ? -0.5 : d;  // a gaining wave
  bad.push_back({6, "above 1"});
  cases[7].pressure_rise_pa = -300;
  cases[7].pressure_rise_stderr_pa = 20;
  bad.push_back({7, "below 0"});
  cases[8].steady.reset();
  bad.push_back({8, "not recorded"});
  cases[10].overburden_work_fraction = 5.0;  // the piston drove the column
  bad.push_back({10, "overburden"});
  cases[11].overburden_work_fraction = std::numeric_limits<double>::quiet_NaN();  // not measured: unproven
  bad.push_back({11, "not measured"});
  // Within its uncertainty of 0: a slightly negative rise passes.
  cases[9].pressure_rise_pa = -5;
  cases[9].pressure_rise_stderr_pa = 10;
  const FitReport r = fit_cases(cases);
  const PackingFits& p = only_packing(r);
  ASSERT_EQ(p.rejected.size(), bad.size());
  for (std::size_t k = 0; k < bad.size(); ++k) {
    EXPECT_EQ(p.rejected[k].case_index, static_cast<int>(bad[k].index));
    ASSERT_FALSE(p.rejected[k].reasons.empty());
    EXPECT_NE(p.rejected[k].reasons.front().find(bad[k].reason), std::string::npos) << p.rejected[k].reasons.front();
  }
  EXPECT_EQ(p.used, p.cases - static_cast<int>(bad.size()));
  // Left out of every fit, not only the speed fits.
  EXPECT_EQ(p.attenuation_law.points, p.used);
  EXPECT_EQ(p.squared_speed[0].fit.points, p.used);
  EXPECT_LT(p.squared_speed[0].fit.points, clean.packings[0].squared_speed[0].fit.points);
  int gated_of_kick = 0, arrived_of_kick = 0;
  for (const CaseResult& c : cases)
    if (c.kick_label == cases[3].kick_label) {
      ++gated_of_kick;
      if (c.arrived) ++arrived_of_kick;
    }
  for (const RejectedCase& rc : p.rejected)
    if (cases[static_cast<std::size_t>(rc.case_index)].kick_label == cases[3].kick_label) --gated_of_kick;
  // "arrived" counts the arrivals, "used" the cases that passed every gate.
  EXPECT_EQ(p.speed_by_kick.at(cases[3].kick_label).used, gated_of_kick);
  EXPECT_EQ(p.speed_by_kick.at(cases[3].kick_label).arrived, arrived_of_kick);
  EXPECT_LT(p.speed_by_kick.at(cases[3].kick_label).arrived, p.speed_by_kick.at(cases[3].kick_label).cases);
}

TEST(Gates, ASpeedFallingWithPressureFailsTheWaveSpeedLaw) {
  SweepModel m;
  std::vector<CaseResult> cases = synthetic_sweep(m, 43);
  // Speeds that fall as the pressure grows (B < 0).
  for (CaseResult& c : cases) c.wave_speed_m_s = 300.0 - 20.0 * std::log10(c.overburden_pa + c.pressure_rise_pa);
  const FitReport r = fit_cases(cases);
  const PackingFits& p = only_packing(r);
  ASSERT_EQ(p.failed_laws.count("wave_speed"), 1u);
  EXPECT_NE(p.failed_laws.at("wave_speed").find("B ="), std::string::npos);
  EXPECT_TRUE(std::isnan(p.vp_floor_m_s.value));
  const laws::Calibration cal = calibration_from_fits(r, cases, "x", "y");
  EXPECT_FALSE(cal.packings.front().wave_speed.has_value()) << "a failed law is not used";
  ASSERT_EQ(cal.packings.front().failed_laws.size(), 1u);
}

TEST(Gates, AWaveSpeedLawWithNoRealSpeedInItsRangeIsFailedNotWritten) {
  SweepModel m;
  const std::vector<CaseResult> cases = synthetic_sweep(m, 44);
  FitReport r = fit_cases(cases);
  PackingFits& p = r.packings.front();
  ASSERT_TRUE(p.failed_laws.empty());
  // An intercept so negative that v^2 < 0 at the lowest pressure of the range:
  // the law file's reader would refuse it, so the writer must not produce it.
  SquaredSpeedFit& best = p.squared_speed[static_cast<std::size_t>(p.best_power_index)];
  best.fit.coefficients[0] = -1e12;
  const laws::Calibration cal = calibration_from_fits(r, cases, "x", "y");
  EXPECT_FALSE(cal.packings.front().wave_speed.has_value());
  ASSERT_EQ(cal.packings.front().failed_laws.size(), 1u);
  EXPECT_NE(cal.packings.front().failed_laws.front().find("wave_speed: v_p^2 = "), std::string::npos)
      << cal.packings.front().failed_laws.front();
}

TEST(Gates, AttenuationRisingWithDissipationFailsTheLaw) {
  SweepModel m;
  std::vector<CaseResult> cases = synthetic_sweep(m, 47);
  // Book more dissipation where the wave kept more energy: not a wave.
  for (CaseResult& c : cases) c.dissipated_fraction = std::pow(fit_study_attenuation(c).a_per_m.value, 0.5);
  const FitReport r = fit_cases(cases);
  const PackingFits& p = only_packing(r);
  ASSERT_EQ(p.failed_laws.count("attenuation"), 1u);
  // A packing without a usable attenuation law is left out of the laws and named.
  EXPECT_THROW(calibration_from_fits(r, cases, "x", "y"), ConfigError);
}

// ---------------------------------------------------------------- laws

}  // namespace
}  // namespace regoseis::calibrate
