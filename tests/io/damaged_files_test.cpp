// Every HDF5 file regoseis reads back (calibrations, checkpoints, cached
// packings, stored cases; run files through the generic reader), damaged at
// random, is an IoError (exit status 3), never a crash and never a wrong
// number read as a right one. The files are sealed (io/file_seal.hpp) and the
// readers check the seal before HDF5 sees a byte: before, most random damages
// of a calibration (125 of 200 in a trial) were read without complaint.
// 1000 damages per reader, a few seconds in all, so that the sanitizer build
// of tools/test.sh runs it too.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <random>
#include <string>

#include "../support/command.hpp"
#include "calibrate/calibration_file.hpp"
#include "calibrate/case_store.hpp"
#include "calibrate/laws/laws_group.hpp"
#include "column/checkpoint_file.hpp"
#include "column/lammps_data.hpp"
#include "column/observables.hpp"
#include "column/protocol.hpp"
#include "column/packing_cache.hpp"
#include "column/run_writer.hpp"
#include "common/errors.hpp"
#include "io/file_seal.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

constexpr int kDamages = 1000;

/// One to four random damages: bit flips, bytes set, runs overwritten, bytes
/// inserted or deleted, a cut, garbage appended, a block zeroed.
std::string damaged(const std::string& original, std::mt19937_64& rng) {
  std::string b = original;
  const auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % std::max<std::size_t>(n, 1)); };
  const int count = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < count; ++k) {
    switch (rng() % 8) {
      case 0: b[pick(b.size())] ^= static_cast<char>(1 << (rng() % 8)); break;
      case 1: b[pick(b.size())] = static_cast<char>(rng()); break;
      case 2: {
        const std::size_t at = pick(b.size()), n = 1 + pick(64);
        for (std::size_t i = at; i < std::min(b.size(), at + n); ++i) b[i] = static_cast<char>(rng());
        break;
      }
      case 3: b.insert(pick(b.size()), std::string(1 + pick(16), static_cast<char>(rng()))); break;
      case 4: b.erase(pick(b.size()), 1 + pick(64)); break;
      case 5: b.resize(pick(b.size())); break;
      case 6: b += std::string(1 + pick(100), static_cast<char>(rng())); break;
      default: {
        const std::size_t at = pick(b.size() / 512 + 1) * 512;
        if (at < b.size()) std::fill(b.begin() + static_cast<std::ptrdiff_t>(at),
                                     b.begin() + static_cast<std::ptrdiff_t>(std::min(b.size(), at + 512)), '\0');
      }
    }
    if (b.empty()) b = "x";
  }
  return b;
}

/// Damages `file` kDamages times; each damaged copy must make `read` throw IoError.
void expect_every_damage_refused(const std::string& file, const std::function<void(const std::string&)>& read,
                                 std::uint64_t seed) {
  const std::string original = test::read_file(file);
  ASSERT_GT(original.size(), 100u);
  ASSERT_NO_THROW(read(file)) << "the undamaged file must read";
  const std::string copy = file + ".damaged";
  std::mt19937_64 rng(seed);
  int refused = 0, damages = 0;
  for (int k = 0; k < kDamages; ++k) {
    const std::string d = damaged(original, rng);
    if (d == original) continue;  // a zeroed block that was all zeros already
    ++damages;
    test::write_file(copy, d);
    try {
      read(copy);
      ADD_FAILURE() << "damage " << k << " of " << file << " (seed " << seed << ") was read as a good file";
    } catch (const IoError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "damage " << k << ": not an IoError: " << e.what();
    }
  }
  EXPECT_EQ(refused, damages) << "every damaged copy refused";
  EXPECT_GE(damages, kDamages * 9 / 10) << "most draws damage the file";
}

/// A 48-grain crystal given as a file packing: no settling, a record of 0.2 ms.
struct TinyRun {
  column::ColumnScene scene;
  column::SettledColumn settled;
  column::WaveRecord record;
};

