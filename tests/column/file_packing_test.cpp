// Scenes that start from a given packing (packing.kind = "file", a LAMMPS data
// file): they parse and validate at the edge with file:line errors, a packing
// written here reads back bit for bit, and its wave is the wave of the column it
// was written from.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "column/lammps_data.hpp"
#include "column/observables.hpp"
#include "column/protocol.hpp"
#include "column/packing_cache.hpp"
#include "column/run_writer.hpp"
#include "column/scene_reader.hpp"
#include "common/errors.hpp"
#include "dem_core/packing.hpp"
#include "small_column.hpp"

namespace regoseis::column {
namespace {

namespace fs = std::filesystem;

/// A fresh folder per test, removed afterwards.
class FilePacking : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("regoseis_file_packing_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

  /// A loaded crystal of 4 x 4 sites x 6 layers of 2.5 cm basalt, its bottom
  /// layer resting on z = 0, written as packing.data (box: the cell, z to the top).
  dem::HcpLattice write_lattice(const std::string& name = "packing.data") const {
    dem::HcpLattice h = dem::hcp_lattice(4, 4, 6, 0.025, 0.025, 0.0, 3200);
    write_lammps_data(path(name), h.grains, LammpsBox{0, h.lx, 0, h.ly, 0, h.top_z}, "test lattice", true);
    return h;
  }

  fs::path dir_;
};

/// A file-packing scene naming `file`, with `extra` lines in [packing] and
/// `protocol_extra` in [protocol].
std::string scene_text(const std::string& file, const std::string& extra = "", const std::string& protocol_extra = "",
                       double record_s = 0.004) {
  std::ostringstream s;
  s << "[packing]\nkind = \"file\"\nfile = \"" << file << "\"\n" << extra << "\n"
    << "[material]\ndensity_kg_m3 = 3200.0\nyoungs_modulus_pa = 7.8e10\npoisson_ratio = 0.25\n"
       "friction_coefficient = 0.5\n\n"
    << "[effects]\nfriction = true\ncohesion = false\nstress_probe = true\n\n"
    << "[contact]\ntangential = \"mindlin\"\nwave_restitution = 0.5\n\n"
    << "[protocol]\noverburden_pa = 100.0\nkick_speed_m_s = 0.5\nrecord_s = " << record_s << "\n"
    << protocol_extra << "\n";
  return s.str();
}

ConfigError error_reading(const std::string& scene_path) {
  try {
    read_scene(scene_path);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error reading " << scene_path;
  return ConfigError("", "", "");
}

/// The 1-based line of the first line of `text` containing `needle`.
int line_of(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return -1;
}

TEST_F(FilePacking, SceneReadsTheGrainsAndTakesTheWallsFromTheDataFileBox) {
  const dem::HcpLattice h = write_lattice();
  write("scene.toml", scene_text("packing.data"));
  const ColumnScene s = read_scene(path("scene.toml"));
  EXPECT_EQ(s.packing.kind, PackingKind::file);
  EXPECT_EQ(s.packing.file, "packing.data");
  ASSERT_TRUE(s.packing.data);
  EXPECT_EQ(s.packing.data->grains.size(), 96u);
  EXPECT_EQ(s.packing.bottom_wall_z_m, 0.0);
  EXPECT_EQ(s.packing.top_wall_z_m, h.top_z);
  EXPECT_DOUBLE_EQ(s.packing.smallest_diameter_m(), 0.025);
  // Nothing is settled: no gravity, no wait unless asked for.
  EXPECT_EQ(s.protocol.gravity_m_s2, 0.0);
  EXPECT_EQ(s.protocol.wait_s, 0.0);
  const InitialColumn c = build_initial_column(s);
  EXPECT_EQ(c.lx, h.lx);
  EXPECT_EQ(c.ly, h.ly);
  EXPECT_EQ(c.top_z, h.top_z);
}

TEST_F(FilePacking, WallHeightsGivenInTheSceneReplaceTheBox) {
  const dem::HcpLattice h = write_lattice();
  std::ostringstream top;
  top.precision(17);
  top << h.top_z + 0.002;
  write("scene.toml", scene_text("packing.data", "bottom_wall_z_m = -0.001\ntop_wall_z_m = " + top.str()));
  const ColumnScene s = read_scene(path("scene.toml"));
  EXPECT_EQ(s.packing.bottom_wall_z_m, -0.001);
  EXPECT_EQ(s.packing.top_wall_z_m, h.top_z + 0.002);
}

TEST_F(FilePacking, MissingFileIsNamedAtItsKeyInTheScene) {
  const std::string text = scene_text("no_such.data");
  write("scene.toml", text);
  const ConfigError e = error_reading(path("scene.toml"));
  EXPECT_EQ(e.key(), "packing.file");
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->file, path("scene.toml"));
  EXPECT_EQ(e.where()->line, line_of(text, "file ="));
  EXPECT_NE(std::string(e.what()).find("no_such.data"), std::string::npos) << e.what();
}

TEST_F(FilePacking, PathThatIsNoFileIsRejected) {
  write_lattice();
  // An empty path is bad input at its key.
  write("scene.toml", scene_text(""));
  const ConfigError e = error_reading(path("scene.toml"));
  EXPECT_EQ(e.key(), "packing.file");
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, 3);
  // A folder is a file that cannot be read, as every input that is no regular
  // file (io/file_kind.hpp): an IoError (exit 3) saying where it was named.
  fs::create_directories(dir_ / "folder");
  write("scene.toml", scene_text("folder"));
  try {
    read_scene(path("scene.toml"));
    ADD_FAILURE() << "accepted";
  } catch (const IoError& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("is a directory"), std::string::npos) << m;
    EXPECT_NE(m.find("named by 'packing.file' at " + path("scene.toml") + ":3:"), std::string::npos) << m;
  }
}

