#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "common/format.hpp"
#include "mission/mission_parts.hpp"

namespace regoseis::mission {

const char* regime_name(Regime r) {
  switch (r) {
    case Regime::Seismic: return "seismic";
    case Regime::Excavation: return "excavation";
    case Regime::Outside: return "outside";
  }
  return "";
}

void assess_regimes(MissionResult& out, const Propagation& p) {
  const double rs = out.source.radius_m;
  const double c_source = out.source.wave_speed_m_s;
  // The event: a source zone comparable to the body is beyond a point source
  // in a half-space (DART on Dimorphos reshaped the whole body).
  if (out.body && rs > kOutsideSourceFraction * out.body->radius_m) {
    out.regime = Regime::Outside;
    out.regime_warnings.push_back(
        "the source zone (R_s = " + distance_words(rs) + ") spans " + text::general(rs / out.body->radius_m, 2) +
        " of the body's radius (" + distance_words(out.body->radius_m) + ", more than " +
        format_value(kOutsideSourceFraction) +
        "): the point-source crater and the half-space spreading of this model do not hold for an event that "
        "reshapes the body, so every figure below, the far side's included, is outside its regime");
  }
  for (const PropagationRow& row : out.rows) {
    Regime r = out.regime;
    if (r != Regime::Outside) {
      const double c = std::isfinite(row.wave_speed_m_s) ? row.wave_speed_m_s : c_source;
      if (row.inside_source_radius || (std::isfinite(c) && row.ground_speed_m_s[1] > c)) r = Regime::Excavation;
      else r = Regime::Seismic;
    }
    out.row_regimes.push_back(r);
  }
  if (out.regime != Regime::Outside && std::isfinite(c_source) && c_source > 0) {
    const auto x = p.falls_below(c_source);
    if (x.kind == Propagation::Crossing::Found)
      out.regime_warnings.push_back(
          "out to " + distance_words(x.distance_m) + " the predicted ground speed exceeds the wave speed (" +
          speed_words(c_source) + "): that is the crater's excavation flow or a shock, not a seismic wave, and "
          "the table's figures there are marked excavation");
    else if (x.kind == Propagation::Crossing::BeyondReach)
      out.regime_warnings.push_back("the predicted ground speed exceeds the wave speed (" + speed_words(c_source) +
                                    ") all the way: no part of the path is in the seismic regime");
  }
  if (out.body && !(out.effective_gravity_m_s2 > 0))
    out.regime_warnings.push_back(
        "at latitude " + format_value(out.event.latitude_deg) + " deg the spin's centrifugal acceleration (" +
        format_value(out.body->gravity_m_s2 - out.effective_gravity_m_s2) + " m/s^2) outruns gravity (" +
        format_value(out.body->gravity_m_s2) +
        " m/s^2): loose material there is not held down, and the gravity-based thresholds are left out");
}

namespace {

std::string bound_words(Observation::Bound b) {
  switch (b) {
    case Observation::Bound::About: return "about";
    case Observation::Bound::AtMost: return "at most";
    case Observation::Bound::AtLeast: return "at least";
  }
  return "";
}

// The criterion (docs/validation.md, "Criteria"): the observation has its
// own scatter, taken as a factor 1.5 either way.
constexpr double kObservationFactor = 1.5;

bool within(const Observation& o, double lo, double hi) {
  switch (o.bound) {
    case Observation::Bound::About: return o.distance_m >= lo / kObservationFactor && o.distance_m <= hi * kObservationFactor;
    case Observation::Bound::AtMost: return lo <= kObservationFactor * o.distance_m;
    case Observation::Bound::AtLeast: return hi >= o.distance_m / kObservationFactor;
  }
  return false;
}

double crossing_distance(const Propagation::CrossingResult& c, const MissionResult& out) {
  switch (c.kind) {
    case Propagation::Crossing::Found: return c.distance_m;
    case Propagation::Crossing::InsideSource: return out.source.radius_m;
    case Propagation::Crossing::BeyondReach: return out.reach_m;
  }
  return 0;
}

}  // namespace

std::vector<ObservationResult> compare_observations(const std::vector<Observation>& obs, const MissionResult& out,
                                                    const Propagation& p) {
  std::vector<ObservationResult> results;
  for (const Observation& o : obs) {
    ObservationResult r;
    r.observation = o;
    const std::string observed = "Observation (" + o.source + "): " + o.description;
    switch (o.compare) {
      case Observation::Compare::Regime:
        r.predicted = std::string("regime ") + regime_name(out.regime);
        r.agrees = r.central_agrees = o.regime == regime_name(out.regime);
        break;
      case Observation::Compare::DecayExponent: {
        const double r1 = std::max(o.from_m, out.source.radius_m), r2 = o.to_m;
        if (!(r2 > r1) || r2 > out.reach_m) {
          r.comparable = false;
          r.predicted = "the distances lie inside the source radius or beyond the path";
          break;
        }
        for (Band b : {Band::Low, Band::Central, Band::High}) {
          const std::size_t k = static_cast<std::size_t>(b);
          r.predicted_m[k] = (p.ln_ground_speed(r2, b) - p.ln_ground_speed(r1, b)) / std::log(r2 / r1);
        }
        const double lo = std::min(r.predicted_m[0], r.predicted_m[2]), hi = std::max(r.predicted_m[0], r.predicted_m[2]);
        r.predicted = "a decay v ~ R^" + format_value(r.predicted_m[1]) + " from " + distance_words(r1) + " to " +
                      distance_words(r2) + " (band R^" + format_value(lo) + " to R^" + format_value(hi) + ")";
        r.agrees = o.exponent >= lo - kExponentTolerance && o.exponent <= hi + kExponentTolerance;
        r.central_agrees = std::fabs(o.exponent - r.predicted_m[1]) <= kExponentTolerance;
        break;
      }
      case Observation::Compare::CraterRadius:
        if (!out.source.crater) {
          r.comparable = false;
          r.predicted = "no crater estimate (the scenario names no crater material)";
          break;
        }
        r.predicted_m.fill(out.source.crater->radius_m);
        r.predicted = "a crater radius of " + distance_words(out.source.crater->radius_m) + " (" +
                      out.source.crater->regime_words + ")";
        r.agrees = r.central_agrees = within(o, out.source.crater->radius_m, out.source.crater->radius_m);
        break;
      case Observation::Compare::Threshold: {
        const ThresholdResult* t = nullptr;
        for (const ThresholdResult& tr : out.threshold_results)
          if (tr.threshold.kind == o.threshold &&
              (o.size_m == 0 || std::fabs(tr.threshold.size_m - o.size_m) <= 1e-9 * o.size_m))
            t = &tr;
        if (!t) {
          r.comparable = false;
          r.predicted = std::string("no ") + threshold_kind_name(o.threshold) + " threshold in this scenario";
          break;
        }
        for (std::size_t k = 0; k < 3; ++k) r.predicted_m[k] = crossing_distance(t->crossing[k], out);
        const double lo = std::min(r.predicted_m[0], r.predicted_m[2]), hi = std::max(r.predicted_m[0], r.predicted_m[2]);
        r.predicted = "above " + t->threshold.label + " out to " + distance_words(r.predicted_m[1]) + " (band " +
                      distance_words(lo) + " to " + distance_words(hi) + ")";
        r.agrees = within(o, lo, hi);
        r.central_agrees = within(o, r.predicted_m[1], r.predicted_m[1]);
        break;
      }
    }
    // A band as wide as the seismic efficiency's agrees with much; say when
    // only its edge does.
    const std::string verdict = !r.agrees         ? "DISAGREES"
                                : r.central_agrees ? "agrees"
                                                   : "agrees within the band only (the central estimate does not)";
    if (!r.comparable)
      r.sentence = observed + ": not comparable, " + r.predicted;
    else if (o.compare == Observation::Compare::Regime)
      r.sentence = observed + "; the model finds " + r.predicted + ": " + verdict;
    else if (o.compare == Observation::Compare::DecayExponent)
      r.sentence = observed + " (v ~ R^" + format_value(o.exponent) + "); predicted " + r.predicted + ": " + verdict;
    else
      r.sentence = observed + " (" + bound_words(o.bound) + " " + distance_words(o.distance_m) + "); predicted " +
                   r.predicted + ": " + verdict;
    results.push_back(r);
  }
  return results;
}

}  // namespace regoseis::mission
