// The accuracy study's input: study files are checked before anything runs
// (file:line:column, the key, what was expected), and each knob changes only
// its own part of a scene, in the way its name says.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "column/scene.hpp"
#include "common/errors.hpp"
#include "io/toml_reader.hpp"
#include "../support/command.hpp"
#include "study/accuracy_study.hpp"

namespace regoseis::study {
namespace {

const std::string kData = std::string(REGOSEIS_SOURCE_DIR) + "/tests/study/data/";

// The tiny study with one line replaced (or appended when `from` is empty).
ConfigError error_of(const std::string& from, const std::string& to) {
  std::string text = test::read_file(kData + "tiny_study.toml");
  if (from.empty()) {
    text += to;
  } else {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  try {
    (void)parse_accuracy_study(io::TomlDocument::parse_string(text, kData + "mutated_study.toml"));
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << to;
  return ConfigError("", "", "");
}

TEST(AccuracyStudyFile, ShippedStudiesParse) {
  for (const char* f : {"accuracy.toml", "accuracy_small.toml"}) {
    const AccuracyStudy s = read_accuracy_study(std::string(REGOSEIS_SOURCE_DIR) + "/scenarios/study/" + f);
    EXPECT_EQ(s.scenes.size(), 2u) << f;
    EXPECT_EQ(s.knobs.size(), 5u) << f;
    EXPECT_EQ(s.pressures_pa.size(), 2u);
    EXPECT_EQ(s.kicks_m_s, (std::vector<double>{0.01, 5.0}));
  }
}

TEST(AccuracyStudyFile, UnknownKnobGetsASuggestion) {
  const ConfigError e = error_of("[knobs.skin_m]", "[knobs.skin_mm]");
  EXPECT_NE(std::string(e.what()).find("skin_m"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("mutated_study.toml:"), std::string::npos) << e.what();
}

TEST(AccuracyStudyFile, ReferenceMustBeOneOfTheValues) {
  const ConfigError e = error_of("values = [0.005, 0.01, 0.04]", "values = [0.005, 0.01, 0.04]\nreference = 0.02");
  EXPECT_EQ(e.key(), "knobs.time_step_fraction.reference");
  EXPECT_NE(e.expected().find("listed values"), std::string::npos);
}

TEST(AccuracyStudyFile, SettingThatMakesABadSceneNamesTheKnobAndTheSceneKey) {
  // 5 mm of skin makes the tiny crystal's cell narrower than three neighbour cells.
  const ConfigError e = error_of("values = [0.001, 0.003]", "values = [0.001, 0.005]");
  EXPECT_EQ(e.key(), "knobs.skin_m.values");
  EXPECT_NE(e.found().find("packing.sites_y"), std::string::npos) << e.found();
  EXPECT_NE(std::string(e.what()).find("mutated_study.toml:"), std::string::npos) << e.what();
}

TEST(AccuracyStudyFile, OutOfRangeAndRepeatedSettingsAreRejected) {
  EXPECT_EQ(error_of("values = [0.005, 0.01, 0.04]", "values = [0.005, 0.0, 0.04]").key(),
            "knobs.time_step_fraction.values");
  EXPECT_EQ(error_of("values = [0.005, 0.01, 0.04]", "values = [0.01, 0.01]").key(),
            "knobs.time_step_fraction.values");
  EXPECT_EQ(error_of("values = [5]", "values = [4.5]").key(), "knobs.cells_across.values");  // whole sites only
  EXPECT_EQ(error_of("pressures_pa = [100.0]", "pressures_pa = [-1.0]").key(), "study.pressures_pa");
  EXPECT_EQ(error_of("scenes = [\"tiny_hcp.toml\"]", "scenes = [\"no_such_scene.toml\"]").key(), "study.scenes");
}

TEST(AccuracyKnobs, EachKnobSetsOnlyItsOwnField) {
  const column::ColumnScene hcp = column::study_hcp_scene(100, 0.5);
  EXPECT_EQ(with_knob(hcp, Knob::time_step_fraction, 0.01).numerics.time_step_fraction, 0.01);
  EXPECT_EQ(with_knob(hcp, Knob::skin, 0.001).numerics.skin_m, 0.001);
  EXPECT_EQ(with_knob(hcp, Knob::sample_interval, 1e-5).protocol.sample_interval_s, 1e-5);
  const column::ColumnScene tight = with_knob(hcp, Knob::settle_tolerance, 0.1);
  EXPECT_DOUBLE_EQ(tight.protocol.steady_kinetic_fraction, 0.1 * hcp.protocol.steady_kinetic_fraction);
  EXPECT_DOUBLE_EQ(tight.protocol.steady_piston_speed_m_s, 0.1 * hcp.protocol.steady_piston_speed_m_s);
  EXPECT_DOUBLE_EQ(tight.protocol.steady_wall_force_tolerance, 0.1 * hcp.protocol.steady_wall_force_tolerance);
  EXPECT_DOUBLE_EQ(tight.protocol.steady_unbalanced_force_ratio, 0.1 * hcp.protocol.steady_unbalanced_force_ratio);
  EXPECT_EQ(tight.packing.sites_x, hcp.packing.sites_x);
  EXPECT_EQ(default_value(hcp, Knob::settle_tolerance), 1.0);
}

TEST(AccuracyKnobs, CellsAcrossKeepsTheCellSquareAndTheHeight) {
  // Crystal: 12 sites along x and the even row count nearest a square cell
  // (rows are d sqrt(3)/2 apart: 12 / (sqrt(3)/2) / 2 = 6.9 -> 14 rows).
  const column::ColumnScene hcp = column::study_hcp_scene(100, 0.5);
  EXPECT_EQ(default_value(hcp, Knob::cells_across), 9.0);
  const column::ColumnScene wide = with_knob(hcp, Knob::cells_across, 12);
  EXPECT_EQ(wide.packing.sites_x, 12);
  EXPECT_EQ(wide.packing.sites_y, 14);
  EXPECT_EQ(wide.packing.layers, hcp.packing.layers);
  // Random packing: the cell side grows as sqrt(grains) at a fixed height, so
  // the grain count goes as the square of the grains across.
  const column::ColumnScene rcp = column::study_rcp_scene(100, 0.5);
  const double n0 = default_value(rcp, Knob::cells_across);
  EXPECT_NEAR(n0, column::cell_width_m(rcp) / 0.025, 1e-12);
  const column::ColumnScene narrow = with_knob(rcp, Knob::cells_across, 6);
  EXPECT_NEAR(static_cast<double>(narrow.packing.grains), rcp.packing.grains * (6 / n0) * (6 / n0), 0.5);
  EXPECT_NEAR(column::cell_width_m(narrow) / 0.025, 6.0, 0.01);
  EXPECT_EQ(narrow.packing.target_height_m, rcp.packing.target_height_m);
}

}  // namespace
}  // namespace regoseis::study