TEST_F(FilePacking, PathIsRelativeToTheSceneFileNotTheWorkingFolder) {
  write_lattice();
  fs::create_directories(dir_ / "scenes");
  write("scenes/scene.toml", scene_text("../packing.data"));
  EXPECT_EQ(read_scene(path("scenes/scene.toml")).packing.data->grains.size(), 96u);
}

TEST_F(FilePacking, WallsThatCutGrainsAreRejectedAtTheirKey) {
  const dem::HcpLattice h = write_lattice();
  // The top layer's grains reach h.top_z; a wall 2 mm lower cuts them by 16% of a radius.
  const std::string top = scene_text("packing.data", "top_wall_z_m = " + format_value(h.top_z - 0.002));
  write("top.toml", top);
  const ConfigError t = error_reading(path("top.toml"));
  EXPECT_EQ(t.key(), "packing.top_wall_z_m");
  ASSERT_TRUE(t.where().has_value());
  EXPECT_EQ(t.where()->file, path("top.toml"));
  EXPECT_EQ(t.where()->line, line_of(top, "top_wall_z_m"));
  EXPECT_NE(std::string(t.what()).find("cuts no grain"), std::string::npos) << t.what();

  const std::string bottom = scene_text("packing.data", "bottom_wall_z_m = 0.003");
  write("bottom.toml", bottom);
  const ConfigError b = error_reading(path("bottom.toml"));
  EXPECT_EQ(b.key(), "packing.bottom_wall_z_m");
  ASSERT_TRUE(b.where().has_value());
  EXPECT_EQ(b.where()->line, line_of(bottom, "bottom_wall_z_m"));

  // A loaded contact (overlap below 5% of a radius) is no cut.
  write("loaded.toml", scene_text("packing.data", "bottom_wall_z_m = 0.0002"));
  EXPECT_NO_THROW(read_scene(path("loaded.toml")));

  // Walls in the wrong order.
  write("order.toml", scene_text("packing.data", "bottom_wall_z_m = 0.1\ntop_wall_z_m = 0.05"));
  EXPECT_EQ(error_reading(path("order.toml")).key(), "packing.top_wall_z_m");
}

