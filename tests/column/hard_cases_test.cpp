// Hard cases for the column protocol (issue 6), on the small 192-grain crystal
// (small_column.hpp): the hardest kick (5 m/s) into the softest column
// (0.1 Pa) and into the stiffest (50 kPa), and the sweep's largest pressure
// jump (a piston released from 50 kPa to 0.1 Pa). Each prints what it measured
// (RecordProperty, and std::cout for the log); docs/accuracy.md lists them.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <set>
#include <string>

#include "column/observables.hpp"
#include "column/protocol.hpp"
#include "common/errors.hpp"
#include "small_column.hpp"

namespace regoseis::column {
namespace {

void record(const std::string& key, double value) {
  ::testing::Test::RecordProperty(key, format_value(value));
  std::cout << "[measured] " << ::testing::UnitTest::GetInstance()->current_test_info()->name() << ": " << key
            << " = " << format_value(value) << "\n";
}

/// Largest overlap of the grains (pairs by minimum image, and the bottom wall)
/// relative to the smaller radius, and whether every coordinate is finite.
struct Frame {
  double max_overlap_ratio = 0;
  bool finite = true;
};
Frame inspect(const dem::ParticleStore& p, double lx, double ly, double bottom_z) {
  Frame f;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (double c : {p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i]})
      f.finite = f.finite && std::isfinite(c);
    f.max_overlap_ratio = std::max(f.max_overlap_ratio, (bottom_z + p.radius[i] - p.z[i]) / p.radius[i]);
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      dx -= lx * std::round(dx / lx);
      dy -= ly * std::round(dy / ly);
      const double dz = p.z[i] - p.z[j];
      const double xi = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
      f.max_overlap_ratio = std::max(f.max_overlap_ratio, xi / std::min(p.radius[i], p.radius[j]));
    }
  }
  return f;
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

/// The 5 m/s kick into the small crystal settled at P: the core's overlap limit
/// holds at every step (it stops the run otherwise), every sampled frame is
/// finite and its overlaps are measured, the budget closes within 1% of the
/// kick energy, and the wave speed agrees within 2% with the run at half the step.
void hardest_kick(double pressure_pa) {
  const auto t0 = std::chrono::steady_clock::now();
  const SettledColumn& settled = testing::settled_small_column(pressure_pa);
  const double settle_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ColumnScene scene = testing::small_column(pressure_pa, 5.0);
  scene.probes.snapshot_interval_s = scene.protocol.sample_interval_s;  // every sample
  const dem::Domain& d = settled.settings.domain;
  const double limit = settled.settings.overlap_limit;
  ASSERT_TRUE(settled.report.jammed) << settled.report.diagnosis;

  Frame worst;
  int frames = 0;
  auto watch = [&](double, const dem::ParticleStore& p) {
    const Frame f = inspect(p, d.lx, d.ly, d.bottom_z);
    worst.max_overlap_ratio = std::max(worst.max_overlap_ratio, f.max_overlap_ratio);
    worst.finite = worst.finite && f.finite;
    ++frames;
  };
  WaveRecord rec;
  try {
    rec = run_wave(scene, settled, {}, watch);
  } catch (const SimulationError& e) {
    FAIL() << "the 5 m/s kick at " << pressure_pa << " Pa broke the run: " << e.what();
  }
  const Observables o = compute_observables(rec);

  ColumnScene fine = scene;
  fine.numerics.time_step_s = 0.5 * rec.time_step_s;
  const WaveRecord rec_fine = run_wave(fine, settled);
  const Observables o_fine = compute_observables(rec_fine);

  ASSERT_TRUE(o.arrived) << o.note;
  ASSERT_TRUE(o_fine.arrived) << o_fine.note;
  EXPECT_EQ(rec_fine.time_step_s, 0.5 * rec.time_step_s);
  EXPECT_EQ(frames, static_cast<int>(rec.time_s.size()));
  EXPECT_TRUE(worst.finite) << "NaN or infinite grain state in a frame";
  const std::vector<const std::vector<double>*> series = {&rec.slice_energy_j,      &rec.budget_residual_j,
                                                          &rec.piston_force_n,      &rec.container_pressure_pa,
                                                          &rec_fine.slice_energy_j, &rec_fine.budget_residual_j};
  for (const std::vector<double>* v : series) EXPECT_TRUE(all_finite(*v)) << "NaN in the record";
  EXPECT_LT(worst.max_overlap_ratio, limit) << "sampled overlap against the core's limit";
  EXPECT_LT(o.energy_budget_error, 0.01) << "budget residual / kick energy";
  EXPECT_LT(o_fine.energy_budget_error, 0.01);
  const double speed_change = o_fine.wave_speed_m_s / o.wave_speed_m_s - 1;
  EXPECT_LT(std::fabs(speed_change), 0.02) << o.wave_speed_m_s << " m/s vs " << o_fine.wave_speed_m_s
                                           << " m/s at half the step";
  EXPECT_GT(o.wave_speed_m_s, 0);

  record("pressure_pa", pressure_pa);
  record("settle_or_cache_load_wall_s", settle_s);
  record("coordination_at_kick", settled.report.coordination);
  record("static_max_overlap_ratio", settled.report.max_overlap_ratio);
  record("kicked_grains", rec.kicked_grains);
  record("kick_energy_j", rec.kick_energy_j);
  record("time_step_s", rec.time_step_s);
  record("max_sampled_overlap_ratio", worst.max_overlap_ratio);
  record("overlap_limit", limit);
  record("energy_budget_error", o.energy_budget_error);
  record("energy_budget_error_half_step", o_fine.energy_budget_error);
  record("wave_speed_m_s", o.wave_speed_m_s);
  record("wave_speed_half_step_m_s", o_fine.wave_speed_m_s);
  record("wave_speed_relative_change", speed_change);
  record("dissipated_fraction", o.dissipated_fraction);
}