TinyRun tiny_run(const ScratchDir& dir) {
  column::ColumnScene crystal = column::study_hcp_scene(100.0, 0.5);
  crystal.packing.sites_x = 4, crystal.packing.sites_y = 4, crystal.packing.layers = 3;
  const column::InitialColumn c = column::build_initial_column(crystal);
  column::write_lammps_data(dir.file("grains.data"), c.grains, column::LammpsBox{0, c.lx, 0, c.ly, 0, c.top_z},
                            "48 grains", true);
  TinyRun t;
  t.scene = crystal;
  t.scene.packing.kind = column::PackingKind::file;
  t.scene.packing.file = dir.file("grains.data");
  t.scene.packing.data = std::make_shared<const column::LammpsData>(column::read_lammps_data(dir.file("grains.data")));
  t.scene.packing.bottom_wall_z_m = 0;
  t.scene.packing.top_wall_z_m = c.top_z;
  t.scene.protocol.wait_s = 0;
  t.scene.protocol.record_s = 2e-4;
  t.scene.protocol.sample_interval_s = 5e-5;
  t.settled = column::settle_column(t.scene);
  t.record = column::run_wave(t.scene, t.settled);
  return t;
}

/// Reads every group and dataset of a regoseis HDF5 file: what a run file's
/// readers (the plotting tools, h5py) would touch.
void read_everything(const io::H5InGroup& g) {
  for (const std::string& name : g.children()) {
    try {
      read_everything(g.group(name));
      continue;
    } catch (const IoError&) {  // not a group
    }
    try {
      (void)g.doubles(name);
      continue;
    } catch (const IoError&) {  // not numbers
    }
    try {
      (void)g.integers(name);
      continue;
    } catch (const IoError&) {
    }
    (void)g.text(name);
  }
}

TEST(DamagedFiles, ACalibrationDamagedAtRandomIsRefusedByBothReaders) {
  ScratchDir dir(test::in_memory_folder());
  // A calibration of two of the shipped one's cases (a fraction of its size: 1000 copies stay quick).
  const calibrate::CalibrationContents all =
      calibrate::read_calibration_file(test::source_dir() + "/scenarios/calibration/default_calibration.h5");
  const calibrate::Sweep sweep = calibrate::parse_sweep(
      io::TomlDocument::parse_string(all.sweep_text, test::source_dir() + "/scenarios/calibration/study.toml"));
  calibrate::write_calibration_file(dir.file("cal.h5"), sweep, {all.cases.begin(), all.cases.begin() + 2}, all.fits,
                                    all.laws, calibrate::CalibrationProvenance{"0", "test", "today", 1, 1, 0}, true);
  expect_every_damage_refused(dir.file("cal.h5"), [](const std::string& p) { laws::read_calibration(p); }, 1);
  expect_every_damage_refused(dir.file("cal.h5"), [](const std::string& p) { calibrate::read_calibration_file(p); },
                              2);
}

TEST(DamagedFiles, AStoredCaseDamagedAtRandomIsRefusedAndCountsAsNotFinished) {
  ScratchDir dir(test::in_memory_folder());
  const calibrate::CalibrationContents all =
      calibrate::read_calibration_file(test::source_dir() + "/scenarios/calibration/default_calibration.h5");
  const calibrate::CaseStore store(dir.file("cases"));
  store.put(all.cases.front());
  const std::string file = dir.file("cases/" + all.cases.front().id + ".h5");
  expect_every_damage_refused(file, [&](const std::string& p) {
    fs::copy_file(p, dir.file("cases/copy.h5"), fs::copy_options::overwrite_existing);
    const bool finished = store.has("copy");  // a sweep's --resume asks this
    try {
      store.get("copy");
    } catch (const IoError&) {
      EXPECT_FALSE(finished) << "a case the store cannot read counted as finished";
      throw;
    }
    EXPECT_TRUE(finished);
  }, 3);
}