TEST_F(FilePacking, MalformedDataFileNamesItsOwnLine) {
  write_lattice();
  std::ifstream in(path("packing.data"));
  std::string text((std::istreambuf_iterator<char>(in)), {}), bad;
  const std::size_t at = text.find("\n5 1 ");  // atom 5's line
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at) + 1, '\n'));
  bad = text.substr(0, at) + "\n5 1 0.025 3200 x-not-a-number" + text.substr(text.find('\n', at + 1));
  write("bad.data", bad);
  write("scene.toml", scene_text("bad.data"));
  const ConfigError e = error_reading(path("scene.toml"));
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(fs::path(e.where()->file).filename(), "bad.data");
  EXPECT_EQ(e.where()->line, line);
}

TEST_F(FilePacking, SettlingKeysAreRefusedWithTheReason) {
  write_lattice();
  const std::string text = scene_text("packing.data", "", "settle_time_s = 0.25");
  write("scene.toml", text);
  const ConfigError e = error_reading(path("scene.toml"));
  EXPECT_EQ(e.key(), "protocol.settle_time_s");
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, line_of(text, "settle_time_s"));
  EXPECT_NE(std::string(e.what()).find("no settling keys"), std::string::npos) << e.what();
  // And generator keys have no place beside a file.
  write("sites.toml", scene_text("packing.data", "sites_x = 4"));
  EXPECT_EQ(error_reading(path("sites.toml")).key(), "packing.sites_x");
}

TEST_F(FilePacking, MisspelledKeyGetsASuggestion) {
  write_lattice();
  write("scene.toml", scene_text("packing.data", "top_wal_z_m = 0.2"));
  const ConfigError e = error_reading(path("scene.toml"));
  ASSERT_TRUE(e.where().has_value());
  EXPECT_NE(std::string(e.what()).find("did you mean 'top_wall_z_m'"), std::string::npos) << e.what();
}

TEST_F(FilePacking, FileDensityMustBeTheMaterialsDensity) {
  write_lattice();
  std::string text = scene_text("packing.data");
  text.replace(text.find("3200.0"), 6, "2500.0");
  write("scene.toml", text);
  const ConfigError e = error_reading(path("scene.toml"));
  EXPECT_EQ(e.key(), "material.density_kg_m3");
  ASSERT_TRUE(e.where().has_value());
  EXPECT_EQ(e.where()->line, line_of(text, "density_kg_m3"));
}

TEST_F(FilePacking, PackingKeyFollowsTheGrainsNotTheFileName) {
  write_lattice("a.data");
  write_lattice("b.data");
  write("a.toml", scene_text("a.data"));
  write("b.toml", scene_text("b.data"));
  const ColumnScene a = read_scene(path("a.toml")), b = read_scene(path("b.toml"));
  EXPECT_EQ(packing_key(a), packing_key(b));
  dem::HcpLattice h = dem::hcp_lattice(4, 4, 6, 0.025, 0.025, 0.0, 3200);
  h.grains.z[7] += 1e-9;  // one grain moved by a nanometre
  write_lammps_data(path("c.data"), h.grains, LammpsBox{0, h.lx, 0, h.ly, 0, h.top_z}, "moved", true);
  write("c.toml", scene_text("c.data"));
  EXPECT_NE(packing_key(read_scene(path("c.toml"))), packing_key(a));
}

/// The settled small column's grains in id order (a data file's order).
dem::ParticleStore in_id_order(const dem::ParticleStore& p) {
  dem::ParticleStore q = p;
  q.permute(p.index_of_ids());
  return q;
}

LammpsBox box_of(const SettledColumn& s) {
  return LammpsBox{0, s.settings.domain.lx, 0, s.settings.domain.ly, s.settings.domain.bottom_z, s.state.top.z};
}

