// The column protocol end to end on a small crystal: it settles to the set
// pressure without a gradient, jammed; the kick's pulse moves down in order;
// the energy budget closes.
#include <gtest/gtest.h>

#include <cmath>

#include "column/observables.hpp"
#include "column/protocol.hpp"
#include "small_column.hpp"

namespace regoseis::column {
namespace {

TEST(ColumnProtocol, SettlesToSetPressureJammedWithoutGradientAt1PaAnd10kPa) {
  for (double p : {1.0, 1e4}) {
    const PackingReport& r = testing::settled_small_column(p).report;
    EXPECT_NEAR(r.top_pressure_pa / p, 1.0, 0.02) << "piston at " << p << " Pa";
    EXPECT_NEAR(r.bottom_pressure_pa / p, 1.0, 0.02) << "bottom wall: no gradient left at " << p << " Pa";
    EXPECT_NEAR(r.top_pressure_pa / r.bottom_pressure_pa, 1.0, 0.02) << p << " Pa";
    EXPECT_GT(r.coordination, 3.0) << "a jammed network at " << p << " Pa";
    EXPECT_TRUE(r.jammed);
    EXPECT_TRUE(r.steady) << r.diagnosis;
    // The crystal's slices hold 2 or 3 layers, so slice stresses alternate about
    // P (contacts across a slice boundary count half in each); their mean is P.
    double mean = 0;
    for (std::size_t k = 0; k + 1 < r.slice_vertical_stress_pa.size(); ++k) mean += r.slice_vertical_stress_pa[k];
    mean /= static_cast<double>(r.slice_vertical_stress_pa.size() - 1);
    EXPECT_NEAR(mean / p, 1.0, 0.1) << "mean vertical stress of the full slices at " << p << " Pa";
  }
}

// The steady check's kinetic energy counts spin: a grain spinning in place has
// no translational energy but is not at rest (a rocking grain hands its energy
// back to the network once the relaxation's drag is off).
TEST(ColumnProtocol, SpinningGrainsAreNotAtRest) {
  const double pressure = 1e4;
  const SettledColumn& settled = testing::settled_small_column(pressure);
  const ColumnScene scene = testing::small_column(pressure, 0.5);
  dem::Simulation sim(settled.settings, settled.state);
  const PackingReport before = report_packing(sim, scene);
  ASSERT_TRUE(before.steady) << before.diagnosis;
  // Spin energy of twice the steady limit, sum 1/2 I w^2 = 2 f P A H, on every grain.
  const double limit = scene.protocol.steady_kinetic_fraction * pressure * sim.domain().area() * before.height_m;
  dem::ParticleStore& p = sim.particles_for_update();
  double inertia = 0;
  for (std::size_t i = 0; i < p.size(); ++i) inertia += 1.0 / p.inv_inertia[i];
  const double w = std::sqrt(2 * 2 * limit / inertia);
  for (std::size_t i = 0; i < p.size(); ++i) p.wz[i] = w;
  const PackingReport after = report_packing(sim, scene);
  EXPECT_NEAR(after.kinetic_energy_j, before.kinetic_energy_j + 2 * limit, 1e-6 * limit);
  EXPECT_FALSE(after.steady);
  EXPECT_NE(after.diagnosis.find("kinetic energy"), std::string::npos) << after.diagnosis;
}

// The steady check asks for static equilibrium, not only quiet: a column whose
// grains feel a net force (here a body force its contacts do not carry) is not
// at rest however little it moves yet (a random column creeping under the
// relaxation's drag collapses once the drag is off).
TEST(ColumnProtocol, UnbalancedColumnIsNotAtRest) {
  const double pressure = 1e4;
  const SettledColumn& settled = testing::settled_small_column(pressure);
  ColumnScene scene = testing::small_column(pressure, 0.5);
  const double limit = scene.protocol.steady_unbalanced_force_ratio;
  ASSERT_GT(limit, 0.0);
  dem::Simulation sim(settled.settings, settled.state);
  const PackingReport before = report_packing(sim, scene);
  ASSERT_TRUE(before.steady) << before.diagnosis;
  ASSERT_LT(before.unbalanced_force_ratio, 1e-3 * limit);
  // Each grain's net force becomes m g: the ratio grows linearly with g.
  sim.set_gravity({0, 0, -1.0});
  const double per_unit_g = report_packing(sim, scene).unbalanced_force_ratio;
  sim.set_gravity({0, 0, -3 * limit / per_unit_g});
  const PackingReport after = report_packing(sim, scene);
  EXPECT_NEAR(after.unbalanced_force_ratio / (3 * limit), 1.0, 1e-3);
  EXPECT_NEAR(after.kinetic_energy_j, before.kinetic_energy_j, 1e-12 * (1 + before.kinetic_energy_j));
  EXPECT_FALSE(after.steady);
  EXPECT_NE(after.diagnosis.find("unbalanced force ratio"), std::string::npos) << after.diagnosis;
  scene.protocol.steady_unbalanced_force_ratio = 0;  // unchecked: quiet is enough
  EXPECT_TRUE(report_packing(sim, scene).steady);
}

// The relaxation's drag is the modes' unless the scene caps it at the
// pressure's rearrangement rate sqrt(P / rho) / d: 7.07 /s for 2.5 cm basalt
// at 100 Pa, below the 88 /s of a small random column's modes there, while at
// 100 kPa the cap (224 /s) lies above them and the modes' drag stands.
TEST(RelaxationDrag, CappedAtThePressuresRearrangementRate) {
  ProtocolSpec pr;
  pr.drag_mode_fraction = 0.2;
  const double mode = 440, rho = 3200, d = 0.025;
  EXPECT_DOUBLE_EQ(relaxation_drag_per_s(pr, mode, 100, rho, d), 88.0) << "no cap by default";
  pr.drag_rearrangement_fraction = 1.0;
  EXPECT_NEAR(relaxation_drag_per_s(pr, mode, 100, rho, d), std::sqrt(100 / rho) / d, 1e-12);
  EXPECT_NEAR(relaxation_drag_per_s(pr, mode, 100, rho, d), 7.0711, 1e-4);
  pr.drag_rearrangement_fraction = 2.0;
  EXPECT_NEAR(relaxation_drag_per_s(pr, mode, 1, rho, d), 2 * std::sqrt(1 / rho) / d, 1e-12) << "as sqrt(P)";
  EXPECT_DOUBLE_EQ(relaxation_drag_per_s(pr, mode, 1e5, rho, d), 88.0) << "the cap above the modes' drag";
}

// The relaxation's limit: relax_max_s, or K rearrangement times d sqrt(rho / P)
// where longer. For 2.5 cm basalt (1.414 s at 1 Pa) K = 14 leaves 100 Pa at the
// scene's 2 s (14 x 0.1414 s = 1.98 s) and gives 19.8 s at 1 Pa, growing as
// P^(-1/2) below.
TEST(RelaxationLimit, GrowsAsTheRearrangementTimeAtLowPressure) {
  ProtocolSpec pr;
  pr.relax_max_s = 2.0;
  const double rho = 3200, d = 0.025;
  EXPECT_DOUBLE_EQ(relaxation_limit_s(pr, 1, rho, d), 2.0) << "off by default";
  pr.relax_max_rearrangement_times = 14;
  EXPECT_DOUBLE_EQ(relaxation_limit_s(pr, 100, rho, d), 2.0) << "the scene's limit where longer";
  EXPECT_NEAR(relaxation_limit_s(pr, 1, rho, d), 14 * d * std::sqrt(rho / 1.0), 1e-12);
  EXPECT_NEAR(relaxation_limit_s(pr, 1, rho, d), 19.799, 1e-3);
  EXPECT_NEAR(relaxation_limit_s(pr, 0.01, rho, d) / relaxation_limit_s(pr, 1, rho, d), 10.0, 1e-12)
      << "as P^(-1/2)";
  EXPECT_NEAR(1 / rearrangement_rate_per_s(1, rho, d), d * std::sqrt(rho), 1e-12);
}

// The protocol relaxes for that limit: a column held from steady state (a
// coordination no crystal reaches) relaxes for 10 rearrangement times at 10 kPa,
// 0.1414 s for 2.5 cm basalt, not the scene's 0.01 s.
TEST(RelaxationLimit, ColumnThatNeverSettlesRelaxesForTheRearrangementTimes) {
  const double p = 1e4;
  ColumnScene scene = testing::small_column(p, 0.5);
  scene.protocol.relax_max_s = 0.01;
  scene.protocol.relax_max_rearrangement_times = 10;
  scene.protocol.steady_min_coordination = 12;
  scene.protocol.wait_s = 0.001;
  const SettledColumn again = repressurize(scene, testing::settled_small_column(p));
  const double expected = 10 * 0.025 * std::sqrt(scene.material.density_kg_m3 / p);
  ASSERT_FALSE(again.phases.empty());
  double relaxed = 0;
  for (const PhaseStats& ph : again.phases)
    if (ph.phase == Phase::relax) relaxed += ph.simulated_s;
  // The phase ends at the first step past its length (quiet steps here are
  // about 2 microseconds).
  EXPECT_GE(relaxed, expected) << "one relaxation of the full limit";
  EXPECT_LT(relaxed, expected + 1e-5) << "one relaxation of the full limit";
  EXPECT_FALSE(again.report.steady);
  EXPECT_NE(again.report.diagnosis.find("coordination"), std::string::npos) << again.report.diagnosis;
}

TEST(ColumnProtocol, PulseMovesDownInOrderAndEnergyBudgetCloses) {
  const ColumnScene scene = testing::small_column(100.0, 0.5);
  const WaveRecord rec = run_wave(scene, testing::settled_small_column(100.0));
  const Observables o = compute_observables(rec);
  ASSERT_TRUE(o.arrived) << o.note;
  // Slices below the kicked one peak later the deeper they are.
  const int top = rec.slices - 2;  // the highest full slice below the kicked layer's
  for (int k = 0; k < top; ++k)
    EXPECT_GT(o.slice_arrival_time_s[k], o.slice_arrival_time_s[k + 1]) << "slice " << k;
  EXPECT_LT(o.energy_budget_error, 0.01) << "kinetic + elastic + dissipated + piston work";
  EXPECT_GT(o.wave_speed_m_s, 0);
  EXPECT_GT(o.dissipated_fraction, 0);
  EXPECT_LT(o.dissipated_fraction, 1);
  // The wave's own pressure: a kick of v into a medium of wave speed c and bulk
  // density rho loads it by about rho c v (acoustic impedance); the container
  // average sees part of it. The rise must be positive and below that bound.
  const double rho_bulk = 0.74 * scene.material.density_kg_m3;
  EXPECT_GT(o.pressure_rise_pa, 0);
  EXPECT_LT(o.pressure_rise_pa, rho_bulk * o.wave_speed_m_s * scene.protocol.kick_speed_m_s);
}

TEST(Observables, InterpolatedPeakLocatesAGaussianBetweenSamples) {
  // A Gaussian pulse sampled every 5e-5 s: the vertex of the parabola in ln E
  // is exact for a Gaussian, so the peak time is found to a small fraction of
  // the interval wherever it falls between samples.
  const double dt = 5e-5, width = 2e-4;
  for (double centre : {1.23e-3, 1.2e-3, 1.2249e-3}) {
    std::vector<double> t, e;
    for (int k = 0; k < 60; ++k) {
      t.push_back(k * dt);
      e.push_back(3.0 * std::exp(-0.5 * std::pow((k * dt - centre) / width, 2)));
    }
    const auto [tp, ep] = interpolated_peak(t, e);
    EXPECT_NEAR(tp, centre, 1e-3 * dt) << centre;
    EXPECT_NEAR(ep, 3.0, 1e-9);
  }
}

// A record of Gaussian pulses moving down four 5 cm slices at 500 m/s from a
// kick at 0.2 m, sampled every 5e-5 s for 10 ms; `late` adds a larger bump to
// the measuring slice at 6 ms (as a reflection from the bottom wall can);
// `gap` takes the direct pulse out of the slice above it, leaving only such a bump.
// `shift_s` moves the measuring slice's pulse in time.
WaveRecord synthetic_pulse_record(bool late, bool gap = false, double shift_s = 0) {
  WaveRecord r;
  r.slices = 4;
  r.slice_centre_m = {0.025, 0.075, 0.125, 0.175};
  r.kick_height_m = 0.2;
  r.kick_energy_j = 1.0;
  for (int k = 0; k <= 200; ++k) {
    const double t = k * 5e-5;
    r.time_s.push_back(t);
    for (int s = 0; s < 4; ++s) {
      const double t_peak = (r.kick_height_m - r.slice_centre_m[s]) / 500.0 + (s == 1 ? shift_s : 0.0);
      double e = gap && s == 2 ? 0.0 : std::exp(-0.5 * std::pow((t - t_peak) / 1e-4, 2));
      if ((late && s == 1) || (gap && s == 2)) e += 2.0 * std::exp(-0.5 * std::pow((t - 6e-3) / 3e-4, 2));
      r.slice_energy_j.push_back(e);
    }
    r.dissipated_j.push_back(0);
    r.budget_residual_j.push_back(0);
  }
  return r;
}

TEST(Observables, DirectPulseGivesTheWaveSpeed) {
  const Observables o = compute_observables(synthetic_pulse_record(false));
  ASSERT_TRUE(o.arrived) << o.note;
  EXPECT_NEAR(o.wave_speed_m_s, 500.0, 0.5);
}

TEST(Observables, LaterLargerMaximumAtTheMeasuringSliceDoesNotHideTheDirectPulse) {
  // The largest energy at the measuring slice comes at 6 ms, long after the
  // pulse passed the slice above (0.15 ms): the arrival is the direct pulse's
  // own maximum (0.25 ms), its energy the pulse's, and the note says so.
  const Observables o = compute_observables(synthetic_pulse_record(true));
  ASSERT_TRUE(o.arrived) << o.note;
  EXPECT_NEAR(o.wave_speed_m_s, 500.0, 0.5);
  EXPECT_NEAR(o.slice_arrival_time_s[1], 2.5e-4, 1e-6);
  EXPECT_NEAR(o.slice_peak_energy_j[1], 1.0, 1e-3) << "the pulse's peak, not the later bump's (3)";
  EXPECT_NEAR(o.slice_arrival_time_s[0], 3.5e-4, 1e-6) << "the pulse followed on to the bottom slice";
  EXPECT_NE(o.note.find("after the direct pulse"), std::string::npos) << o.note;
}

TEST(Observables, NeighbouringSlicesPeakingAlmostTogetherStillArrive) {
  // The pulse's pace is 0.1 ms per slice. A measuring slice peaking 0.03 ms
  // before the slice above (incident and reflected pulse overlapping near the
  // bottom) is the pulse; 0.07 ms before, it is ahead of the pulse: lost.
  const Observables near = compute_observables(synthetic_pulse_record(false, false, -1.3e-4));
  ASSERT_TRUE(near.arrived) << near.note;
  EXPECT_NEAR(near.arrival_time_s, 1.2e-4, 1e-6);
  const Observables ahead = compute_observables(synthetic_pulse_record(false, false, -1.7e-4));
  EXPECT_FALSE(ahead.arrived);
}

TEST(Observables, PulseLostAboveTheMeasuringSliceIsNoArrival) {
  // The slice above the measuring one has no maximum within three times the
  // pulse's pace after the slice above it (only a bump at 6 ms): the pulse is
  // lost there, and neither slice below gets a peak time or a speed.
  const Observables o = compute_observables(synthetic_pulse_record(false, true));
  EXPECT_FALSE(o.arrived);
  EXPECT_TRUE(std::isnan(o.wave_speed_m_s));
  EXPECT_TRUE(std::isnan(o.slice_arrival_time_s[2]));
  EXPECT_TRUE(std::isnan(o.slice_arrival_time_s[0]));
  EXPECT_NEAR(o.slice_arrival_time_s[3], 5e-5, 1e-6);
  EXPECT_NE(o.note.find("not followed"), std::string::npos) << o.note;
}

}  // namespace
}  // namespace regoseis::column
