// Synthetic sweeps for the fit tests: case results drawn from known laws
// (v^2 = A + B (P + dP)^n, dP = r0 v^r1; the study's attenuation, the energy
// the wave still carries, E_wave(z) = E_kick a^z, with ln a linear in ln v and
// ln P; the peak energy falling faster, E_peak(z) = E0 (a s)^z, s < 1 the
// pulse's spreading; a pulse of known duration) with noise from a fixed-seed
// generator; plus scratch folders and a shell runner for the python checks.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../support/command.hpp"
#include <gtest/gtest.h>

#include "calibrate/case_result.hpp"
#include "calibrate/fits.hpp"

namespace regoseis::test {

/// The laws a synthetic sweep is drawn from, and its noise.
struct SweepModel {
  std::string packing = "rcp";
  double a_m2_s2 = 2500.0;        // A: v_p floor 50 m/s
  double n = 0.5;                 // power of the total pressure
  double vmax_m_s = 300.0;        // speed at 1e5 Pa, which sets B
  double r0_pa = 200.0;           // dP = r0 v^r1
  double r1 = 1.0;
  double mean_rise_ratio = 0.6;   // mean-stress rise / vertical rise
  // The study's a: ln a = c0 + c_v ln v + c_p ln P (faster kicks dissipate more).
  double c0 = std::log(0.1), c_v = -0.2, c_p = -0.05;
  double spreading = 0.05;        // s: the peak energy falls as (a s)^z, the pulse spreading
  double pulse_duration_s = 4e-4; // tau, the same at every slice
  double density_kg_m3 = 1700.0;
  double speed_noise = 0.01;      // fractional, one sigma
  double rise_noise = 0.05;       // fractional
  double energy_noise = 0.05;     // sigma of ln E_peak per slice
  double carried_noise = 0.02;    // sigma of ln E_wave per slice
  double duration_noise = 0.03;   // fractional, per slice
  int slices = 16;                // 5 cm each, bottom first
  double slice_m = 0.05;
  std::vector<double> pressures_pa{1, 3, 10, 30, 100, 300, 1e3, 3e3, 1e4, 3e4, 1e5};
  std::vector<std::string> kicks{"0.01", "0.05", "0.1", "0.5"};

