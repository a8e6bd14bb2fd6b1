// Sweep files and sweep runs: the study's sweep parses to its pressures and
// kicks; a tiny sweep runs end to end, resumes without redoing finished cases,
// refits to the same laws, and gives under mpirun -np 2 what it gives serially.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calibrate/case_store.hpp"
#include "calibrate/sweep.hpp"
#include "calibrate/sweep_runner.hpp"
#include "common/errors.hpp"
#include "same_cases.hpp"

namespace regoseis::calibrate {
namespace {

namespace fs = std::filesystem;
const std::string kSource = REGOSEIS_SOURCE_DIR;
const std::string kData = kSource + "/tests/calibrate/data";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Runs the binary: stdout to `log`, stderr beside it (log + ".err").
int run(const std::string& args, const fs::path& log) {
  const std::string cmd =
      std::string(REGOSEIS_BINARY) + " " + args + " > " + log.string() + " 2> " + log.string() + ".err";
  return WEXITSTATUS(std::system(cmd.c_str()));
}

TEST(SweepFile, StudySweepHasTwelveLogSpacedPressuresAndFourKicks) {
  const Sweep s = read_sweep(kSource + "/scenarios/calibration/study.toml");
  ASSERT_EQ(s.pressures_pa.size(), 12u);
  EXPECT_NEAR(s.pressures_pa.front(), 0.1, 1e-12);
  EXPECT_NEAR(s.pressures_pa.back(), 5e4, 1e-7);
  const double ratio = s.pressures_pa[1] / s.pressures_pa[0];
  for (std::size_t k = 1; k < s.pressures_pa.size(); ++k)
    EXPECT_NEAR(s.pressures_pa[k] / s.pressures_pa[k - 1], ratio, 1e-9) << "log-spaced";
  ASSERT_EQ(s.kicks.size(), 4u);
  EXPECT_EQ(s.kicks[0].label, "0.01");
  EXPECT_EQ(s.kicks[2].label, "0.5");
  EXPECT_EQ(s.kicks[3].label, "5");
  EXPECT_EQ(s.packings, (std::vector<std::string>{"rcp", "hcp"}));
  // One settled packing per packing: the kicks and pressures of a packing share it.
  EXPECT_EQ(plan(s).size(), 2u);
  std::size_t cases = 0;
  for (const auto& g : plan(s)) cases += g.cases.size();
  EXPECT_EQ(cases, 2u * 12u * 4u);
}

TEST(SweepFile, BadSweepNamesFileLineAndKey) {
  const fs::path dir = fs::temp_directory_path() / ("regoseis_sweep_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(kData + "/tiny_hcp.toml", dir / "tiny_hcp.toml", fs::copy_options::overwrite_existing);
  auto error_of = [&](const std::string& from, const std::string& to) {
    std::string t = slurp(kData + "/tiny_sweep.toml");
    t.replace(t.find(from), from.size(), to);
    std::ofstream(dir / "bad.toml") << t;
    try {
      read_sweep((dir / "bad.toml").string());
    } catch (const ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for " << to;
    return ConfigError("", "", "");
  };
  const ConfigError unknown = error_of("seeds = [1]", "seeds = [1]\nsede = 3");
  ASSERT_TRUE(unknown.where().has_value());
  EXPECT_GT(unknown.where()->line, 1);
  EXPECT_NE(std::string(unknown.what()).find("did you mean"), std::string::npos);
  const ConfigError negative = error_of("pressures_pa = [100.0, 1000.0]", "pressures_pa = [100.0, -1.0]");
  EXPECT_EQ(negative.key(), "sweep.pressures_pa");
  ASSERT_TRUE(negative.where().has_value());
  const ConfigError scene = error_of("tiny_hcp.toml", "missing.toml");
  EXPECT_EQ(scene.key(), "sweep.scenes.hcp");
  fs::remove_all(dir);
}

class TinySweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regoseis_tiny_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"tiny_hcp.toml", "tiny_sweep.toml"}) fs::copy_file(kData + "/" + f, dir_ / f);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string sweep() const { return (dir_ / "tiny_sweep.toml").string(); }
  std::string cache() const { return " --cache-dir " + (dir_ / "cache").string(); }
  fs::path dir_;
};

TEST_F(TinySweep, RunsResumesWithoutRedoingAndRefitsToTheSameLaws) {
  const fs::path out = dir_ / "cal.h5";
  ASSERT_EQ(run("calibrate " + sweep() + " --out " + out.string() + cache() + " --format json", dir_ / "first.json"), 0)
      << slurp(dir_ / "first.json.err");
  ASSERT_TRUE(fs::exists(out));
  const CaseStore store(out.string() + ".cases");
  const std::string victim = "hcp_s1_t0_p0_k1";
  ASSERT_TRUE(store.has(victim));
  const StoredCase stored = store.get(victim);
  ASSERT_TRUE(stored.result.steady.has_value()) << "a stored case records whether its column was at rest";
  EXPECT_TRUE(*stored.result.steady) << "the small crystal comes to rest";
  // An interrupted sweep: one case never finished. Resume runs that one only.
  fs::remove(store.path_for(victim));
  const auto kept = fs::last_write_time(store.path_for("hcp_s1_t0_p1_k0"));
  ASSERT_EQ(run("calibrate " + sweep() + " --out " + out.string() + cache() + " --resume --format json",
                dir_ / "resumed.json"),
            0)
      << slurp(dir_ / "resumed.json.err");
  EXPECT_TRUE(store.has(victim));
  EXPECT_EQ(fs::last_write_time(store.path_for("hcp_s1_t0_p1_k0")), kept) << "a finished case was not redone";
  // Refit: the same laws from the stored cases, without simulating.
  ASSERT_EQ(run("calibrate " + sweep() + " --out " + out.string() + " --refit --format json", dir_ / "refit.json"), 0);
  const std::string first = slurp(dir_ / "first.json"), refit = slurp(dir_ / "refit.json");
  auto laws_of = [](const std::string& json) { return json.substr(json.find("\"hcp\"")); };
  EXPECT_EQ(laws_of(first), laws_of(refit)) << "the fits from stored cases equal the first fit";
  // The report command reads the file back.
  ASSERT_EQ(run("calibrate --report " + out.string() + " --format json", dir_ / "report.json"), 0);
  EXPECT_NE(slurp(dir_ / "report.json").find("bulk_modulus_pa"), std::string::npos);
}

/// The stored cases of a sweep's plan that are in `store`.
std::size_t stored_cases(const Sweep& s, const CaseStore& store) {
  std::size_t n = 0;
  for (const auto& g : plan(s))
    for (const auto& c : g.cases) n += store.has(c.id);
  return n;
}

TEST_F(TinySweep, StoppedWhileSettlingResumesFromItsCheckpointBitForBit) {
  const Sweep sw = read_sweep(sweep());
  const std::vector<CaseGroup> groups = plan(sw);
  const CaseGroup& group = groups.front();
  // The uninterrupted run.
  SweepOptions plain;
  plain.use_cache = false;
  const CaseStore reference((dir_ / "reference.cases").string());
  ASSERT_EQ(run_sweep(sw, reference, plain), 4u);
  // Stopped three times while settling, each run from the checkpoint of the
  // stop before (the protocol polls after every step): at steps 700 and 12700
  // of the settle phase and at step 42700, in the gravity ramp.
  const CaseStore store((dir_ / "stopped.cases").string());
  const std::string checkpoint = settle_checkpoint_path(store, group);
  EXPECT_EQ(fs::path(checkpoint).parent_path(), fs::path(store.dir())) << "beside the stored cases";
  for (const long stop_at : {700L, 12000L, 30000L}) {
    long polls = 0;
    SweepOptions o = plain;
    o.checkpoint_interval_s = 0;  // on the stop only
    o.control.stop_requested = [&polls, stop_at] { return ++polls >= stop_at; };
    try {
      run_sweep(sw, store, o);
      FAIL() << "not stopped";
    } catch (const Interrupted& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("checkpoint written"), std::string::npos) << what;
      EXPECT_EQ(what.find("phase record"), std::string::npos) << "stopped while settling: " << what;
    }
    EXPECT_TRUE(fs::exists(checkpoint)) << "after a stop at poll " << stop_at;
    EXPECT_EQ(stored_cases(sw, store), 0u);
  }
  ASSERT_EQ(run_sweep(sw, store, plain), 4u);
  EXPECT_FALSE(fs::exists(checkpoint)) << "removed when the settle finished";
  for (const auto& c : group.cases) {
    const std::string diff = case_differences(reference.get(c.id), store.get(c.id));
    EXPECT_EQ(diff, "") << c.id << " differs from the uninterrupted run in" << diff;
  }
}