TEST_F(FilePacking, SettledPackingWrittenAndReadBackAsASceneIsBitForBit) {
  const SettledColumn& settled = testing::settled_small_column(100);
  write_lammps_data(path("settled.data"), settled.state.particles, box_of(settled), "settled", true);
  write("scene.toml", scene_text("settled.data"));
  const ColumnScene s = read_scene(path("scene.toml"));
  EXPECT_EQ(s.packing.top_wall_z_m, settled.state.top.z);
  EXPECT_EQ(s.packing.bottom_wall_z_m, settled.settings.domain.bottom_z);
  // As the scene builds them (masses from [material]), grain by grain in id order.
  const dem::ParticleStore a = in_id_order(settled.state.particles);
  const dem::ParticleStore b = build_initial_column(s).grains;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("grain id " + std::to_string(a.id[i]));
    EXPECT_EQ(b.id[i], a.id[i]);
    for (auto [u, v] : {std::pair{&a.x, &b.x}, {&a.y, &b.y}, {&a.z, &b.z}, {&a.vx, &b.vx}, {&a.vy, &b.vy},
                        {&a.vz, &b.vz}, {&a.wx, &b.wx}, {&a.wy, &b.wy}, {&a.wz, &b.wz}, {&a.radius, &b.radius},
                        {&a.mass, &b.mass}, {&a.inv_inertia, &b.inv_inertia}})
      ASSERT_EQ((*v)[i], (*u)[i]);  // bit for bit: 17 significant digits read back exactly
    ASSERT_EQ(b.image_x[i], a.image_x[i]);
    ASSERT_EQ(b.image_y[i], a.image_y[i]);
  }
}

TEST_F(FilePacking, WaveFromTheFileIsTheWaveOfTheColumnItWasWrittenFrom) {
  const SettledColumn& settled = testing::settled_small_column(100);
  write_lammps_data(path("settled.data"), settled.state.particles, box_of(settled), "settled", true);
  write("scene.toml", scene_text("settled.data"));
  const ColumnScene from_file = read_scene(path("scene.toml"));
  const WaveRecord file_wave = run_wave(from_file, settle_column(from_file));

  // 1. The same grains handed over in memory, not as text: the file's 17
  // digits lose nothing, so the waves are identical, sample for sample.
  ColumnScene in_memory = from_file;
  in_memory.packing.data =
      std::make_shared<const LammpsData>(LammpsData{in_id_order(settled.state.particles), box_of(settled)});
  const WaveRecord memory_wave = run_wave(in_memory, settle_column(in_memory));
  ASSERT_EQ(file_wave.slice_energy_j.size(), memory_wave.slice_energy_j.size());
  EXPECT_EQ(file_wave.slice_energy_j, memory_wave.slice_energy_j);
  EXPECT_EQ(file_wave.container_stress_pa, memory_wave.container_stress_pa);

  // 2. The settled column itself, kicked where it stands: a data file holds the
  // grains, not the contacts' tangential springs nor the piston (a file scene
  // starts with unstretched springs between fixed walls), so the wave differs
  // a little. Measured: arrival times agree within 0.024% at every slice (a
  // settled crystal's springs carry little); 2% is the stated tolerance, the
  // peer comparison's.
  const WaveRecord column_wave = run_wave(testing::small_column(100, 0.5), settled);
  EXPECT_EQ(file_wave.time_step_s, column_wave.time_step_s);
  EXPECT_EQ(file_wave.kicked_grains, column_wave.kicked_grains);
  const Observables f = compute_observables(file_wave), c = compute_observables(column_wave);
  ASSERT_EQ(f.slice_arrival_time_s.size(), c.slice_arrival_time_s.size());
  double largest = 0;
  for (std::size_t k = 0; k < f.slice_arrival_time_s.size(); ++k) {
    const double a = f.slice_arrival_time_s[k], b = c.slice_arrival_time_s[k];
    if (!std::isfinite(b)) continue;  // the kicked slice peaks at the kick
    EXPECT_NEAR(a / b, 1.0, 0.02) << "slice " << k << ": file " << a << " s, column " << b << " s";
    largest = std::max(largest, std::fabs(a / b - 1));
  }
  RecordProperty("largest_arrival_difference", format_value(largest));
  std::printf("largest slice arrival-time difference, file scene vs settled column: %.3g\n", largest);
}

}  // namespace
}  // namespace regoseis::column
