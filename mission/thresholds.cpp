#include "mission/thresholds.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/format.hpp"

#include "common/errors.hpp"

namespace regoseis::mission {

const char* threshold_kind_name(Threshold::Kind k) {
  switch (k) {
    case Threshold::Kind::EscapeSpeed: return "escape_speed";
    case Threshold::Kind::GrainHop: return "grain_hop";
    case Threshold::Kind::Acceleration: return "acceleration";
    case Threshold::Kind::BoulderLift: return "boulder_lift";
    case Threshold::Kind::BoulderSlide: return "boulder_slide";
    case Threshold::Kind::Displacement: return "displacement";
    case Threshold::Kind::User: return "user";
  }
  return "";
}

std::vector<Threshold> build_thresholds(const ThresholdSpec& spec, const ThresholdSite& site) {
  std::vector<Threshold> out;
  const double g = site.effective_gravity_m_s2, tau = site.pulse_duration_s, mu = spec.friction_coefficient;
  const bool gravity = std::isfinite(g) && g > 0;
  const bool pulse = std::isfinite(tau) && tau > 0;
  const std::string g_words = "g_eff = " + format_value(g) + " m/s^2";
  const std::string onset = pulse ? "" : " (no pulse duration: the acceleration onset is not checked)";
  if (spec.escape_speed)
    out.push_back({Threshold::Kind::EscapeSpeed, site.escape_speed_m_s, "the escape speed", 0.0,
                   "v_esc = sqrt(2 G M / R) (no spin)"});
  if (spec.grain_diameter_m && gravity) {
    const double d = *spec.grain_diameter_m;
    out.push_back({Threshold::Kind::GrainHop, std::sqrt(2 * g * d),
                   "the one-grain hop speed of " + format_value(d * 1e3) + " mm grains", d,
                   "sqrt(2 g_eff d): a grain thrown up rises by its own diameter; " + g_words});
  }
  if (spec.acceleration && gravity && pulse)
    out.push_back({Threshold::Kind::Acceleration, g * tau / kPeakAccelerationFactor,
                   "the speed whose peak acceleration is g_eff", 0.0,
                   "k v / tau = g_eff with tau = " + format_value(tau) + " s: loose material leaves the ground; " +
                       g_words});
  for (double size : spec.boulder_sizes_m) {
    if (!gravity) break;
    const double lift = std::max(std::sqrt(2 * g * size), pulse ? g * tau / kPeakAccelerationFactor : 0.0);
    out.push_back({Threshold::Kind::BoulderLift, lift, "the speed that lifts a " + format_value(size) + " m boulder by its height",
                   size, "max(sqrt(2 g_eff D), g_eff tau / k)" + onset + "; " + g_words});
    const double slide = std::max(std::sqrt(2 * mu * g * size), pulse ? mu * g * tau / kPeakAccelerationFactor : 0.0);
    out.push_back({Threshold::Kind::BoulderSlide, slide,
                   "the speed that slides a " + format_value(size) + " m boulder by its length", size,
                   "max(sqrt(2 mu g_eff D), mu g_eff tau / k), mu = " + format_value(mu) + onset + "; " + g_words});
  }
  if (spec.displacement_m && gravity) {
    const double d = *spec.displacement_m;
    const double slide = std::max(std::sqrt(2 * mu * g * d), pulse ? mu * g * tau / kPeakAccelerationFactor : 0.0);
    out.push_back({Threshold::Kind::Displacement, slide, "the speed that slides a boulder by " + format_value(d) + " m", d,
                   "max(sqrt(2 mu g_eff delta), mu g_eff tau / k), mu = " + format_value(mu) + onset + "; " + g_words});
  }
  for (double v : spec.user_speeds_m_s) out.push_back({Threshold::Kind::User, v, speed_words(v), 0.0, "stated"});
  // Fastest first, so that the verdict reads outwards from the source.
  std::stable_sort(out.begin(), out.end(), [](const Threshold& a, const Threshold& b) { return a.speed_m_s > b.speed_m_s; });
  return out;
}

ThresholdResult evaluate_threshold(const Propagation& p, const Threshold& t) {
  ThresholdResult r;
  r.threshold = t;
  for (Band b : {Band::Low, Band::Central, Band::High})
    r.crossing[static_cast<std::size_t>(b)] = p.falls_below(t.speed_m_s, b);
  return r;
}

FarSideResult evaluate_far_side(const Propagation& p, double distance_m,
                                const std::vector<Threshold>& thresholds) {
  FarSideResult f;
  f.distance_m = distance_m;
  const double r = std::max(distance_m, p.source().radius_m);
  for (Band b : {Band::Low, Band::Central, Band::High}) {
    const std::size_t k = static_cast<std::size_t>(b);
    f.ln_ground_speed[k] = p.ln_ground_speed(r, b);
    f.ground_speed_m_s[k] = std::exp(f.ln_ground_speed[k]);
  }
  // Compare in logarithms: the far-side speed may underflow a double.
  const double ln_v = f.ln_ground_speed[1];
  for (const Threshold& t : thresholds) f.exceeds.push_back(ln_v > std::log(t.speed_m_s));
  return f;
}

std::string scientific_from_ln(double ln_x, int digits) {
  if (std::isnan(ln_x)) return "n/a";
  if (std::isinf(ln_x)) return ln_x < 0 ? "0" : "inf";
  const double l10 = ln_x / std::log(10.0);
  // Past a million decades the mantissa means nothing (and the exponent would
  // not fit an int): say how small, not what.
  if (l10 < -999999.0) return "<1e-999999";
  if (l10 > 999999.0) return ">1e+999999";
  double e = std::floor(l10);
  double m = std::pow(10.0, l10 - e);
  // Rounding the mantissa may carry (9.996 -> 10.0): renormalise.
  const double scale = std::pow(10.0, digits - 1);
  if (std::round(m * scale) / scale >= 10.0) {
    m /= 10.0;
    e += 1.0;
  }
  const int exponent = static_cast<int>(e);
  return text::fixed(m, digits - 1) + "e" + (exponent < 0 ? "-" : "+") + (std::abs(exponent) < 10 ? "0" : "") +
         std::to_string(std::abs(exponent));
}

std::string speed_words(double v) {
  if (!std::isfinite(v)) return "n/a";
  if (v >= 100) return text::fixed(v, 0) + " m/s";
  if (v >= 0.1) return text::general(v, 3) + " m/s";
  if (v >= 1e-4) return text::general(v * 1e3, 3) + " mm/s";
  return scientific_from_ln(std::log(v), 2) + " m/s";
}

std::string distance_words(double r) { return text::general(r, 3) + " m"; }

namespace {
std::string band_words(const ThresholdResult& r) {
  const auto& lo = r.crossing[0];
  const auto& hi = r.crossing[2];
  const auto& c = r.central();
  if (lo.kind == c.kind && hi.kind == c.kind &&
      (c.kind != Propagation::Crossing::Found || std::abs(hi.distance_m - lo.distance_m) <= 1e-9 * c.distance_m))
    return "";  // the band does not change the answer (e.g. the round law has no uncertainty)
  const auto one = [](const Propagation::CrossingResult& x) {
    switch (x.kind) {
      case Propagation::Crossing::Found: return distance_words(x.distance_m);
      case Propagation::Crossing::InsideSource: return std::string("inside the source radius");
      case Propagation::Crossing::BeyondReach: return std::string("beyond the body");
    }
    return std::string();
  };
  return " (band " + one(lo) + " to " + one(hi) + ")";
}
}  // namespace

std::string verdict_text(const std::string& event_name, const Propagation& p,
                         const std::vector<ThresholdResult>& results,
                         const std::optional<FarSideResult>& far_side,
                         const std::vector<Threshold>& thresholds) {
  std::string s = event_name + ": ";
  const std::string rs = distance_words(p.source().radius_m);
  const auto what = [](const Threshold& t) {
    return t.kind == Threshold::Kind::User ? t.label : t.label + " (" + speed_words(t.speed_m_s) + ")";
  };
  // Thresholds the ground is already below at the source radius, in one clause.
  std::string already;
  for (const ThresholdResult& r : results)
    if (r.central().kind == Propagation::Crossing::InsideSource)
      already += (already.empty() ? "" : ", ") + what(r.threshold) + band_words(r);
  std::vector<std::string> clauses;
  if (!already.empty())
    clauses.push_back("at the source radius (" + rs + ") the ground moves at " +
                      speed_words(std::exp(p.ln_ground_speed(p.source().radius_m))) + ", already below " + already);
  for (const ThresholdResult& r : results) {
    const Threshold& t = r.threshold;
    switch (r.central().kind) {
      case Propagation::Crossing::Found:
        clauses.push_back((t.kind == Threshold::Kind::User ? "below " + what(t) + " beyond "
                                                           : "above " + what(t) + " out to ") +
                          distance_words(r.central().distance_m) + band_words(r));
        break;
      case Propagation::Crossing::BeyondReach:
        clauses.push_back("still above " + what(t) + " at " + distance_words(p.reach_m()) +
                          ", the farthest point of the body on this path" + band_words(r));
        break;
      case Propagation::Crossing::InsideSource: break;
    }
  }
  for (std::size_t k = 0; k < clauses.size(); ++k) s += (k ? "; " : "") + clauses[k];
  if (results.empty()) s += "no thresholds asked for";
  s += ".";
  if (far_side) {
    const FarSideResult& f = *far_side;
    s += " At the far side (" + distance_words(f.distance_m) + ") the ground speed is " +
         scientific_from_ln(f.ln_ground_speed[1], 2) + " m/s";
    // Thresholds are sorted fastest first: the last exceeded and the first not
    // exceeded say it all.
    const auto words = [&](std::size_t k) {
      return thresholds[k].kind == Threshold::Kind::User
                 ? thresholds[k].label
                 : thresholds[k].label + " (" + speed_words(thresholds[k].speed_m_s) + ")";
    };
    std::optional<std::size_t> lowest_exceeded, highest_not;
    for (std::size_t k = 0; k < thresholds.size(); ++k) {
      if (f.exceeds[k]) lowest_exceeded = k;
      else if (!highest_not) highest_not = k;
    }
    if (thresholds.empty()) {
      s += ".";
    } else if (!lowest_exceeded) {
      s += ": the wave does not reach the far side above any threshold, the lowest being " +
           words(thresholds.size() - 1) + ".";
    } else if (!highest_not) {
      s += ": the wave still exceeds every threshold there, even " + words(*lowest_exceeded) + ".";
    } else {
      s += ": the wave reaches the far side above " + words(*lowest_exceeded) + " but not above " +
           words(*highest_not) + ".";
    }
  }
  return s;
}

}  // namespace regoseis::mission
