// Hostile values that are valid TOML (NaN, infinity, 1e308, subnormals, huge
// integers, a zero-width cell, a kick faster than sound, a zero time step) are
// rejected by the scene, sweep and scenario parsers before anything runs, with
// file:line:column, the key, what was expected and what was found. Parser-only
// and quick: not labelled long, so the sanitizer build runs them too.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "calibrate/sweep.hpp"
#include "column/lammps_data.hpp"
#include "column/scene_reader.hpp"
#include "common/errors.hpp"
#include "io/toml_reader.hpp"
#include "mission/scenario.hpp"

namespace regoseis {
namespace {

const std::string kSource = REGOSEIS_SOURCE_DIR;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// `text` with `from` replaced by `to` (which must occur).
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  return text.replace(at, from.size(), to);
}

/// The scenario's `values_m = [...]` line, whatever distances it lists.
std::string distances_line(const std::string& text) {
  const auto at = text.find("\nvalues_m = [");
  EXPECT_NE(at, std::string::npos);
  if (at == std::string::npos) return "values_m = [";
  return text.substr(at + 1, text.find(']', at) - at);
}

/// The 1-based line on which `needle` first occurs in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

template <class Parse>
ConfigError error_from(Parse&& parse) {
  try {
    parse();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return ConfigError("", "", "");
}

// Documents are named as if they lay beside the shipped files, so that a sweep
// finds its scenes by their relative paths.
const std::string kScenePath = kSource + "/scenarios/column/adversarial.toml";
const std::string kSweepPath = kSource + "/scenarios/calibration/adversarial.toml";
const std::string kScenarioPath = kSource + "/scenarios/mission/adversarial.toml";

ConfigError scene_error(const std::string& text) {
  return error_from([&] { column::parse_scene(io::TomlDocument::parse_string(text, kScenePath)); });
}
ConfigError sweep_error(const std::string& text) {
  return error_from([&] { calibrate::parse_sweep(io::TomlDocument::parse_string(text, kSweepPath)); });
}
ConfigError scenario_error(const std::string& text) {
  return error_from([&] { mission::parse_scenario(io::TomlDocument::parse_string(text, kScenarioPath)); });
}

std::string hcp() { return text_of(kSource + "/scenarios/column/hcp.toml"); }
std::string rcp() { return text_of(kSource + "/scenarios/column/rcp.toml"); }
std::string quick_sweep() { return text_of(kSource + "/scenarios/calibration/quick.toml"); }
std::string ryugu() { return text_of(kSource + "/scenarios/mission/ryugu_sci.toml"); }

/// The error names `key`, points at `line` of `path` (a column > 0), and its
/// message holds the expected and found parts given.
void expect_located(const ConfigError& e, const std::string& key, const std::string& path, int line,
                    const std::string& expected_part, const std::string& found_part) {
  EXPECT_EQ(e.key(), key) << e.what();
  ASSERT_TRUE(e.where().has_value()) << e.what();
  EXPECT_EQ(e.where()->file, path);
  EXPECT_EQ(e.where()->line, line) << e.what();
  EXPECT_GT(e.where()->column, 0);
  EXPECT_NE(e.expected().find(expected_part), std::string::npos) << e.what();
  EXPECT_NE(e.found().find(found_part), std::string::npos) << e.what();
  const std::string what = e.what();
  EXPECT_NE(what.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << what;
  EXPECT_NE(what.find(key), std::string::npos) << what;
}

// ---------------------------------------------------------------- the reader

TEST(TomlReader, SubnormalNumbersAreRejectedAtTheValue) {
  for (const char* v : {"4.9e-324", "1e-320", "-1e-310"}) {
    auto doc = io::TomlDocument::parse_string(std::string("[t]\nx = ") + v + "\n", "s.toml");
    io::TomlTable t = doc.root().table("t");
    const ConfigError e = error_from([&] { t.number("x", io::any_number("m")); });
    EXPECT_EQ(e.key(), "t.x");
    EXPECT_NE(e.found().find("subnormal"), std::string::npos) << e.what();
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->line, 2);
    EXPECT_EQ(e.where()->column, 5);
  }
}

TEST(TomlReader, NegativeZeroIsReadAsPlusZero) {
  auto doc = io::TomlDocument::parse_string("x = -0.0\ny = -0\n", "s.toml");
  io::TomlTable t = doc.root();
  const double x = t.number("x", io::non_negative("-")), y = t.number("y", io::non_negative("-"));
  EXPECT_EQ(x, 0.0);
  EXPECT_FALSE(std::signbit(x));
  EXPECT_FALSE(std::signbit(y));
}

TEST(TomlReader, IntegersBeyondSixtyFourBitsAreASyntaxErrorWithAPosition) {
  const ConfigError e = error_from([] { io::TomlDocument::parse_string("a = 1\nn = 99999999999999999999\n", "s.toml"); });
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, 2);
  EXPECT_EQ(e.expected(), "valid TOML");
}

// ---------------------------------------------------------------- scene files

TEST(SceneFile, ShippedScenesPassTheAdversarialChecks) {
  for (const char* f : {"hcp", "hcp_small", "rcp", "rcp_small"})
    EXPECT_NO_THROW(column::read_scene(kSource + "/scenarios/column/" + f + ".toml")) << f;
}

TEST(SceneFile, NanIsRejectedAtItsValue) {
  const std::string t = edit(hcp(), "overburden_pa = 100.0", "overburden_pa = nan");
  expect_located(scene_error(t), "protocol.overburden_pa", kScenePath, line_of(t, "overburden_pa = nan"),
                 "[1e-06, 1e+08] [Pa]", "NaN");
}

TEST(SceneFile, InfinityIsRejectedAtItsValue) {
  const std::string t = edit(hcp(), "youngs_modulus_pa = 7.8e10", "youngs_modulus_pa = inf");
  expect_located(scene_error(t), "material.youngs_modulus_pa", kScenePath, line_of(t, "youngs_modulus_pa = inf"),
                 "[Pa]", "inf");
}

TEST(SceneFile, ModulusOf1e308WhichWouldMakeTheTimeStepZeroIsRejected) {
  // t_c ~ (m*^2 / (R* E*^2 v))^(1/5): E*^2 overflows, t_c and the step become 0.
  const std::string t = edit(hcp(), "youngs_modulus_pa = 7.8e10", "youngs_modulus_pa = 1e308");
  expect_located(scene_error(t), "material.youngs_modulus_pa", kScenePath, line_of(t, "youngs_modulus_pa = 1e308"),
                 "[1000, 1e+13]", "1e+308");
}

TEST(SceneFile, DensityOf1e308IsRejected) {
  const std::string t = edit(rcp(), "density_kg_m3 = 3200.0", "density_kg_m3 = 1e308");
  expect_located(scene_error(t), "material.density_kg_m3", kScenePath, line_of(t, "density_kg_m3 = 1e308"),
                 "[1, 100000]", "1e+308");
}

TEST(SceneFile, SubnormalDiameterIsRejected) {
  const std::string t = edit(hcp(), "diameter_m = 0.025", "diameter_m = 4.9e-324");
  expect_located(scene_error(t), "packing.diameter_m", kScenePath, line_of(t, "diameter_m = 4.9e-324"),
                 "not subnormal", "subnormal");
}

TEST(SceneFile, SubnormalWhereZeroIsAllowedIsRejectedToo) {
  const std::string t = edit(hcp(), "tangential_damping_ratio = 0.0", "tangential_damping_ratio = 1e-320");
  expect_located(scene_error(t), "contact.tangential_damping_ratio", kScenePath,
                 line_of(t, "tangential_damping_ratio = 1e-320"), "not subnormal", "subnormal");
}

TEST(SceneFile, HugeIntegerIsRejectedAtItsValue) {
  const std::string t = edit(hcp(), "sites_x = 9", "sites_x = 9223372036854775807");
  expect_located(scene_error(t), "packing.sites_x", kScenePath, line_of(t, "sites_x = 9223372036854775807"),
                 "an integer in [1, 10000]", "9223372036854775807");
}

TEST(SceneFile, ZeroWidthPeriodicCellIsRejected) {
  // A random packing's square cell holds the grains' volume over the target
  // height: 3120 grains of 2.5 cm spread over 1000 m (the tallest column
  // allowed) leave a cell of 6.5 mm, narrower than three neighbour cells.
  const std::string t = edit(rcp(), "target_height_m = 0.82", "target_height_m = 1000.0");
  expect_located(scene_error(t), "packing.grains", kScenePath, line_of(t, "grains = 3120"), "periodic cell",
                 "grains give a cell of");
}

TEST(SceneFile, CrystalCellNarrowerThanThreeNeighbourCellsIsRejected) {
  // Two sites of 2.5 cm make a 5 cm cell; the neighbour list needs 3 x (d + skin) = 8.25 cm.
  const std::string t = edit(hcp(), "sites_x = 9", "sites_x = 2");
  expect_located(scene_error(t), "packing.sites_x", kScenePath, line_of(t, "sites_x = 2"),
                 "periodic cell at least 3 x (diameter + skin) = 0.0825 m wide", "2");
}

TEST(SceneFile, MoreGrainsThanAColumnHoldsIsRejected) {
  // 10000 x 10000 x 100000 sites are each within range, and 1e13 grains together:
  // the product overflows int and memory.
  std::string t = edit(hcp(), "sites_x = 9", "sites_x = 10000");
  t = edit(t, "sites_y = 10", "sites_y = 10000");
  t = edit(t, "layers = 40", "layers = 100000");
  expect_located(scene_error(t), "packing.layers", kScenePath, line_of(t, "layers = 100000"), "at most 1e7 grains",
                 "1e+13");
}

TEST(SceneFile, KickFasterThanTheGrainsSoundSpeedIsRejected) {
  // Basalt: sqrt(E / rho) = sqrt(7.8e10 / 3200) = 4937 m/s; Hertz contacts hold well below it.
  const std::string t = edit(hcp(), "kick_speed_m_s = 0.5", "kick_speed_m_s = 5000.0");
  // The message states the limit itself, then where it comes from.
  expect_located(scene_error(t), "protocol.kick_speed_m_s", kScenePath, line_of(t, "kick_speed_m_s = 5000.0"),
                 "a kick speed below 493.7 m/s (a tenth of the grains' bar sound speed sqrt(E/rho) = 4937.1 m/s",
                 "5000");
}

TEST(SceneFile, ZeroTimeStepIsRejected) {
  const std::string t = edit(hcp(), "[numerics]", "[numerics]\ntime_step_s = 0.0");
  expect_located(scene_error(t), "numerics.time_step_s", kScenePath, line_of(t, "time_step_s = 0.0"),
                 "a number in (0, 1] [s]", "0");
}

TEST(SceneFile, TimeStepSoSmallTheRecordNeverEndsIsRejected) {
  // 1e-300 s is > 0, but the 0.015 s record would take 1.5e298 steps.
  const std::string t = edit(hcp(), "[numerics]", "[numerics]\ntime_step_s = 1e-300");
  expect_located(scene_error(t), "numerics.time_step_s", kScenePath, line_of(t, "time_step_s = 1e-300"),
                 "at most 1e9 steps in the record", "1e-300");
}

TEST(SceneFile, TimeStepAboveTheStableLimitIsRejected) {
  const std::string t = edit(hcp(), "[numerics]", "[numerics]\ntime_step_s = 1e-3");
  expect_located(scene_error(t), "numerics.time_step_s", kScenePath, line_of(t, "time_step_s = 1e-3"),
                 "a tenth of the collision time", "0.001");
}

TEST(SceneFile, TimeStepFractionThatMakesTheStepZeroIsRejected) {
  const std::string t = edit(hcp(), "time_step_fraction = 0.02", "time_step_fraction = 1e-300");
  expect_located(scene_error(t), "numerics.time_step_fraction", kScenePath, line_of(t, "time_step_fraction = 1e-300"),
                 "[1e-06, 0.1]", "1e-300");
}

TEST(SceneFile, PistonOf1e308KilogramsIsRejected) {
  const std::string t = edit(hcp(), "[protocol]", "[protocol]\npiston_mass_kg = 1e308");
  expect_located(scene_error(t), "protocol.piston_mass_kg", kScenePath, line_of(t, "piston_mass_kg = 1e308"),
                 "1000 x the column's mass", "1e+308");
}

TEST(SceneFile, SnapshotIntervalOf1e308IsRejected) {
  const std::string t = edit(hcp(), "[probes]", "[probes]\nsnapshot_interval_s = 1e308");
  expect_located(scene_error(t), "probes.snapshot_interval_s", kScenePath, line_of(t, "snapshot_interval_s = 1e308"),
                 "(0, 1000] [s]", "1e+308");
}

// ---------------------------------------------------------------- sweep files

TEST(SweepFile, ShippedSweepsPassTheAdversarialChecks) {
  for (const char* f :
       {"quick", "study", "scatter_fresh", "scatter_path", "scatter_fresh_study", "scatter_path_study"})
    EXPECT_NO_THROW(calibrate::read_sweep(kSource + "/scenarios/calibration/" + f + ".toml")) << f;
}

// The pressure path is judged against fresh settling on the study's random
// column as the scene ships it: the two sweeps differ in `settle` only, and
// neither shortens the scene's relaxations or rest attempts (a path step that
// relaxed for less than a fresh settle would look cheaper for that reason).
TEST(SweepFile, StudyColumnScatterSweepsDifferOnlyInHowThePackingReachesItsPressure) {
  const std::string dir = kSource + "/scenarios/calibration/";
  const calibrate::Sweep fresh = calibrate::read_sweep(dir + "scatter_fresh_study.toml");
  const calibrate::Sweep path = calibrate::read_sweep(dir + "scatter_path_study.toml");
  const column::ColumnScene shipped = column::read_scene(kSource + "/scenarios/column/rcp.toml");
  EXPECT_EQ(fresh.settle, calibrate::SettleMode::fresh);
  EXPECT_EQ(path.settle, calibrate::SettleMode::pressure_path);
  for (const calibrate::Sweep* s : {&fresh, &path}) {
    ASSERT_EQ(s->scenes.size(), 1u);
    EXPECT_EQ(s->seeds, (std::vector<std::uint64_t>{1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(s->pressures_pa, (std::vector<double>{100.0, 10000.0}));
    const column::ProtocolSpec& p = s->scenes[0].protocol;
    EXPECT_EQ(p.relax_max_s, shipped.protocol.relax_max_s);
    EXPECT_EQ(p.relax_max_rearrangement_times, shipped.protocol.relax_max_rearrangement_times);
    EXPECT_EQ(p.rest_attempts, shipped.protocol.rest_attempts);
    EXPECT_EQ(p.wait_s, shipped.protocol.wait_s);
    EXPECT_EQ(s->scenes[0].packing.grains, shipped.packing.grains);
  }
}

// The sweeps' [protocol] lengths reach every scene: the shipped sweeps relax
// each pressure for their own limit, not the random scene's rearrangement times.
TEST(SweepFile, ProtocolLengthsOverrideEveryScene) {
  for (const char* f : {"quick", "study"}) {
    const calibrate::Sweep s = calibrate::read_sweep(kSource + "/scenarios/calibration/" + f + ".toml");
    for (std::size_t k = 0; k < s.scenes.size(); ++k) {
      EXPECT_EQ(s.scenes[k].protocol.relax_max_rearrangement_times, 0.0) << f << ' ' << s.packings[k];
      EXPECT_LT(s.scenes[k].protocol.relax_max_s, 1.0) << f << ' ' << s.packings[k];
    }
  }
  const std::string t = edit(quick_sweep(), "relax_max_rearrangement_times = 0.0", "relax_max_rearrangement_times = -1.0");
  expect_located(sweep_error(t), "protocol.relax_max_rearrangement_times", kSweepPath,
                 line_of(t, "relax_max_rearrangement_times = -1.0"), "[0, 1000]", "-1");
}

TEST(SweepFile, NanPressureIsRejectedAtItsValue) {
  const std::string t = edit(quick_sweep(), "pressures_pa = [1.0,", "pressures_pa = [nan,");
  const ConfigError e = sweep_error(t);
  expect_located(e, "sweep.pressures_pa", kSweepPath, line_of(t, "pressures_pa = [nan"), "[Pa]", "NaN");
}

TEST(SweepFile, PressureOf1e308IsRejectedAtTheSweepsKey) {
  const std::string t = edit(quick_sweep(), "10000.0]", "1e308]");
  expect_located(sweep_error(t), "sweep.pressures_pa", kSweepPath, line_of(t, "pressures_pa ="),
                 "[1e-06, 1e+08] [Pa]", "1e+308");
}

TEST(SweepFile, KickFasterThanTheGrainsSoundSpeedIsRejectedAtTheSweepsKey) {
  const std::string t = edit(quick_sweep(), "kick_speeds_m_s = [0.1, 0.5, 5.0]", "kick_speeds_m_s = [0.1, 5000.0]");
  expect_located(sweep_error(t), "sweep.kick_speeds_m_s", kSweepPath, line_of(t, "kick_speeds_m_s"), "sound speed",
                 "5000");
}

TEST(SweepFile, SceneThatIsADeviceIsRejectedInsteadOfRead) {
  // /dev/stdin exists: reading it would block for ever. Like every input that
  // is not a regular file, an IoError (exit 3) naming where it was named.
  const std::string t = edit(quick_sweep(), "hcp = \"../column/hcp_small.toml\"", "hcp = \"/dev/stdin\"");
  try {
    calibrate::parse_sweep(io::TomlDocument::parse_string(t, kSweepPath));
    ADD_FAILURE() << "accepted";
  } catch (const IoError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.path(), "/dev/stdin");
    EXPECT_NE(m.find("is not a regular file"), std::string::npos) << m;
    EXPECT_NE(m.find("'sweep.scenes.hcp' at " + kSweepPath + ":" + std::to_string(line_of(t, "scenes ="))),
              std::string::npos)
        << m;
  }
}

TEST(SweepFile, RepeatedKickSpeedIsRejected) {
  const std::string t = edit(quick_sweep(), "kick_speeds_m_s = [0.1, 0.5, 5.0]", "kick_speeds_m_s = [0.1, 0.5, 0.1]");
  expect_located(sweep_error(t), "sweep.kick_speeds_m_s", kSweepPath, line_of(t, "kick_speeds_m_s"),
                 "distinct kick speeds", "0.1");
}

TEST(SweepFile, MoreCasesThanCanBePlannedAreRejectedBeforePlanning) {
  // 2 packings x 1000 pressures x 200 kicks: a few lines asking for 400000 runs.
  std::string kicks = "kick_speeds_m_s = [";
  for (int k = 1; k <= 200; ++k) kicks += (k > 1 ? ", " : "") + std::to_string(k * 0.001);
  kicks += "]";
  std::string t = edit(quick_sweep(), "pressures_pa = [1.0, 10.0, 100.0, 1000.0, 10000.0]",
                       "pressure_range_pa = { min = 1.0, max = 10000.0, count = 1000 }");
  t = edit(t, "kick_speeds_m_s = [0.1, 0.5, 5.0]", kicks);
  expect_located(sweep_error(t), "sweep.kick_speeds_m_s", kSweepPath, line_of(t, "kick_speeds_m_s"),
                 "at most 100000 cases", "400000");
}

TEST(SweepFile, ASweepNearTheCaseCapIsCheckedWithoutValidatingEveryCase) {
  // 98000 cases: each was validated one by one, about 49 times the work of the
  // same sweep with one kick (some 45 s under the sanitizers: a hang to the
  // fuzzer, which found it; the input is in tools/fuzz/regressions/sweep/).
  // Now the cases on the axes are: 2 x (1000 + 49) against 2 x 1000. Timed
  // against that one-kick sweep, so that a slow machine slows both.
  const std::string t = text_of(kSource + "/tools/fuzz/regressions/sweep/sweep_of_98000_cases_validated_one_by_one.toml");
  const std::string one_kick = std::regex_replace(t, std::regex("kick_speeds_m_s = \\[[^\\]]*\\]"), "kick_speeds_m_s = [0.5]");
  const auto seconds_to_parse = [](const std::string& text) {
    double best = 1e30;
    for (int k = 0; k < 3; ++k) {
      const auto start = std::chrono::steady_clock::now();
      const calibrate::Sweep s = calibrate::parse_sweep(io::TomlDocument::parse_string(text, kSweepPath));
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return best;
  };
  const double all = seconds_to_parse(t), few = seconds_to_parse(one_kick);
  EXPECT_LT(all, 10 * few) << all << " s against " << few << " s with one kick of the 49: every case validated?";
}

TEST(SweepFile, PressureRangeFromBelowTheOverburdenRangeIsRejectedAtItsMinimum) {
  // 1e8 / 1e-301 overflowed (and gave inf pressures before the logarithms);
  // 1e-301 Pa is no overburden a column can stand under.
  const std::string t = edit(quick_sweep(), "pressures_pa = [1.0, 10.0, 100.0, 1000.0, 10000.0]",
                             "pressure_range_pa = { min = 1e-301, max = 1e8, count = 5 }");
  expect_located(sweep_error(t), "sweep.pressure_range_pa.min", kSweepPath, line_of(t, "pressure_range_pa ="),
                 "[1e-06, 1e+08] [Pa]", "1e-301");
}

TEST(SweepFile, PressureRangeOverTheWholeOverburdenRangeGivesFinitePressures) {
  const std::string t = edit(quick_sweep(), "pressures_pa = [1.0, 10.0, 100.0, 1000.0, 10000.0]",
                             "pressure_range_pa = { min = 1e-6, max = 1e8, count = 5 }");
  const calibrate::Sweep s = calibrate::parse_sweep(io::TomlDocument::parse_string(t, kSweepPath));
  ASSERT_EQ(s.pressures_pa.size(), 5u);
  for (double p : s.pressures_pa) EXPECT_TRUE(std::isfinite(p) && p > 0) << p;
  EXPECT_DOUBLE_EQ(s.pressures_pa.back(), 1e8);
}

// ---------------------------------------------------------------- LAMMPS data files

TEST(LammpsDataFile, MoreAtomsThanTheFileHasRoomForAreRefusedBeforeMemoryIsSized) {
  // "3200001 atoms" in 213 bytes sized 360 MB of rows before a line was read
  // (30 s under the sanitizers: a hang to the fuzzer, which found it).
  const std::string t = text_of(kSource + "/tools/fuzz/regressions/lammps/lammps_3200001_atoms_in_213_bytes.data");
  try {
    column::parse_lammps_data(t, "data.lammps");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.expected().find("no more atoms than the file has room for"), std::string::npos) << e.what();
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->line, 4) << e.what();
  }
}

// ---------------------------------------------------------------- scenario files

TEST(ScenarioFile, NanEventSpeedIsRejectedAtItsValue) {
  const std::string t = edit(ryugu(), "speed_m_s = 2000.0", "speed_m_s = nan");
  expect_located(scenario_error(t), "event.speed_m_s", kScenarioPath, line_of(t, "speed_m_s = nan"), "[m/s]", "NaN");
}

TEST(ScenarioFile, LogRangeOverSixHundredDecadesIsRejectedBeforeItIsBuilt) {
  // stop / start = 1e600 overflowed to inf; its row count was cast from inf
  // (undefined) and the loop ran until memory gave out. Distances lie in
  // [1e-3, 1e7] m now, ten decades at most.
  const std::string t = edit(ryugu(), distances_line(ryugu()),
                             "start_m = 1e-300\nstop_m = 1e300\nper_decade = 1000");
  expect_located(scenario_error(t), "distances.start_m", kScenarioPath, line_of(t, "start_m = 1e-300"),
                 "[0.001, 1e+07] [m]", "1e-300");
}

TEST(ScenarioFile, SubnormalStartOfADistanceRangeIsRejected) {
  const std::string t = edit(ryugu(), distances_line(ryugu()),
                             "start_m = 4.9e-324\nstop_m = 100.0\nper_decade = 10");
  expect_located(scenario_error(t), "distances.start_m", kScenarioPath, line_of(t, "start_m = 4.9e-324"),
                 "not subnormal", "subnormal");
}

TEST(ScenarioFile, BodyRadiusOf1e308WhoseVolumeOverflowsIsRejected) {
  // R^3 = inf: a density and a gravity of 0, so no pressure along the path.
  std::string t = edit(ryugu(), "radius_m = 448.0", "radius_m = 1e308");
  t = edit(t, "bulk_density_kg_m3 = 1190.0", "# no density");
  expect_located(scenario_error(t), "body.radius_m", kScenarioPath, line_of(t, "radius_m = 1e308"),
                 "[1, 1e+07] [m]", "1e+308");
}

}  // namespace
}  // namespace regoseis
