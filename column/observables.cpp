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

struct Rise {
  double rise = kNaN;
  double stderr_ = kNaN;  // half the change over the sample interval holding the time [Pa]
};

/// A stress series' rise from the kick (its first sample) to time `at`, read
/// between samples, with half the change over the interval holding `at` as its
/// uncertainty (the arrival is located to about a sample).
Rise rise_at(const std::vector<double>& t, const std::vector<double>& s, double at) {
  Rise r;
  if (!std::isfinite(at) || t.size() < 2 || s.size() != t.size()) return r;
  r.rise = interpolate(t, s, at) - s.front();
  const auto it = std::upper_bound(t.begin(), t.end(), at);
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - t.begin()), 1, t.size() - 1);
  r.stderr_ = 0.5 * std::fabs(s[k] - s[k - 1]);
  return r;
}
}  // namespace

namespace {
// The peak at sample k refined by a parabola (interpolated_peak's rule), or
// the sample itself; its time is NaN at the record's edges.
std::pair<double, double> peak_at(const std::vector<double>& t, const std::vector<double>& v, std::size_t k,
                                  PeakLocation how) {
  if (k == 0 || k + 1 >= v.size() || !(v[k] > 0)) return {kNaN, v.empty() ? kNaN : v[k]};
  if (how == PeakLocation::largest_sample) return {t[k], v[k]};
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

/// Where v, falling from its peak at sample k (value `peak`) towards sample
/// `stop` (step -1 or +1), first crosses `level`, interpolated linearly
/// between the two samples around the crossing; NaN when it rises above the
/// peak first (a later, larger event) or the record ends first.
double crossing_time(const std::vector<double>& t, const std::vector<double>& v, std::size_t k, int step,
                     double level, double peak) {
  for (std::size_t j = k;;) {
    if ((step < 0 && j == 0) || (step > 0 && j + 1 >= v.size())) return kNaN;
    const std::size_t n = step < 0 ? j - 1 : j + 1;
    if (v[n] > peak) return kNaN;
    if (v[n] <= level) {
      const double f = (v[j] - level) / (v[j] - v[n]);
      return t[j] + f * (t[n] - t[j]);
    }
    j = n;
  }
}

std::size_t largest(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}

// The largest local maximum of v (a positive sample at least as large as both
// neighbours) whose peak, located as `how` says, lies strictly between times
// `after` and `before`; v.size() if there is none.
std::size_t largest_local_maximum(const std::vector<double>& t, const std::vector<double>& v, double after,
                                  double before, PeakLocation how) {
  std::size_t best = v.size();
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    if (!(v[k] > 0 && v[k] >= v[k - 1] && v[k] >= v[k + 1])) continue;
    const double at = peak_at(t, v, k, how).first;
    if (at > after && at < before && (best == v.size() || v[k] > v[best])) best = k;
  }
  return best;
}
}  // namespace

std::pair<double, double> interpolated_peak(const std::vector<double>& t, const std::vector<double>& v) {
  if (v.size() < 3) return {kNaN, kNaN};
  return peak_at(t, v, largest(v), PeakLocation::interpolated);
}

