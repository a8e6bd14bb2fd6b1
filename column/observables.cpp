#include "column/observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.hpp"

namespace regoseis::column {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double interpolate(const std::vector<double>& t, const std::vector<double>& v, double at) {
  if (t.empty()) return kNaN;
  if (at <= t.front()) return v.front();
  if (at >= t.back()) return v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), at);
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  const double f = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return v[k - 1] + f * (v[k] - v[k - 1]);
}
}  // namespace

std::pair<double, double> interpolated_peak(const std::vector<double>& t, const std::vector<double>& v) {
  if (v.size() < 3) return {kNaN, kNaN};
  const std::size_t k = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
  if (k == 0 || k + 1 >= v.size() || !(v[k] > 0)) return {kNaN, v[k]};
  const double dt = t[k] - t[k - 1];
  // Parabola through (-1, a), (0, b), (1, c) in ln v: vertex at
  // x = (a - c) / (2 (a - 2b + c)), value b - (a - c) x / 4.
  // In ln v when the neighbours are within a factor of ten of the peak (a
  // Gaussian pulse is then a parabola); on a steep flank, where ln v is far from
  // quadratic, in v itself.
  const bool logs = v[k - 1] > 0.1 * v[k] && v[k + 1] > 0.1 * v[k];
  const double a = logs ? std::log(v[k - 1]) : v[k - 1], b = logs ? std::log(v[k]) : v[k];
  const double c = logs ? std::log(v[k + 1]) : v[k + 1];
  const double den = a - 2 * b + c;
  const double x = den < 0 ? std::clamp(0.5 * (a - c) / den, -0.5, 0.5) : 0.0;
  const double peak = b - 0.25 * (a - c) * x;
  return {t[k] + x * dt, logs ? std::exp(peak) : peak};
}

namespace {
// The largest sample as the peak (its time is NaN at the record's edges, as for
// the interpolated peak).
std::pair<double, double> largest_sample(const std::vector<double>& t, const std::vector<double>& v) {
  if (v.size() < 3) return {kNaN, kNaN};
  const std::size_t k = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
  if (k == 0 || k + 1 >= v.size() || !(v[k] > 0)) return {kNaN, v[k]};
  return {t[k], v[k]};
}
}  // namespace

Observables compute_observables(const WaveRecord& rec, PeakLocation how) {
  Observables o;
  const std::size_t ns = rec.time_s.size();
  const int nslices = rec.slices;
  std::vector<double> series(ns);
  for (int s = 0; s < nslices; ++s) {
    for (std::size_t k = 0; k < ns; ++k) series[k] = rec.slice_energy_j[k * nslices + s];
    const auto [t, e] = how == PeakLocation::interpolated ? interpolated_peak(rec.time_s, series)
                                                           : largest_sample(rec.time_s, series);
    o.slice_arrival_time_s.push_back(t);
    o.slice_peak_energy_j.push_back(e);
    o.slice_depth_m.push_back(rec.kick_height_m - rec.slice_centre_m[s]);
  }
  o.arrival_slice = std::min(1, nslices - 1);
  o.arrival_time_s = o.slice_arrival_time_s[o.arrival_slice];
  o.travel_distance_m = rec.kick_height_m - rec.slice_centre_m[o.arrival_slice];
  o.arrived = std::isfinite(o.arrival_time_s) && o.arrival_time_s > 0;
  if (!o.arrived)
    o.note = "the kinetic-energy peak did not reach the second slice from the bottom within the record (" +
             std::to_string(rec.time_s.empty() ? 0.0 : rec.time_s.back()) + " s)";
  // The pulse moves down, so the measuring slice peaks after the slice above
  // it, and not much later than the pulse's speed down to that slice allows
  // (kMaxSlowdown: a weakening pulse slows, but not threefold within one
  // slice). Otherwise the largest energy the slice saw came after the direct
  // pulse (the reflection from the bottom wall, or energy the column
  // released): that time is no arrival, and a wave speed from it is garbage.
  constexpr double kMaxSlowdown = 3.0;
  const int above = o.arrival_slice + 1;
  if (o.arrived && above < nslices && std::isfinite(o.slice_arrival_time_s[above]) &&
      o.slice_arrival_time_s[above] > 0) {
    const double t_above = o.slice_arrival_time_s[above];
    const double speed_above = (rec.kick_height_m - rec.slice_centre_m[above]) / t_above;
    const double spacing = rec.slice_centre_m[above] - rec.slice_centre_m[o.arrival_slice];
    const double late = t_above + kMaxSlowdown * spacing / speed_above;
    if (!(o.arrival_time_s > t_above && o.arrival_time_s < late)) {
      o.arrived = false;
      o.note = "the measuring slice's kinetic-energy peak (" + format_value(o.arrival_time_s) +
               " s) does not follow the slice above's (" + format_value(t_above) +
               " s) at the pulse's speed: a later event outweighs the direct pulse there; no arrival time or "
               "wave speed is given";
    }
  }
  o.wave_speed_m_s = o.arrived ? o.travel_distance_m / o.arrival_time_s : kNaN;

  std::vector<double> szz;
  if (!rec.container_stress_pa.empty()) {
    for (std::size_t k = 0; k < ns; ++k) szz.push_back(rec.container_stress_pa[9 * k + 8]);
    o.pressure_before_pa = szz.front();
    o.pressure_rise_pa = o.arrived ? interpolate(rec.time_s, szz, o.arrival_time_s) - szz.front() : kNaN;
  }
  o.bottom_arrival_time_s = o.slice_arrival_time_s.front();
  const double t_bottom = std::isfinite(o.bottom_arrival_time_s) ? o.bottom_arrival_time_s : kNaN;
  o.dissipated_fraction = std::isfinite(t_bottom) && rec.kick_energy_j > 0
                              ? interpolate(rec.time_s, rec.dissipated_j, t_bottom) / rec.kick_energy_j
                              : kNaN;
  for (double r : rec.budget_residual_j)
    o.energy_budget_error = std::max(o.energy_budget_error, std::fabs(r) / rec.kick_energy_j);
  return o;
}

}  // namespace regoseis::column