TEST(HardCases, FiveMetrePerSecondKickAtTenthOfAPascalKeepsOverlapsBoundedAndBudgetClosed) { hardest_kick(0.1); }

TEST(HardCases, FiveMetrePerSecondKickAtFiftyKilopascalsKeepsOverlapsBoundedAndBudgetClosed) { hardest_kick(5e4); }

TEST(HardCases, PistonReleasedFromFiftyKilopascalsToATenthOfAPascalSettlesWithoutLosingGrains) {
  // The sweep's largest pressure step, along its path (repressurize: ln P by
  // one e-fold per 20 transits, then relax and wait): no blow-up, no grain lost
  // through the bottom or the seam, every grain between the bottom and the
  // piston, and a report that says whether the column is jammed.
  const SettledColumn& from = testing::settled_small_column(5e4);
  const ColumnScene scene = testing::small_column(0.1, 0.5);
  const auto t0 = std::chrono::steady_clock::now();
  SettledColumn to;
  try {
    to = repressurize(scene, from);
  } catch (const SimulationError& e) {
    FAIL() << "the release from 50 kPa to 0.1 Pa broke the run: " << e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const dem::ParticleStore& p = to.state.particles;
  const dem::Domain& d = to.settings.domain;
  const double top = to.state.top.z, skin = to.settings.neighbors.skin_m;
  ASSERT_EQ(p.size(), from.state.particles.size()) << "grain count";
  std::set<std::int64_t> ids(p.id.begin(), p.id.end());
  EXPECT_EQ(ids.size(), p.size());
  EXPECT_EQ(*ids.begin(), 0);
  EXPECT_EQ(*ids.rbegin(), static_cast<std::int64_t>(p.size()) - 1) << "every grain id still present";
  double mass_before = 0, mass_after = 0, lowest = 1e9, highest = -1e9;
  for (double m : from.state.particles.mass) mass_before += m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass_after += p.mass[i];
    ASSERT_TRUE(std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.z[i])) << "grain " << p.id[i];
    // x and y are wrapped at each rebuild and move less than half a skin between.
    EXPECT_GE(p.x[i], -0.5 * skin);
    EXPECT_LT(p.x[i], d.lx + 0.5 * skin);
    EXPECT_GE(p.y[i], -0.5 * skin);
    EXPECT_LT(p.y[i], d.ly + 0.5 * skin);
    // Between the walls, up to the core's overlap limit.
    EXPECT_GE(p.z[i] - p.radius[i], d.bottom_z - to.settings.overlap_limit * p.radius[i]) << "grain " << p.id[i];
    EXPECT_LE(p.z[i] + p.radius[i], top + to.settings.overlap_limit * p.radius[i]) << "grain " << p.id[i];
    lowest = std::min(lowest, p.z[i] - p.radius[i]);
    highest = std::max(highest, p.z[i] + p.radius[i]);
  }
  EXPECT_EQ(mass_after, mass_before);
  const PackingReport& r = to.report;
  EXPECT_LT(r.max_overlap_ratio, to.settings.overlap_limit);
  EXPECT_NEAR(to.state.top.piston.pressure_pa, 0.1, 1e-12) << "the piston ends at the target";
  EXPECT_TRUE(r.jammed || r.diagnosis.find("not jammed") != std::string::npos)
      << "the report says jammed, or says clearly that it is not: " << r.diagnosis;
  EXPECT_EQ(r.steady, r.diagnosis.empty()) << r.diagnosis;
  // The column expands as it unloads but stays one column: its height changes
  // by the release of 50 kPa of Hertz strain (under a per cent), not by grains flying off.
  const double h0 = from.report.height_m;
  EXPECT_LT(std::fabs(r.height_m / h0 - 1), 0.02) << "height " << h0 << " -> " << r.height_m << " m";

  record("wall_s", wall);
  record("path_steps", static_cast<double>(to.settle_steps));
  for (const PhaseStats& ph : to.phases)
    if (ph.phase == Phase::decompress || ph.phase == Phase::relax || ph.phase == Phase::wait)
      record(std::string(phase_name(ph.phase)) + "_simulated_s", ph.simulated_s);
  record("height_before_m", h0);
  record("height_after_m", r.height_m);
  record("lowest_grain_bottom_m", lowest);
  record("highest_grain_top_m", highest);
  record("piston_m", top);
  record("top_pressure_pa", r.top_pressure_pa);
  record("bottom_pressure_pa", r.bottom_pressure_pa);
  record("coordination", r.coordination);
  record("max_overlap_ratio", r.max_overlap_ratio);
  record("kinetic_energy_j", r.kinetic_energy_j);
  record("jammed", r.jammed);
  record("steady", r.steady);
  std::cout << "[measured] diagnosis: " << (r.diagnosis.empty() ? "(none: steady and jammed)" : r.diagnosis) << "\n";
}

}  // namespace
}  // namespace regoseis::column