TEST_F(TinySweep, SettleCheckpointOfAnotherSceneIsIgnored) {
  Sweep sw = read_sweep(sweep());
  const CaseStore store((dir_ / "cases").string());
  const std::string checkpoint = settle_checkpoint_path(store, plan(sw).front());
  // A stop while settling leaves a checkpoint; then the sweep file changes
  // the settling time: the checkpoint is not resumed, the settle starts afresh.
  long polls = 0;
  SweepOptions o;
  o.use_cache = false;
  o.control.stop_requested = [&polls] { return ++polls >= 500; };
  EXPECT_THROW(run_sweep(sw, store, o), Interrupted);
  ASSERT_TRUE(fs::exists(checkpoint));
  for (auto& scene : sw.scenes) scene.protocol.settle_time_s *= 1.5;
  o.control.stop_requested = {};
  ASSERT_EQ(run_sweep(sw, store, o), 4u);
  const CaseStore fresh((dir_ / "fresh.cases").string());
  ASSERT_EQ(run_sweep(sw, fresh, o), 4u);
  const std::vector<CaseGroup> groups = plan(sw);
  for (const auto& c : groups.front().cases) EXPECT_EQ(case_differences(fresh.get(c.id), store.get(c.id)), "") << c.id;
  EXPECT_FALSE(fs::exists(checkpoint));
}

