// Two stored cases are the same result: every observable bit for bit (NaN
// equals NaN where both have it), all but the wall time. Used by the resume
// tests and by the load test's comparison tool.
#pragma once

#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "calibrate/case_store.hpp"

namespace regoseis::calibrate {

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!same_bits(a[k], b[k])) return false;
  return true;
}

/// The fields in which two stored cases differ, empty when they are the same.
inline std::string case_differences(const StoredCase& x, const StoredCase& y) {
  std::ostringstream d;
  const CaseResult &a = x.result, &b = y.result;
  auto num = [&](const char* name, double u, double v) {
    if (!same_bits(u, v)) d << ' ' << name << " (" << u << " vs " << v << ")";
  };
  auto vec = [&](const char* name, const std::vector<double>& u, const std::vector<double>& v) {
    if (!same_bits(u, v)) d << ' ' << name;
  };
  if (x.id != y.id) d << " id";
  if (a.packing != b.packing) d << " packing";
  if (a.kick_label != b.kick_label) d << " kick_label";
  if (a.seed != b.seed) d << " seed";
  if (a.arrived != b.arrived) d << " arrived";
  if (a.jammed != b.jammed) d << " jammed";
  num("overburden_pa", a.overburden_pa, b.overburden_pa);
  num("kick_speed_m_s", a.kick_speed_m_s, b.kick_speed_m_s);
  num("tensile_strength_pa", a.tensile_strength_pa, b.tensile_strength_pa);
  num("wave_speed_m_s", a.wave_speed_m_s, b.wave_speed_m_s);
  num("arrival_time_s", a.arrival_time_s, b.arrival_time_s);
  num("travel_distance_m", a.travel_distance_m, b.travel_distance_m);
  num("pressure_before_pa", a.pressure_before_pa, b.pressure_before_pa);
  num("pressure_rise_pa", a.pressure_rise_pa, b.pressure_rise_pa);
  num("dissipated_fraction", a.dissipated_fraction, b.dissipated_fraction);
  num("energy_budget_error", a.energy_budget_error, b.energy_budget_error);
  num("kick_energy_j", a.kick_energy_j, b.kick_energy_j);
  num("bulk_density_kg_m3", a.bulk_density_kg_m3, b.bulk_density_kg_m3);
  num("coordination", a.coordination, b.coordination);
  vec("slice_depth_m", a.slice_depth_m, b.slice_depth_m);
  vec("slice_peak_energy_j", a.slice_peak_energy_j, b.slice_peak_energy_j);
  vec("time_s", x.time_s, y.time_s);
  vec("container_vertical_stress_pa", x.container_vertical_stress_pa, y.container_vertical_stress_pa);
  return d.str();
}

}  // namespace regoseis::calibrate
