// Scene files: the shipped ones parse to the study's values; bad ones fail
// before any run with file:line:column, the key, expected and found.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "column/scene_reader.hpp"
#include "common/errors.hpp"

namespace regoseis::column {
namespace {

namespace fs = std::filesystem;
const std::string kSource = REGOSEIS_SOURCE_DIR;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The shipped crystal scene with `from` replaced by `to` (must occur).
std::string edited(const std::string& from, const std::string& to) {
  std::string t = text_of(kSource + "/scenarios/column/hcp.toml");
  const auto at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return t.replace(at, from.size(), to);
}

ConfigError error_of(const std::string& text) {
  try {
    parse_scene(io::TomlDocument::parse_string(text, "bad.toml"));
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return ConfigError("", "", "");
}

TEST(SceneFile, ShippedScenesHoldTheStudysValues) {
  const ColumnScene h = read_scene(kSource + "/scenarios/column/hcp.toml");
  EXPECT_EQ(h.packing.kind, PackingKind::hcp);
  EXPECT_EQ(h.packing.sites_x * h.packing.sites_y * h.packing.layers, 3600);
  EXPECT_DOUBLE_EQ(h.packing.diameter_m, 0.025);
  const ColumnScene r = read_scene(kSource + "/scenarios/column/rcp.toml");
  EXPECT_EQ(r.packing.kind, PackingKind::rcp);
  EXPECT_EQ(r.packing.grains, 3120);
  EXPECT_DOUBLE_EQ(r.packing.diameter_min_m, 0.02);
  EXPECT_DOUBLE_EQ(r.packing.diameter_max_m, 0.03);
  for (const ColumnScene* s : {&h, &r}) {
    EXPECT_DOUBLE_EQ(s->material.density_kg_m3, 3200);
    EXPECT_DOUBLE_EQ(s->material.youngs_modulus_pa, 7.8e10);
    EXPECT_DOUBLE_EQ(s->material.poisson_ratio, 0.25);
    EXPECT_DOUBLE_EQ(s->material.friction_coefficient, 0.5);
    EXPECT_DOUBLE_EQ(s->contact.settle_restitution, 0.1);
    EXPECT_DOUBLE_EQ(s->contact.wave_restitution, 0.5);
    EXPECT_DOUBLE_EQ(s->probes.slice_thickness_m, 0.05);
    EXPECT_DOUBLE_EQ(s->protocol.kick_depth_radii, 1.5);
    EXPECT_DOUBLE_EQ(s->protocol.sample_interval_s, 5e-5);
    EXPECT_DOUBLE_EQ(s->protocol.record_s, 0.015);
    EXPECT_DOUBLE_EQ(s->protocol.wait_s, 0.5);
  }
}

TEST(SceneFile, UnknownKeyGetsSuggestionAndPosition) {
  const ConfigError e = error_of(edited("overburden_pa = 100.0", "overburden_pa = 100.0\noverburdn_pa = 5"));
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->file, "bad.toml");
  EXPECT_GT(e.where()->line, 1);
  EXPECT_GT(e.where()->column, 0);
  EXPECT_NE(std::string(e.what()).find("did you mean 'overburden_pa'"), std::string::npos) << e.what();
}

TEST(SceneFile, MissingKeyIsNamed) {
  const ConfigError e = error_of(edited("kick_speed_m_s = 0.5", ""));
  EXPECT_EQ(e.key(), "protocol.kick_speed_m_s");
  ASSERT_TRUE(e.where().has_value());
}

TEST(SceneFile, WrongTypeSaysWhatWasFound) {
  const ConfigError e = error_of(edited("overburden_pa = 100.0", "overburden_pa = \"100 Pa\""));
  EXPECT_EQ(e.key(), "protocol.overburden_pa");
  EXPECT_NE(e.found().find("string"), std::string::npos) << e.what();
  ASSERT_TRUE(e.where().has_value());
}

TEST(SceneFile, NegativeValueRejected) {
  const ConfigError e = error_of(edited("diameter_m = 0.025", "diameter_m = -0.025"));
  EXPECT_EQ(e.key(), "packing.diameter_m");
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, 15);  // where it is written in hcp.toml
}

TEST(SceneFile, OutOfPhysicalRangeRejected) {
  const ConfigError nu = error_of(edited("poisson_ratio = 0.25", "poisson_ratio = 0.7"));
  EXPECT_EQ(nu.key(), "material.poisson_ratio");
  const ConfigError e = error_of(edited("wave_restitution = 0.5 ", "wave_restitution = 1.5 "));
  EXPECT_EQ(e.key(), "contact.wave_restitution");
  const ConfigError kick = error_of(edited("kick_speed_m_s = 0.5", "kick_speed_m_s = 9000.0"));
  EXPECT_EQ(kick.key(), "protocol.kick_speed_m_s");
  EXPECT_NE(std::string(kick.what()).find("sound speed"), std::string::npos) << kick.what();
  ASSERT_TRUE(kick.where().has_value());
}

TEST(SceneFile, RestAttemptsMustBeAWholeNumberInRange) {
  // edited() works on hcp.toml, which leaves the key at its default (0).
  const ConfigError many = error_of(edited("wait_s = 0.5 ", "rest_attempts = 50\nwait_s = 0.5 "));
  EXPECT_EQ(many.key(), "protocol.rest_attempts");
  ASSERT_TRUE(many.where().has_value());
  const ConfigError frac = error_of(edited("wait_s = 0.5 ", "rest_attempts = 1.5\nwait_s = 0.5 "));
  EXPECT_EQ(frac.key(), "protocol.rest_attempts");
  EXPECT_EQ(read_scene(kSource + "/scenarios/column/rcp_small.toml").protocol.rest_attempts, 3)
      << "the small random column relaxes again when it creeps in the wait";
  EXPECT_EQ(read_scene(kSource + "/scenarios/column/hcp.toml").protocol.rest_attempts, 0);
}

TEST(SceneFile, RelaxationDragAndBalanceLimitsMustBeInRange) {
  const ConfigError drag = error_of(edited("wait_s = 0.5 ", "drag_rearrangement_fraction = -1.0\nwait_s = 0.5 "));
  EXPECT_EQ(drag.key(), "protocol.drag_rearrangement_fraction");
  ASSERT_TRUE(drag.where().has_value());
  const ConfigError longer =
      error_of(edited("wait_s = 0.5 ", "relax_max_rearrangement_times = -3.0\nwait_s = 0.5 "));
  EXPECT_EQ(longer.key(), "protocol.relax_max_rearrangement_times");
  ASSERT_TRUE(longer.where().has_value());
  const ConfigError ratio = error_of(edited("unbalanced_force_ratio = 1.0e-4", "unbalanced_force_ratio = 2.0"));
  EXPECT_EQ(ratio.key(), "protocol.steady.unbalanced_force_ratio");
  ASSERT_TRUE(ratio.where().has_value());
  // The crystal keeps the drag from its modes; the random columns cap it at
  // the rearrangement rate. Every shipped scene checks the balance of forces.
  EXPECT_EQ(read_scene(kSource + "/scenarios/column/hcp.toml").protocol.drag_rearrangement_fraction, 0.0);
  // The random columns' relaxation may last as many rearrangement times as a
  // collapse at 1 Pa needs; the crystal's stops at relax_max_s.
  EXPECT_EQ(read_scene(kSource + "/scenarios/column/hcp.toml").protocol.relax_max_rearrangement_times, 0.0);
  for (const char* name : {"rcp.toml", "rcp_small.toml"}) {
    const ProtocolSpec pr = read_scene(kSource + "/scenarios/column/" + name).protocol;
    EXPECT_GT(pr.drag_rearrangement_fraction, 0.0) << name;
    EXPECT_EQ(pr.relax_max_rearrangement_times, 14.0) << name;
  }
  for (const char* name : {"hcp.toml", "hcp_small.toml", "rcp.toml", "rcp_small.toml"})
    EXPECT_DOUBLE_EQ(read_scene(kSource + "/scenarios/column/" + name).protocol.steady_unbalanced_force_ratio, 1e-4)
        << name;
}

TEST(SceneFile, BadFileStopsTheCommandWithExitTwoAndNoOutput) {
  const fs::path dir = fs::temp_directory_path() / ("regoseis_scene_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path scene = dir / "bad.toml", out = dir / "run.h5";
  std::ofstream(scene) << edited("overburden_pa = 100.0", "overburden_pa = -1.0");
  const std::string cmd = std::string(REGOSEIS_BINARY) + " simulate " + scene.string() + " --out " + out.string() +
                          " --no-cache > " + (dir / "log").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_FALSE(fs::exists(out));
  const std::string log = text_of((dir / "log").string());
  EXPECT_NE(log.find("bad.toml:"), std::string::npos) << log;
  EXPECT_NE(log.find("protocol.overburden_pa"), std::string::npos) << log;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regoseis::column