TEST(DamagedFiles, ACheckpointARunFileAndACachedPackingDamagedAtRandomAreRefused) {
  ScratchDir dir(test::in_memory_folder());
  const TinyRun t = tiny_run(dir);
  column::write_checkpoint(dir.file("run.checkpoint.h5"), t.scene,
                           column::Checkpoint{column::ProtocolCursor{}, t.settled.settings, t.settled.state});
  expect_every_damage_refused(dir.file("run.checkpoint.h5"),
                              [&](const std::string& p) { column::read_checkpoint(p, t.scene); }, 4);

  column::write_run_file(dir.file("run.h5"), t.scene, t.settled, t.record, column::compute_observables(t.record),
                         column::RunProvenance{"0", "test", "today", 1, false, "key"}, true);
  expect_every_damage_refused(dir.file("run.h5"), [](const std::string& p) {
    read_everything(io::H5Input(p, io::Layout{column::kRunLayout, column::kRunLayoutVersion}).root());
  }, 5);

  // The cache answers a damaged entry with "not cached" (it is settled again
  // and overwritten); its reader underneath refuses it as any reader does.
  const column::PackingCache cache(dir.file("cache")), copies(dir.file("copies"));
  cache.store(t.scene, t.settled);
  copies.store(t.scene, t.settled);  // makes the folder; its entry is replaced by each damaged copy
  const std::string entry = dir.file("cache/" + column::packing_key(t.scene) + ".h5");
  const std::string copy = dir.file("copies/" + column::packing_key(t.scene) + ".h5");
  expect_every_damage_refused(entry, [&](const std::string& p) {
    fs::copy_file(p, copy, fs::copy_options::overwrite_existing);
    EXPECT_EQ(copies.load(t.scene).has_value(), p == entry) << "a damaged cache entry was trusted";
    read_everything(io::H5Input(p, io::Layout{column::kPackingLayout, column::kPackingLayoutVersion}).root());
  }, 6);
}

TEST(DamagedFiles, ACraftedCalibrationThatHdf5WouldReadForEverIsRefused) {
  // A sealed image whose global heap holds a free-space object of size 0:
  // libhdf5 1.10 steps through the heap by object sizes and never returned
  // (found by fuzzing the calibration reader; the image is the regression).
  // Read in a child under an alarm, so that a build that hangs fails the test.
  ScratchDir dir(test::in_memory_folder());
  const std::string body = test::read_file(
      test::source_dir() + "/tools/fuzz/regressions/calibration/calibration_global_heap_object_of_size_0.h5");
  test::write_file(dir.file("crafted.h5"), body + io::seal_of(body.data(), body.size()));
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::alarm(20);
    try {
      laws::read_calibration(dir.file("crafted.h5"));
      std::_Exit(0);
    } catch (const IoError&) {
      std::_Exit(3);
    } catch (...) {
      std::_Exit(1);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the reader hung (killed by its alarm) or crashed";
  EXPECT_EQ(WEXITSTATUS(status), 3) << "not an IoError";
}

TEST(DamagedFiles, ADamagedCalibrationGivesExitStatus3OnTheCommandLine) {
  ScratchDir dir(test::in_memory_folder());
  const std::string original =
      test::read_file(test::source_dir() + "/scenarios/calibration/default_calibration.h5");
  std::mt19937_64 rng(7);
  for (int k = 0; k < 10; ++k) {
    test::write_file(dir.file("cal.h5"), damaged(original, rng));
    for (const std::string& args : {" mission " + test::quoted(test::source_dir() + "/scenarios/mission/ryugu_sci.toml") +
                                        " --calibration " + test::quoted(dir.file("cal.h5")),
                                    std::string(" calibrate --report ") + test::quoted(dir.file("cal.h5"))}) {
      const auto r = test::run_command("timeout 60 " + test::quoted(test::regoseis_binary()) + args, dir);
      EXPECT_EQ(r.status, 3) << args << ": " << r.err;
    }
  }
}

}  // namespace
}  // namespace regoseis