TEST_F(TinySweep, TwoMpiRanksGiveTheSerialResult) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun not installed";
  const fs::path serial = dir_ / "serial.h5", parallel = dir_ / "parallel.h5";
  ASSERT_EQ(run("calibrate " + sweep() + " --out " + serial.string() + " --no-cache --threads 1 --format json",
                dir_ / "serial.json"),
            0)
      << slurp(dir_ / "serial.json.err");
  const std::string mpi = "OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np 2 ";
  const std::string cmd = mpi + REGOSEIS_BINARY + " calibrate " + sweep() + " --out " + parallel.string() +
                          " --no-cache --threads 1 --format json > " + (dir_ / "parallel.json").string() + " 2> " +
                          (dir_ / "parallel.err").string();
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << slurp(dir_ / "parallel.err");
  // Every case's observables, bit for bit, and the same laws.
  const CaseStore a(serial.string() + ".cases"), b(parallel.string() + ".cases");
  for (const auto& g : plan(read_sweep(sweep())))
    for (const auto& c : g.cases) {
      const StoredCase x = a.get(c.id), y = b.get(c.id);
      EXPECT_EQ(x.result.wave_speed_m_s, y.result.wave_speed_m_s) << c.id;
      EXPECT_EQ(x.result.pressure_rise_pa, y.result.pressure_rise_pa) << c.id;
      EXPECT_EQ(x.result.slice_peak_energy_j, y.result.slice_peak_energy_j) << c.id;
    }
  const std::string s = slurp(dir_ / "serial.json"), p = slurp(dir_ / "parallel.json");
  const auto laws = [](const std::string& json) { return json.substr(json.find("\"hcp\"")); };
  ASSERT_NE(p.find("\"hcp\""), std::string::npos) << p;
  EXPECT_EQ(laws(s), laws(p));
}

}  // namespace
}  // namespace regoseis::calibrate