Observables compute_observables(const WaveRecord& rec, PeakLocation how) {
  Observables o;
  const std::size_t ns = rec.time_s.size();
  const int nslices = rec.slices;
  // The pulse moves down, so each slice peaks after the slice above it and
  // not much later than the pulse's speed down to that slice allows
  // (kMaxSlowdown: a weakening pulse slows, but not threefold within one
  // slice), or hardly before it (kEarliest: near the bottom wall incident and
  // reflected pulse overlap and neighbouring slices peak almost together; seen:
  // the measuring slice 0.045 ms before the slice above at a pace of 0.26 ms
  // per slice). A slice's largest energy can come later than the direct pulse
  // (the reflection from the bottom wall, or energy the column released); the
  // direct pulse is then the largest local maximum inside that window. The
  // pulse is followed down slice by slice from the highest slice that peaks
  // inside the record; a slice with no maximum in its window ends the track,
  // and it and the slices below get no peak time.
  constexpr double kMaxSlowdown = 3.0, kEarliest = 0.5;
  const std::size_t nsl = static_cast<std::size_t>(std::max(nslices, 0));
  o.slice_arrival_time_s.assign(nsl, kNaN);
  o.slice_peak_energy_j.assign(nsl, kNaN);
  for (int s = 0; s < nslices; ++s) o.slice_depth_m.push_back(rec.kick_height_m - rec.slice_centre_m[s]);
  o.slice_dissipated_fraction.assign(nsl, kNaN);
  o.slice_pulse_duration_s.assign(nsl, kNaN);
  const double thickness = nslices >= 2 ? rec.slice_centre_m[1] - rec.slice_centre_m[0] : kNaN;
  int later_events = 0;
  bool tracking = false;
  double t_prev = 0, speed_prev = 0, centre_prev = 0;
  std::vector<double> v(ns);
  for (int s = nslices - 1; s >= 0 && ns >= 3; --s) {
    for (std::size_t k = 0; k < ns; ++k) v[k] = rec.slice_energy_j[k * nslices + s];
    std::size_t at = largest(v);
    std::pair<double, double> peak = peak_at(rec.time_s, v, at, how);
    if (tracking) {
      const double pace = (centre_prev - rec.slice_centre_m[s]) / speed_prev;  // this slice's share of the time
      const double early = t_prev - kEarliest * pace, late = t_prev + kMaxSlowdown * pace;
      if (!(peak.first > early && peak.first < late)) {
        at = largest_local_maximum(rec.time_s, v, early, late, how);
        if (at == v.size()) break;
        peak = peak_at(rec.time_s, v, at, how);
        ++later_events;
      }
    }
    const auto [t, e] = peak;
    o.slice_peak_energy_j[static_cast<std::size_t>(s)] = e;
    if (!(std::isfinite(t) && t > 0)) {
      if (tracking) break;  // the track ran into the record's end
      continue;             // above the track: the kicked slice, peaking at the kick
    }
    o.slice_arrival_time_s[static_cast<std::size_t>(s)] = t;
    tracking = true;
    t_prev = t;
    centre_prev = rec.slice_centre_m[s];
    speed_prev = (rec.kick_height_m - centre_prev) / t;
    // The pulse's duration: the full width at half maximum of the slice's
    // energy around this peak. A slice of thickness h sees a pulse of duration
    // tau smeared over its transit time h / c: for a Gaussian pulse and a box
    // window the variances add, FWHM^2 = tau^2 + (2.3548^2 / 12) (h / c)^2.
    const double half = 0.5 * e;
    const double rise = crossing_time(rec.time_s, v, at, -1, half, v[at]);
    const double fall = crossing_time(rec.time_s, v, at, +1, half, v[at]);
    const double fwhm = fall - rise, transit = thickness / speed_prev;
    const double tau2 = fwhm * fwhm - (2.3548 * 2.3548 / 12.0) * transit * transit;
    if (std::isfinite(tau2) && tau2 > 0) o.slice_pulse_duration_s[static_cast<std::size_t>(s)] = std::sqrt(tau2);
  }
  o.arrival_slice = std::min(1, nslices - 1);
  o.arrival_time_s = o.slice_arrival_time_s[static_cast<std::size_t>(o.arrival_slice)];
  o.travel_distance_m = rec.kick_height_m - rec.slice_centre_m[o.arrival_slice];
  o.arrived = std::isfinite(o.arrival_time_s) && o.arrival_time_s > 0;
  if (!o.arrived)
    o.note = "the kinetic-energy pulse was not followed to the second slice from the bottom within the record (" +
             std::to_string(rec.time_s.empty() ? 0.0 : rec.time_s.back()) +
             " s): a slice on the way has no maximum between half the pulse's pace before the slice above's and "
             "three times it after; no arrival time or wave speed is given";
  else if (later_events > 0)
    o.note = std::to_string(later_events) +
             " slice(s) saw a larger kinetic energy after the direct pulse (a reflection or energy the column "
             "released); their peak is the direct pulse's maximum";
  o.wave_speed_m_s = o.arrived ? o.travel_distance_m / o.arrival_time_s : kNaN;

  if (!rec.container_stress_pa.empty()) {
    const std::vector<double> szz = rec.container_vertical_stress_pa();
    const Rise vertical = rise_at(rec.time_s, szz, o.arrived ? o.arrival_time_s : kNaN);
    o.pressure_before_pa = szz.front();
    o.pressure_rise_pa = vertical.rise;
    o.pressure_rise_stderr_pa = vertical.stderr_;
  }
  if (!rec.container_pressure_pa.empty()) {
    const Rise mean = rise_at(rec.time_s, rec.container_pressure_pa, o.arrived ? o.arrival_time_s : kNaN);
    o.mean_pressure_before_pa = rec.container_pressure_pa.front();
    o.mean_pressure_rise_pa = mean.rise;
    o.mean_pressure_rise_stderr_pa = mean.stderr_;
  }
  o.bottom_arrival_time_s = o.slice_arrival_time_s.front();
  if (!std::isfinite(o.bottom_arrival_time_s) && o.arrived && nslices >= 2 && o.arrival_slice == 1) {
    // The floor merges the incident and reflected pulses in the bottom slice
    // (no maximum in its window): the pulse reaches it one slice spacing after
    // the measuring slice, at the wave speed.
    o.bottom_arrival_time_s = o.arrival_time_s + thickness / o.wave_speed_m_s;
    o.bottom_arrival_extrapolated = true;
  }
  const double t_bottom = std::isfinite(o.bottom_arrival_time_s) ? o.bottom_arrival_time_s : kNaN;
  const bool ledger = rec.kick_energy_j > 0 && rec.dissipated_j.size() == ns;
  o.dissipated_fraction =
      std::isfinite(t_bottom) && ledger ? interpolate(rec.time_s, rec.dissipated_j, t_bottom) / rec.kick_energy_j : kNaN;
  o.overburden_work_fraction = std::isfinite(t_bottom) && rec.kick_energy_j > 0 && rec.overburden_work_j.size() == ns
                                   ? interpolate(rec.time_s, rec.overburden_work_j, t_bottom) / rec.kick_energy_j
                                   : kNaN;
  // E_wave(z) / E_kick = 1 - (energy dissipated by the time the peak passes z)
  // / E_kick: the study's attenuation data (docs/method.md, eq. 5).
  for (std::size_t s = 0; s < nsl && ledger; ++s) {
    const double t = o.slice_arrival_time_s[s];
    if (std::isfinite(t)) o.slice_dissipated_fraction[s] = interpolate(rec.time_s, rec.dissipated_j, t) / rec.kick_energy_j;
  }
  if (o.bottom_arrival_extrapolated && nsl > 0) o.slice_dissipated_fraction[0] = o.dissipated_fraction;
  // The pulse's duration over the slices below the kick (the kicked slice has
  // no peak time) and above the floor, whose reflection widens it.
  std::vector<double> taus;
  for (std::size_t s = 1; s < nsl; ++s)
    if (std::isfinite(o.slice_pulse_duration_s[s])) taus.push_back(o.slice_pulse_duration_s[s]);
  // The median and its standard error from the median absolute deviation
  // (sigma = 1.4826 MAD for a normal spread, stderr of a median = 1.2533 sigma
  // / sqrt(n)): the slice next to the floor, where the reflection follows the
  // pulse closely, can read several times longer than the rest.
  o.pulse_duration_s = o.pulse_duration_stderr_s = o.pulse_length_m = kNaN;
  if (!taus.empty()) {
    const auto median = [](std::vector<double> x) {
      std::sort(x.begin(), x.end());
      const std::size_t m = x.size() / 2;
      return x.size() % 2 ? x[m] : 0.5 * (x[m - 1] + x[m]);
    };
    o.pulse_duration_s = median(taus);
    std::vector<double> dev;
    for (double x : taus) dev.push_back(std::fabs(x - o.pulse_duration_s));
    const double n = static_cast<double>(taus.size());
    o.pulse_duration_stderr_s = taus.size() >= 3 ? 1.2533 * 1.4826 * median(dev) / std::sqrt(n) : kNaN;
    o.pulse_length_m = o.wave_speed_m_s * o.pulse_duration_s;
  }
  for (double r : rec.budget_residual_j)
    o.energy_budget_error = std::max(o.energy_budget_error, std::fabs(r) / rec.kick_energy_j);
  return o;
}

}  // namespace regoseis::column
