// The settled-packing cache and the state file: a packing read back is the
// packing stored, bit for bit, and the wave from it is the wave from the fresh one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "column/packing_cache.hpp"
#include "column/run_writer.hpp"
#include "common/errors.hpp"
#include "column/state_group.hpp"
#include "io/hdf5_file.hpp"
#include "small_column.hpp"

namespace regoseis::column {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("regoseis_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void expect_same_state(const dem::SimulationState& a, const dem::SimulationState& b) {
  std::vector<std::vector<double>> da;
  a.particles.for_each_array([&](const auto& v) { da.emplace_back(v.begin(), v.end()); });
  std::size_t k = 0;
  b.particles.for_each_array([&](const auto& v) {
    EXPECT_EQ(da[k], std::vector<double>(v.begin(), v.end())) << "particle array " << k;
    ++k;
  });
  EXPECT_EQ(a.neighbors.partner, b.neighbors.partner);
  EXPECT_EQ(a.history.pairs.sx, b.history.pairs.sx);
  EXPECT_EQ(a.forces.fz, b.forces.fz);
  EXPECT_EQ(a.top.z, b.top.z);
  EXPECT_EQ(a.top.v, b.top.v);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.step, b.step);
}

TEST(PackingCache, SecondRunDoesNotSettleAndGivesBitIdenticalObservables) {
  const fs::path dir = temp_dir("cache");
  const ColumnScene scene = testing::small_column(100.0, 0.5);
  const PackingCache cache(dir.string());
  EXPECT_FALSE(cache.load(scene).has_value()) << "empty cache";
  const SettledColumn& fresh = testing::settled_small_column(100.0);
  cache.store(scene, fresh);
  const auto loaded = cache.load(scene);
  ASSERT_TRUE(loaded.has_value()) << "stored under " << cache.path_for(packing_key(scene));
  expect_same_state(fresh.state, loaded->state);

  const Observables a = compute_observables(run_wave(scene, fresh));
  const Observables b = compute_observables(run_wave(scene, *loaded));
  EXPECT_EQ(a.arrival_time_s, b.arrival_time_s);
  EXPECT_EQ(a.wave_speed_m_s, b.wave_speed_m_s);
  EXPECT_EQ(a.pressure_rise_pa, b.pressure_rise_pa);
  EXPECT_EQ(a.dissipated_fraction, b.dissipated_fraction);
  ASSERT_EQ(a.slice_arrival_time_s.size(), b.slice_arrival_time_s.size());
  EXPECT_EQ(0, std::memcmp(a.slice_arrival_time_s.data(), b.slice_arrival_time_s.data(),
                           a.slice_arrival_time_s.size() * sizeof(double)))
      << "bit for bit, NaN slots included";

  // The kick itself does not enter the key: another kick speed with the same
  // reference kick of the at-rest check finds the same packing; another
  // pressure, or another reference kick (the check then asks for another
  // residual energy), does not.
  ColumnScene other_kick = scene, other_pressure = scene, other_reference = scene;
  other_kick.protocol.steady_kick_speed_m_s = scene.protocol.kick_speed_m_s;
  other_kick.protocol.kick_speed_m_s = 0.01;
  other_reference.protocol.kick_speed_m_s = 0.01;
  EXPECT_NE(packing_key(other_reference), packing_key(scene));
  other_pressure.protocol.overburden_pa = 200.0;
  EXPECT_EQ(packing_key(other_kick), packing_key(scene));
  EXPECT_TRUE(cache.load(other_kick).has_value());
  EXPECT_NE(packing_key(other_pressure), packing_key(scene));
  EXPECT_FALSE(cache.load(other_pressure).has_value());
  fs::remove_all(dir);
}

TEST(StateFile, RestoredStateContinuesBitIdentically) {
  const fs::path dir = temp_dir("state");
  const SettledColumn& s = testing::settled_small_column(100.0);
  dem::Simulation original(s.settings, s.state);
  original.run(500);
  {
    io::H5Output out((dir / "state.h5").string(), io::Layout{"regoseis-test-state", 1}, true);
    io::H5Group root = out.root();
    io::H5Group st = root.group("state");
    write_state(st, original.state());
    io::H5Group se = root.group("settings");
    write_settings(se, original.settings());
    out.commit();
  }
  io::H5Input in((dir / "state.h5").string(), io::Layout{"regoseis-test-state", 1});
  dem::Simulation restored(read_settings(in.root().group("settings")), read_state(in.root().group("state")));
  expect_same_state(original.state(), restored.state());
  original.run(1000);
  restored.run(1000);
  expect_same_state(original.state(), restored.state());
  fs::remove_all(dir);
}

TEST(RunFile, ReadableByH5pyWithObservablesAndProvenance) {
  const fs::path dir = temp_dir("runfile");
  const ColumnScene scene = testing::small_column(100.0, 0.5);
  const SettledColumn& s = testing::settled_small_column(100.0);
  const WaveRecord rec = run_wave(scene, s);
  const Observables o = compute_observables(rec);
  const std::string path = (dir / "run.h5").string();
  write_run_file(path, scene, s, rec, o, RunProvenance{"0.1.0", "abc", "2026-12-13", 2, false, "k"}, false);
  EXPECT_THROW(write_run_file(path, scene, s, rec, o, RunProvenance{}, false), IoError) << "no silent overwrite";
  const std::string script = (dir / "check.py").string();
  std::ofstream(script) << "import h5py, sys\n"
                           "f = h5py.File(sys.argv[1], 'r')\n"
                           "assert f.attrs['layout'] == 'regoseis-run', f.attrs['layout']\n"
                           "o = f['observables'].attrs\n"
                           "print(o['wave_speed_m_s'], f['provenance'].attrs['threads'], "
                           "f['series/slice_kinetic_energy_j'].shape[0], len(f['series/time_s']))\n";
  const std::string out = (dir / "out.txt").string();
  ASSERT_EQ(std::system(("/usr/bin/python3 " + script + " " + path + " > " + out).c_str()), 0);
  std::ifstream in(out);
  double speed = 0;
  int threads = 0, rows = 0, samples = 0;
  in >> speed >> threads >> rows >> samples;
  EXPECT_DOUBLE_EQ(speed, o.wave_speed_m_s);
  EXPECT_EQ(threads, 2);
  EXPECT_EQ(rows, samples);
  EXPECT_EQ(static_cast<std::size_t>(samples), rec.time_s.size());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regoseis::column
