// Interrupted runs resume exactly: stopped at a random step of every phase, the
// protocol writes a checkpoint, and the resumed column and its wave are bit for
// bit those of a run that was never stopped; SIGINT on `regoseis simulate`
// exits 75 with a checkpoint, and --resume finishes with the same observables.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

#include "column/checkpoint_file.hpp"
#include "common/errors.hpp"
#include "small_column.hpp"

namespace regoseis::column {
namespace {

namespace fs = std::filesystem;
using testing::small_column;

void expect_same_state(const dem::SimulationState& a, const dem::SimulationState& b, const std::string& what) {
  EXPECT_EQ(a.step, b.step) << what;
  EXPECT_EQ(a.time_s, b.time_s) << what;
  EXPECT_EQ(a.particles.x, b.particles.x) << what;
  EXPECT_EQ(a.particles.z, b.particles.z) << what;
  EXPECT_EQ(a.particles.vz, b.particles.vz) << what;
  EXPECT_EQ(a.particles.wx, b.particles.wx) << what;
  EXPECT_EQ(a.top.z, b.top.z) << what;
  EXPECT_EQ(a.top.v, b.top.v) << what;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("regoseis_ck_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Checkpoint, StoppedAtARandomStepOfEachPhaseResumesBitForBit) {
  const ColumnScene scene = small_column(100.0, 0.5);
  const SettledColumn ref = settle_column(scene);
  const WaveRecord ref_wave = run_wave(scene, ref);
  const fs::path dir = scratch("phases");
  const std::string path = (dir / "run.checkpoint.h5").string();

  std::mt19937_64 rng(20261213);
  std::int64_t begin = 0;
  int phases_tried = 0;
  for (const PhaseStats& ph : ref.phases) {
    const std::int64_t first = begin;
    begin += ph.steps;
    if (ph.steps < 10) continue;  // the empty decompression of a fresh settling
    // The stop is polled once per step; the step that ends a phase early (the
    // ramp's and the relaxation's last) is not polled, so keep clear of the ends.
    const std::int64_t stop_at = std::uniform_int_distribution<std::int64_t>(first + 4, first + ph.steps - 4)(rng);
    std::int64_t polls = 0;
    RunControl c;
    c.stop_requested = [&] { return ++polls >= stop_at; };
    c.save_checkpoint = [&](const Checkpoint& ck) { write_checkpoint(path, scene, ck); };
    c.checkpoint_interval_s = 1e300;
    EXPECT_THROW(settle_column(scene, {}, c), Interrupted) << phase_name(ph.phase);
    const Checkpoint ck = read_checkpoint(path, scene);
    EXPECT_EQ(ck.cursor.phase, ph.phase) << "stopped at poll " << stop_at;
    const SettledColumn resumed = settle_column(scene, {}, {}, &ck);
    expect_same_state(resumed.state, ref.state, std::string("resumed from ") + phase_name(ph.phase));
    EXPECT_EQ(resumed.report.coordination, ref.report.coordination);
    ASSERT_EQ(resumed.phases.size(), ref.phases.size());
    for (std::size_t k = 0; k < ref.phases.size(); ++k) EXPECT_EQ(resumed.phases[k].steps, ref.phases[k].steps);
    EXPECT_EQ(run_wave(scene, resumed).slice_energy_j, ref_wave.slice_energy_j);
    ++phases_tried;
  }
  EXPECT_EQ(phases_tried, 4) << "settle, gravity ramp, relax and wait";

  // Stopped in the record phase: the checkpoint is the settled column, and the
  // record restarts from the kick.
  std::int64_t polls = 0;
  RunControl c;
  c.stop_requested = [&] { return ++polls >= 37; };
  c.save_checkpoint = [&](const Checkpoint& ck) { write_checkpoint(path, scene, ck); };
  EXPECT_THROW(run_wave(scene, ref, {}, {}, c), Interrupted);
  const Checkpoint ck = read_checkpoint(path, scene);
  EXPECT_EQ(ck.cursor.phase, Phase::record);
  const SettledColumn again = settle_column(scene, {}, {}, &ck);
  EXPECT_EQ(run_wave(scene, again).slice_energy_j, ref_wave.slice_energy_j);
  fs::remove_all(dir);
}

TEST(Checkpoint, PeriodicCheckpointResumesBitForBitAndIsRefusedForAnotherScene) {
  const ColumnScene scene = small_column(10.0, 0.5);
  std::optional<Checkpoint> last;
  int saves = 0;
  RunControl c;
  c.checkpoint_interval_s = 0.05;  // wall seconds: several during the run
  c.save_checkpoint = [&](const Checkpoint& ck) {
    last = ck;
    ++saves;
  };
  const SettledColumn ref = settle_column(scene, {}, c);
  ASSERT_GE(saves, 2);
  const fs::path dir = scratch("periodic");
  const std::string path = (dir / "p.checkpoint.h5").string();
  write_checkpoint(path, scene, *last);
  const Checkpoint back = read_checkpoint(path, scene);
  expect_same_state(settle_column(scene, {}, {}, &back).state, ref.state, "from the last periodic checkpoint");

  ColumnScene other = scene;
  other.protocol.overburden_pa = 11.0;
  EXPECT_THROW(read_checkpoint(path, other), IoError) << "a checkpoint resumes only the scene that wrote it";
  std::ofstream(dir / "junk.h5") << "not an HDF5 file";
  EXPECT_THROW(read_checkpoint((dir / "junk.h5").string(), scene), IoError);
  fs::remove_all(dir);
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The observables of a JSON summary without its wall times (the run's and
/// each settling phase's) and file names.
std::string observables(const std::string& json) {
  std::string s = std::regex_replace(json, std::regex("\"[a-z_]*wall(_time)?_s\": ?[-0-9.eE+]+,?"), "");
  s = std::regex_replace(s, std::regex("\"(date|output|from_cache|key)\": ?(\"[^\"]*\"|true|false),?"), "");
  return s;
}

TEST(Checkpoint, SigintMakesSimulateExit75WithACheckpointAndResumeFinishesTheSameRun) {
  const fs::path dir = scratch("sigint");
  const std::string scene = std::string(REGOSEIS_SOURCE_DIR) + "/tests/calibrate/data/tiny_hcp.toml";
  const std::string bin = REGOSEIS_BINARY;
  const std::string common = " --threads 1 --no-cache --format json ";
  ASSERT_EQ(WEXITSTATUS(std::system((bin + " simulate " + scene + common + "--out " + (dir / "ref.h5").string() +
                                     " > " + (dir / "ref.json").string() + " 2>/dev/null")
                                        .c_str())),
            0);
  // Interrupted 0.7 s in (settling takes seconds), then resumed.
  const std::string run = bin + " simulate " + scene + common + "--out " + (dir / "run.h5").string();
  const std::string killed = "(" + run + " > /dev/null 2> " + (dir / "stop.log").string() +
                             " & pid=$!; sleep 0.7; kill -INT $pid; wait $pid; echo $? > " +
                             (dir / "rc").string() + ")";
  ASSERT_EQ(std::system(killed.c_str()), 0);
  EXPECT_EQ(std::stoi(text_of(dir / "rc")), 75) << text_of(dir / "stop.log");
  EXPECT_NE(text_of(dir / "stop.log").find("--resume"), std::string::npos) << "says how to resume";
  ASSERT_TRUE(fs::exists(dir / "run.checkpoint.h5"));
  EXPECT_FALSE(fs::exists(dir / "run.h5")) << "no half-finished result";
  ASSERT_EQ(WEXITSTATUS(std::system((run + " --resume > " + (dir / "run.json").string() + " 2>/dev/null").c_str())), 0);
  EXPECT_EQ(observables(text_of(dir / "run.json")), observables(text_of(dir / "ref.json")));
  // The phase log comes through the checkpoint whole: the same phases, steps
  // and states at their ends as the uninterrupted run.
  const std::string ref = text_of(dir / "ref.json");
  EXPECT_NE(ref.find("\"settle_phases\""), std::string::npos) << ref;
  EXPECT_NE(ref.find("\"phase\": \"wait\""), std::string::npos) << ref;
  EXPECT_FALSE(fs::exists(dir / "run.checkpoint.h5")) << "a finished run removes its checkpoint";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regoseis::column
