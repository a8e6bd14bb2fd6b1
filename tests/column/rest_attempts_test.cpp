// A column that is not at rest after the wait is relaxed and waited again, up
// to protocol.rest_attempts times; a column at rest is not; and a run stopped
// in a repeated relaxation resumes bit for bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "column/checkpoint_file.hpp"
#include "common/errors.hpp"
#include "small_column.hpp"

namespace regoseis::column {
namespace {

namespace fs = std::filesystem;
using testing::small_column;

std::vector<Phase> phase_sequence(const SettledColumn& s) {
  std::vector<Phase> out;
  for (const PhaseStats& p : s.phases) out.push_back(p.phase);
  return out;
}

/// The small crystal with short relaxations and waits; `never_at_rest` asks for
/// a kinetic energy no moving column has, so every wait ends unsteady.
ColumnScene short_scene(int rest_attempts, bool never_at_rest) {
  ColumnScene s = small_column(100.0, 0.5);
  s.protocol.relax_max_s = 0.01;
  s.protocol.wait_s = 0.01;
  s.protocol.rest_attempts = rest_attempts;
  if (never_at_rest) s.protocol.steady_kinetic_fraction = 1e-300;
  return s;
}

TEST(RestAttempts, ColumnNotAtRestAfterTheWaitIsRelaxedAndWaitedAgain) {
  const SettledColumn s = settle_column(short_scene(2, true));
  const std::vector<Phase> expected{Phase::settle, Phase::ramp,  Phase::decompress, Phase::relax, Phase::wait,
                                    Phase::relax,  Phase::wait,  Phase::relax,      Phase::wait};
  EXPECT_EQ(phase_sequence(s), expected) << "one relaxation and wait, then two more";
  EXPECT_FALSE(s.report.steady) << "the criterion cannot be met: the report says so after the last attempt";
  // Each repeated relaxation runs its whole relax_max_s (it never becomes
  // steady) and each wait its wait_s (the quiet-step loop trims its step to the
  // phase's end every 20 steps, so a phase may run over by a few steps).
  for (const PhaseStats& p : s.phases) {
    if (p.phase == Phase::relax || p.phase == Phase::wait) {
      EXPECT_GE(p.simulated_s, 0.01 - 1e-12) << phase_name(p.phase);
      EXPECT_LT(p.simulated_s, 0.0105) << phase_name(p.phase);
    }
  }

  const SettledColumn none = settle_column(short_scene(0, true));
  const std::vector<Phase> once{Phase::settle, Phase::ramp, Phase::decompress, Phase::relax, Phase::wait};
  EXPECT_EQ(phase_sequence(none), once) << "rest_attempts = 0: the study's protocol, one wait";
}

TEST(RestAttempts, ColumnAtRestAfterTheWaitIsKickedAsItStands) {
  // The crystal comes to rest: asking for further attempts changes nothing,
  // bit for bit.
  ColumnScene with = small_column(100.0, 0.5), without = with;
  with.protocol.rest_attempts = 3;
  const SettledColumn a = settle_column(with), b = settle_column(without);
  ASSERT_TRUE(b.report.steady) << b.report.diagnosis;
  EXPECT_EQ(phase_sequence(a), phase_sequence(b));
  EXPECT_EQ(a.state.particles.z, b.state.particles.z);
  EXPECT_EQ(a.state.particles.vz, b.state.particles.vz);
  EXPECT_EQ(a.state.top.z, b.state.top.z);
}

TEST(RestAttempts, StoppedInARepeatedRelaxationResumesBitForBit) {
  const ColumnScene scene = short_scene(1, true);
  const SettledColumn ref = settle_column(scene);
  // The step count at which the second relaxation is half done.
  std::int64_t begin = 0, stop_at = -1;
  int relaxes = 0;
  for (const PhaseStats& p : ref.phases) {
    if (p.phase == Phase::relax && ++relaxes == 2) stop_at = begin + p.steps / 2;
    begin += p.steps;
  }
  ASSERT_GT(stop_at, 0) << "a second relaxation";
  const fs::path dir = fs::temp_directory_path() / ("regoseis_rest_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "run.checkpoint.h5").string();
  std::int64_t polls = 0;
  RunControl c;
  c.stop_requested = [&] { return ++polls >= stop_at; };
  c.save_checkpoint = [&](const Checkpoint& ck) { write_checkpoint(path, scene, ck); };
  c.checkpoint_interval_s = 1e300;
  EXPECT_THROW(settle_column(scene, {}, c), Interrupted);
  const Checkpoint ck = read_checkpoint(path, scene);
  EXPECT_EQ(ck.cursor.phase, Phase::relax);
  EXPECT_EQ(ck.cursor.rest_attempts, 1) << "the checkpoint knows the attempt it is in";
  const SettledColumn resumed = settle_column(scene, {}, {}, &ck);
  EXPECT_EQ(resumed.state.step, ref.state.step);
  EXPECT_EQ(resumed.state.particles.z, ref.state.particles.z);
  EXPECT_EQ(resumed.state.particles.vz, ref.state.particles.vz);
  EXPECT_EQ(resumed.state.top.z, ref.state.top.z);
  EXPECT_EQ(phase_sequence(resumed), phase_sequence(ref));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regoseis::column
