// Scenario files: the shipped five run and give verdicts that do not jump under
// a 1% change of any input; bad files fail with file:line:column; the body's
// derived figures; calibration selection.
#include "mission/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "test_support.hpp"

namespace regoseis::mission {
namespace {

using test::ScratchDir;
using test::valid_scenario_text;

const std::vector<std::string> kShipped = {"ryugu_sci.toml", "itokawa_touchdown.toml", "bennu_tag.toml", "didymos_reimpact.toml",
                                           "dimorphos_dart.toml", "didymos_debris.toml"};

std::string shipped(const std::string& name) { return test::source_dir() + "/scenarios/mission/" + name; }

LoadedCalibration study() { return load_calibration({CalibrationChoice::Kind::Study, "", "test"}, {}); }

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t k = text.find(from);
  if (k == std::string::npos) throw std::logic_error("test: no '" + from + "' in the scenario");
  return text.replace(k, from.size(), to);
}

// 1-based line and column where `needle` starts in `text`.
std::pair<int, int> position_of(const std::string& text, const std::string& needle) {
  const std::size_t k = text.find(needle);
  if (k == std::string::npos) throw std::logic_error("test: no '" + needle + "'");
  int line = 1, col = 1;
  for (std::size_t i = 0; i < k; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// Parses `text` as a file and returns the ConfigError it must raise.
ConfigError config_error_of(const std::string& text) {
  try {
    (void)parse_scenario(io::TomlDocument::parse_string(text, "bad.toml"));
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return ConfigError("", "", "");
}

void expect_at(const ConfigError& e, std::pair<int, int> where) {
  ASSERT_TRUE(e.where().has_value()) << e.what();
  EXPECT_EQ(e.where()->file, "bad.toml");
  EXPECT_EQ(e.where()->line, where.first) << e.what();
  EXPECT_EQ(e.where()->column, where.second) << e.what();
  const std::string prefix = "bad.toml:" + std::to_string(where.first) + ":" + std::to_string(where.second) + ": ";
  EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
}

// ------------------------------------------------------------- shipped scenarios

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, RunsAndGivesAVerdictWithItsCalibration) {
  const Scenario s = read_scenario(shipped(GetParam()));
  const MissionResult r = run_scenario(s, load_scenario_calibration(s, std::nullopt, {"/nonexistent/cal.h5"}));
  EXPECT_EQ(r.rows.size(), s.input.distances_m.size());
  EXPECT_FALSE(r.verdict.empty());
  EXPECT_GE(r.threshold_results.size(), 2u);
  EXPECT_TRUE(r.calibration.fell_back_to_round_law);
  EXPECT_NE(r.calibration.note.find("round law"), std::string::npos);
  for (const auto& row : r.rows)
    if (!row.inside_source_radius) {
      EXPECT_GT(row.ground_speed_m_s[1], 0.0);
      EXPECT_LE(row.ground_speed_m_s[1], s.input.event.speed_m_s);
    }
}

// No cliff: a 1% change of any input moves every threshold distance a little
// (the law is smooth) and never changes what kind of answer it is.
TEST_P(ShippedScenario, VerdictIsStableUnderAOnePercentChangeOfAnyInput) {
  const Scenario base = read_scenario(shipped(GetParam()));
  const LoadedCalibration cal = study();
  const MissionResult ref = run_mission(base.input, cal);

  using Edit = std::function<void(MissionInput&, double)>;
  std::vector<std::pair<std::string, Edit>> edits = {
      {"event.speed_m_s", [](MissionInput& m, double f) { m.event.speed_m_s *= f; }},
      {"event.mass_kg", [](MissionInput& m, double f) { m.event.mass_kg *= f; }},
      {"event.source_radius_m", [](MissionInput& m, double f) { m.event.source_radius_m *= f; }},
      {"pressure.depth_m", [](MissionInput& m, double f) { m.pressure.depth_m *= f; }},
      {"distances", [](MissionInput& m, double f) {
         for (double& r : m.distances_m) r = std::min(r * f, r);  // stay on the body
       }}};
  const BodyInput& b = base.input.body;
  if (b.mass_kg) edits.push_back({"body.mass_kg", [](MissionInput& m, double f) { *m.body.mass_kg *= f; }});
  if (b.gm_m3_s2) edits.push_back({"body.gm_m3_s2", [](MissionInput& m, double f) { *m.body.gm_m3_s2 *= f; }});
  if (b.radius_m) edits.push_back({"body.radius_m", [](MissionInput& m, double f) { *m.body.radius_m *= f; }});
  if (b.bulk_density_kg_m3)
    edits.push_back({"body.bulk_density_kg_m3", [](MissionInput& m, double f) { *m.body.bulk_density_kg_m3 *= f; }});
  if (base.input.thresholds.grain_diameter_m)
    edits.push_back({"thresholds.grain_diameter_m",
                     [](MissionInput& m, double f) { *m.thresholds.grain_diameter_m *= f; }});
  if (!base.input.thresholds.user_speeds_m_s.empty())
    edits.push_back({"thresholds.user_speeds_m_s", [](MissionInput& m, double f) {
                       for (double& v : m.thresholds.user_speeds_m_s) v *= f;
                     }});
  if (base.input.far_side_distance_m)
    edits.push_back({"far_side.distance_m",
                     [](MissionInput& m, double f) { *m.far_side_distance_m *= f; }});

  for (const auto& [what, edit] : edits) {
    for (double f : {0.99, 1.01}) {
      MissionInput in = base.input;
      edit(in, f);
      // A smaller body moves its far side in: keep the distances on it.
      const double reach = farthest_distance_m(derive_body(in.body), in.pressure);
      for (double& r : in.distances_m) r = std::min(r, reach);
      if (in.far_side_distance_m) in.far_side_distance_m = std::min(*in.far_side_distance_m, reach);
      const MissionResult r = run_mission(in, cal);
      ASSERT_EQ(r.threshold_results.size(), ref.threshold_results.size()) << what;
      for (std::size_t k = 0; k < r.threshold_results.size(); ++k) {
        const auto& a = ref.threshold_results[k].central();
        const auto& c = r.threshold_results[k].central();
        EXPECT_EQ(c.kind, a.kind) << GetParam() << ": " << what << " x " << f;
        if (c.kind == a.kind && c.kind == Propagation::Crossing::Found) {
          EXPECT_NEAR(c.distance_m, a.distance_m, 0.05 * a.distance_m) << GetParam() << ": " << what << " x " << f;
        }
      }
      ASSERT_EQ(r.far_side.has_value(), ref.far_side.has_value());
      if (r.far_side) {
        EXPECT_EQ(r.far_side->exceeds, ref.far_side->exceeds) << what;
      }
    }
  }
}

std::string scenario_name(const ::testing::TestParamInfo<std::string>& p) {
  return p.param.substr(0, p.param.find('.'));
}
INSTANTIATE_TEST_SUITE_P(All, ShippedScenario, ::testing::ValuesIn(kShipped), scenario_name);

TEST(ShippedScenarios, RyuguReproducesTheStudysWorkedExampleWithTheStudysSource) {
  Scenario s = read_scenario(shipped("ryugu_sci.toml"));
  s.input.source.model = SourceModel::Study;
  const MissionResult r = run_scenario(s, study());
  bool found = false;
  for (const auto& row : r.rows)
    if (row.distance_m == 10.0) {
      EXPECT_NEAR(row.ground_speed_m_s[1], 0.002, 2e-5);
      found = true;
    }
  EXPECT_TRUE(found);
  // From the 7.25 m crater rim the ground already moves below escape speed.
  EXPECT_EQ(r.threshold_results.front().threshold.kind, Threshold::Kind::EscapeSpeed);
  EXPECT_EQ(r.threshold_results.front().central().kind, Propagation::Crossing::InsideSource);
}

TEST(ShippedScenarios, RyuguSeismicSourceMovesBouldersBeyondTheRim) {
  // The seismic-energy source: a centimetre's slide reaches beyond the
  // crater rim (Honda et al. 2021 saw boulders move out to about 30 m).
  const MissionResult r = run_scenario(read_scenario(shipped("ryugu_sci.toml")), study());
  EXPECT_EQ(r.source.model, SourceModel::SeismicEnergy);
  EXPECT_EQ(r.regime, Regime::Seismic);
  bool found = false;
  for (const ThresholdResult& t : r.threshold_results)
    if (t.threshold.kind == Threshold::Kind::Displacement) {
      found = true;
      ASSERT_EQ(t.central().kind, Propagation::Crossing::Found);
      EXPECT_GT(t.central().distance_m, r.source.radius_m);
    }
  EXPECT_TRUE(found);
  ASSERT_TRUE(r.source.crater.has_value());
  EXPECT_NEAR(r.source.crater->radius_m, 7.25, 0.15 * 7.25) << "the crater-scaling law gives the SCI crater";
}

TEST(ShippedScenarios, RyuguVerdictSaysWhenOnlyTheBandReachesAnObservation) {
  // The seismic efficiency's band (1e-8 to 1e-3) agrees with much: each
  // extent is also held, by the same factor-1.5 rule, against the central
  // estimate alone, and the sentence says when only the band agrees.
  const MissionResult r = run_scenario(read_scenario(shipped("ryugu_sci.toml")), study());
  int extents = 0;
  for (const ObservationResult& o : r.observations) {
    if (!o.comparable) continue;
    EXPECT_TRUE(!o.central_agrees || o.agrees) << "the central estimate lies inside the band: " << o.sentence;
    if (o.observation.compare == Observation::Compare::Threshold) {
      ++extents;
      const double x = o.observation.distance_m, c = o.predicted_m[1];
      bool central = false;
      switch (o.observation.bound) {
        case Observation::Bound::About: central = x >= c / 1.5 && x <= 1.5 * c; break;
        case Observation::Bound::AtMost: central = c <= 1.5 * x; break;
        case Observation::Bound::AtLeast: central = c >= x / 1.5; break;
      }
      EXPECT_EQ(o.central_agrees, central) << o.sentence;
    }
    const bool band_only = o.sentence.find("within the band only") != std::string::npos;
    EXPECT_EQ(band_only, o.agrees && !o.central_agrees) << o.sentence;
  }
  EXPECT_EQ(extents, 2) << "the boulders' slide and the grains' hop";
}

TEST(ShippedScenarios, DartIsOutsideTheSeismicRegimeAndSaysWhy) {
  // A crater comparable to the body: the verdict says outside, not a far-side speed.
  const MissionResult r = run_scenario(read_scenario(shipped("dimorphos_dart.toml")), study());
  EXPECT_EQ(r.regime, Regime::Outside);
  ASSERT_FALSE(r.regime_warnings.empty());
  EXPECT_NE(r.regime_warnings.front().find("reshapes the body"), std::string::npos) << r.regime_warnings.front();
  EXPECT_EQ(r.verdict.rfind("DART on Dimorphos: outside the seismic regime", 0), 0u) << r.verdict;
  for (Regime g : r.row_regimes) EXPECT_EQ(g, Regime::Outside);
  ASSERT_TRUE(r.source.crater.has_value());
  EXPECT_GT(r.source.radius_m, kOutsideSourceFraction * r.body->radius_m);
  // The reshaping (a regime observation) agrees; the crater's size is held
  // against the crater-scaling radius whatever the regime.
  int regime_observations = 0;
  for (const auto& o : r.observations)
    if (o.predicted.rfind("regime ", 0) == 0) {
      ++regime_observations;
      EXPECT_TRUE(o.agrees) << o.sentence;
    }
  EXPECT_EQ(regime_observations, 1);
}

// ------------------------------------------------------------- bad files

TEST(BadScenario, UnknownKeyIsRejectedWithASuggestion) {
  const std::string text = replace(valid_scenario_text(), "source_radius_m = 1.0", "source_radus_m = 1.0");
  const ConfigError e = config_error_of(text);
  expect_at(e, position_of(text, "source_radus_m"));
  EXPECT_NE(std::string(e.what()).find("unknown key 'source_radus_m'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("did you mean 'source_radius_m'?"), std::string::npos) << e.what();
}

TEST(BadScenario, MisspeltRequiredKeyIsReportedWithTheSpellingFound) {
  const std::string text = replace(valid_scenario_text(), "speed_m_s = 2000.0", "sped_m_s = 2000.0");
  const ConfigError e = config_error_of(text);
  EXPECT_NE(std::string(e.what()).find("event.speed_m_s"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("sped_m_s"), std::string::npos) << e.what();
}

TEST(BadScenario, MissingKeyIsNamedAtItsTable) {
  const std::string text = replace(valid_scenario_text(), "speed_m_s = 2000.0\n", "");
  const ConfigError e = config_error_of(text);
  expect_at(e, position_of(text, "[event]"));
  EXPECT_EQ(e.key(), "event.speed_m_s");
  EXPECT_NE(std::string(e.what()).find("required"), std::string::npos) << e.what();
}

TEST(BadScenario, WrongTypeSaysWhatWasFound) {
  const std::string text = replace(valid_scenario_text(), "mass_kg = 2.0", "mass_kg = \"two\"");
  const ConfigError e = config_error_of(text);
  expect_at(e, position_of(text, "\"two\""));
  EXPECT_EQ(e.key(), "event.mass_kg");
  EXPECT_NE(std::string(e.what()).find("a string"), std::string::npos) << e.what();
}

TEST(BadScenario, NegativeMassIsRejectedAtItsValue) {
  const std::string text = replace(valid_scenario_text(), "mass_kg = 4.50e11", "mass_kg = -4.50e11");
  const ConfigError e = config_error_of(text);
  expect_at(e, position_of(text, "-4.50e11"));
  EXPECT_EQ(e.key(), "body.mass_kg");
}

TEST(BadScenario, NegativeSpeedIsRejectedAtItsValue) {
  const std::string text = replace(valid_scenario_text(), "speed_m_s = 2000.0", "speed_m_s = -2000.0");
  const ConfigError e = config_error_of(text);
  expect_at(e, position_of(text, "-2000.0"));
  EXPECT_EQ(e.key(), "event.speed_m_s");
}

TEST(BadScenario, NegativeDistanceIsRejectedAtTheElement) {
  const std::string text = replace(valid_scenario_text(), "[1.0, 2.0, 5.0", "[1.0, -2.0, 5.0");
  const ConfigError e = config_error_of(text);
  expect_at(e, position_of(text, "-2.0"));
  EXPECT_EQ(e.key(), "distances.values_m");
}

TEST(BadScenario, InconsistentMassSizeAndDensityNamesTheKeys) {
  const std::string text = replace(valid_scenario_text(), "bulk_density_kg_m3 = 1190.0", "bulk_density_kg_m3 = 1500.0");
  const ConfigError e = config_error_of(text);
  expect_at(e, position_of(text, "1500.0"));
  const std::string m = e.what();
  EXPECT_NE(m.find("body.bulk_density_kg_m3"), std::string::npos) << m;
  EXPECT_NE(m.find("body.mass_kg and body.radius_m"), std::string::npos) << m;
  EXPECT_NE(m.find("disagree"), std::string::npos) << m;
}

TEST(BadScenario, DistanceBeyondTheBodyIsRejected) {
  const std::string text = replace(valid_scenario_text(), "10.0, 20.0]", "10.0, 2000.0]");
  const ConfigError e = config_error_of(text);
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.key(), "distances");
  EXPECT_NE(std::string(e.what()).find("distances up to 1.41e+03 m"), std::string::npos) << e.what();
}

TEST(BadScenario, NotTomlAtAllGivesTheParsersPosition) {
  const ConfigError e = config_error_of("name = \"x\"\n[event\nmass_kg = 1\n");
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, 2) << e.what();
}

TEST(BadScenario, MissingCalibrationFileIsAConfigErrorAtItsKey) {
  ScratchDir dir;
  const std::string path = dir.file("s.toml");
  const std::string text = replace(valid_scenario_text(), "calibration = \"study\"", "calibration = \"nope.h5\"");
  test::write_file(path, text);
  const Scenario s = read_scenario(path);
  EXPECT_EQ(s.calibration.kind, CalibrationChoice::Kind::File);
  EXPECT_EQ(s.calibration.path, dir.file("nope.h5"));  // relative to the scenario's folder
  try {
    (void)load_scenario_calibration(s, std::nullopt, {});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->line, position_of(text, "\"nope.h5\"").first);
  }
  // The command line's choice overrides the scenario's, so the missing file is never opened.
  const LoadedCalibration c =
      load_scenario_calibration(s, CalibrationChoice{CalibrationChoice::Kind::Study, "", "--law"}, {});
  EXPECT_TRUE(c.laws.round_law);
}

// ------------------------------------------------------------- body

TEST(Body, RyuguFromMassAndRadius) {
  BodyInput in;
  in.name = "Ryugu";
  in.mass_kg = 4.50e11;
  in.radius_m = 448.0;
  in.bulk_density_kg_m3 = 1190.0;
  const Body b = derive_body(in);
  EXPECT_NEAR(b.gravity_m_s2, 1.496e-4, 0.001e-4);     // about 1.5e-4 (SCENARIOS.md)
  EXPECT_NEAR(b.escape_speed_m_s, 0.366, 0.001);       // about 0.37
  EXPECT_NEAR(b.bulk_density_kg_m3, 1195.0, 1.0);
  EXPECT_NEAR(b.sphere_pressure_pa(0.0), 40.0, 0.5);   // about 40 Pa at the centre
  EXPECT_NEAR(b.hop_speed_m_s(0.025), std::sqrt(2 * b.gravity_m_s2 * 0.025), 1e-15);
}

TEST(Body, BennuFromGmAndRadius) {
  BodyInput in;
  in.gm_m3_s2 = 5.2;
  in.radius_m = 250.0;
  const Body b = derive_body(in);
  EXPECT_NEAR(b.escape_speed_m_s, 0.204, 0.001);  // about 0.21 (SCENARIOS.md)
  EXPECT_NEAR(b.bulk_density_kg_m3, 1191.0, 1.0);
}

TEST(Body, GravityAndEscapeSpeedGivenDirectly) {
  BodyInput in;
  in.gravity_m_s2 = 8.7e-5;
  in.escape_speed_m_s = 0.17;
  const Body b = derive_body(in);
  EXPECT_DOUBLE_EQ(b.gravity_m_s2, 8.7e-5);
  EXPECT_DOUBLE_EQ(b.escape_speed_m_s, 0.17);
  EXPECT_NEAR(b.radius_m, 0.17 * 0.17 / (2 * 8.7e-5), 1e-9);  // R = v^2 / (2 g)
  EXPECT_EQ(b.derivation, BodyDerivation::GravityAndEscapeSpeed);
}

TEST(Body, DimorphosCentralPressureIsAFewPascals) {
  BodyInput in;
  in.mass_kg = 4.3e9;
  in.radius_m = 75.0;
  const double p = derive_body(in).sphere_pressure_pa(0.0);
  EXPECT_GT(p, 2.0);
  EXPECT_LT(p, 8.0);
}

TEST(Body, TwoWaysOfGivingTheMassIsAnError) {
  BodyInput in;
  in.mass_kg = 4.3e9;
  in.gm_m3_s2 = 0.3;
  in.radius_m = 75.0;
  EXPECT_THROW(derive_body(in), ConfigError);
}

TEST(Body, NoMassAtAllIsAnError) {
  BodyInput in;
  in.radius_m = 75.0;
  EXPECT_THROW(derive_body(in), ConfigError);
}

// ------------------------------------------------------------- distances and calibration

TEST(Distances, CommandLineRangeIncludesTheStop) {
  const auto r = parse_distance_list("1:20:1", "--distances-m");
  ASSERT_EQ(r.size(), 20u);
  EXPECT_DOUBLE_EQ(r.front(), 1.0);
  EXPECT_DOUBLE_EQ(r.back(), 20.0);
  EXPECT_EQ(parse_distance_list("0.1:0.3:0.1", "d").size(), 3u);  // round-off in 0.2 / 0.1 absorbed
}

TEST(Distances, CommandLineListAndErrors) {
  EXPECT_EQ(parse_distance_list("1, 2,5,10", "d"), (std::vector<double>{1, 2, 5, 10}));
  EXPECT_THROW(parse_distance_list("1:x:1", "d"), ConfigError);
  EXPECT_THROW(parse_distance_list("1:20", "d"), ConfigError);
  EXPECT_THROW(parse_distance_list("-1,2", "d"), ConfigError);
  EXPECT_THROW(parse_distance_list("", "d"), ConfigError);
  EXPECT_THROW(parse_distance_list("1:1e9:1e-3", "d"), ConfigError);
}

TEST(Distances, ScenarioLogRangeHasTheAskedPointsPerDecade) {
  const std::string text =
      replace(valid_scenario_text(), "values_m = [1.0, 2.0, 5.0, 10.0, 20.0]", "start_m = 1.0\nstop_m = 100.0\nper_decade = 5");
  const Scenario s = parse_scenario(io::TomlDocument::parse_string(text, "log.toml"));
  ASSERT_EQ(s.input.distances_m.size(), 11u);
  EXPECT_NEAR(s.input.distances_m[5], 10.0, 1e-12);
  EXPECT_NEAR(s.input.distances_m.back(), 100.0, 1e-12);
}

TEST(Calibration, DefaultFallsBackToTheRoundLawAndSaysSo) {
  const LoadedCalibration c =
      load_calibration({CalibrationChoice::Kind::Default, "", "scenario"}, {"/nonexistent/default_calibration.h5"});
  EXPECT_TRUE(c.fell_back_to_round_law);
  EXPECT_TRUE(c.laws.round_law);
  EXPECT_NE(c.note.find("/nonexistent/default_calibration.h5"), std::string::npos) << c.note;
  EXPECT_NE(c.note.find("round law"), std::string::npos) << c.note;
}

}  // namespace
}  // namespace regoseis::mission