  double b() const { return (vmax_m_s * vmax_m_s - a_m2_s2) / std::pow(1e5, n); }
  double rise_pa(double v) const { return r0_pa * std::pow(v, r1); }
  double speed_m_s(double p, double v) const { return std::sqrt(a_m2_s2 + b() * std::pow(p + rise_pa(v), n)); }
  double a_per_m(double v, double p) const { return std::exp(c0 + c_v * std::log(v) + c_p * std::log(p)); }
  double peak_a_per_m(double v, double p) const { return spreading * a_per_m(v, p); }
  /// Q = -2 pi / (L ln a) with L = c tau.
  double quality_factor(double v, double p) const {
    return -2 * std::numbers::pi / (speed_m_s(p, v) * pulse_duration_s * std::log(a_per_m(v, p)));
  }
  /// Depth of the bottom slice's centre below the kick [m].
  double bottom_depth_m() const { return slices * slice_m - 0.0125 - 0.5 * slice_m; }
};

/// One case of the sweep: every observable from the model, with noise; it
/// passes every gate (steady, jammed, arrived, budget closed).
inline calibrate::CaseResult synthetic_case(const SweepModel& m, double p, const std::string& kick,
                                            std::mt19937_64& rng, std::uint64_t seed = 1) {
  std::normal_distribution<double> g(0.0, 1.0);
  calibrate::CaseResult c;
  c.packing = m.packing;
  c.overburden_pa = p;
  c.kick_label = kick;
  c.kick_speed_m_s = std::stod(kick);
  c.seed = seed;
  c.arrived = true;
  c.jammed = true;
  c.steady = true;
  c.energy_budget_error = 1e-4;
  c.coordination = 4.0;
  const double v = c.kick_speed_m_s;
  c.pressure_rise_pa = m.rise_pa(v) * (1 + m.rise_noise * g(rng));
  c.pressure_rise_stderr_pa = m.rise_noise * m.rise_pa(v);
  c.mean_pressure_rise_pa = m.mean_rise_ratio * m.rise_pa(v) * (1 + m.rise_noise * g(rng));
  c.mean_pressure_rise_stderr_pa = m.mean_rise_ratio * c.pressure_rise_stderr_pa;
  // The speed follows the total pressure the case actually saw.
  c.wave_speed_m_s = std::sqrt(m.a_m2_s2 + m.b() * std::pow(p + c.pressure_rise_pa, m.n)) * (1 + m.speed_noise * g(rng));
  c.pressure_before_pa = p;
  c.bulk_density_kg_m3 = m.density_kg_m3 * (1 + 0.002 * g(rng));
  c.travel_distance_m = 0.7;
  c.arrival_time_s = c.travel_distance_m / c.wave_speed_m_s;
  c.kick_energy_j = 1e-3 * v * v;
  // Slices: centres 0.025 + 0.05 s above the floor, the kick 1.25 cm below the
  // top, so the top slice's centre is 1.25 cm from the kick (inside the kicked
  // region) and the bottom one's is the deepest.
  const double height = m.slices * m.slice_m;
  const double kick_height = height - 0.0125;
  const double a = m.a_per_m(v, p), a_peak = m.peak_a_per_m(v, p);
  std::vector<double> taus;
  for (int s = 0; s < m.slices; ++s) {
    const double z = kick_height - (0.5 + s) * m.slice_m;
    c.slice_depth_m.push_back(z);
    const bool kicked = s == m.slices - 1;  // the kicked slice: no peak time
    double e = c.kick_energy_j * std::pow(a_peak, z) * std::exp(m.energy_noise * g(rng));
    if (s == 0) e *= 2.0;   // the floor's reflection: must be left out
    if (kicked) e *= 10.0;  // the kicked grains themselves: must be left out
    c.slice_peak_energy_j.push_back(e);
    c.slice_arrival_time_s.push_back(kicked ? std::nan("") : z / c.wave_speed_m_s);
    // The energy still carried: E_wave / E_kick = a^z, noisy in its logarithm.
    const double carried = std::pow(a, z) * std::exp(m.carried_noise * g(rng));
    c.slice_dissipated_fraction.push_back(kicked ? std::nan("") : 1.0 - carried);
    const double tau = m.pulse_duration_s * (1 + m.duration_noise * g(rng));
    c.slice_pulse_duration_s.push_back(kicked || s == 0 ? std::nan("") : tau);
    if (!kicked && s != 0) taus.push_back(tau);
  }
  c.dissipated_fraction = c.slice_dissipated_fraction.front();
  double sum = 0, sq = 0;
  for (double t : taus) sum += t;
  c.pulse_duration_s = sum / static_cast<double>(taus.size());
  for (double t : taus) sq += (t - c.pulse_duration_s) * (t - c.pulse_duration_s);
  c.pulse_duration_stderr_s = std::sqrt(sq / static_cast<double>(taus.size() - 1) / static_cast<double>(taus.size()));
  c.pulse_length_m = c.wave_speed_m_s * c.pulse_duration_s;
  c.grains = 100;
  c.wave_steps = 1000;
  return c;
}

/// A full sweep: every pressure and kick of the model.
inline std::vector<calibrate::CaseResult> synthetic_sweep(const SweepModel& m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<calibrate::CaseResult> cases;
  for (const std::string& k : m.kicks)
    for (double p : m.pressures_pa) cases.push_back(synthetic_case(m, p, k, rng, seed));
  return cases;
}

/// The fits of a sweep of one packing.
inline const calibrate::PackingFits& only_packing(const calibrate::FitReport& r) {
  EXPECT_EQ(r.packings.size(), 1u);
  return r.packings.front();
}

}  // namespace regoseis::test
