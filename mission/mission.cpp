#include "mission/mission.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.hpp"
#include "mission/mission_parts.hpp"

namespace regoseis::mission {

namespace {



// Log-spaced sampling of [r0, r1] for plots (the tables keep the user's distances).
std::vector<double> log_samples(double r0, double r1, int n) {
  std::vector<double> r;
  if (!(r1 > r0)) return {r0};
  const double l0 = std::log(r0), l1 = std::log(r1);
  for (int k = 0; k < n; ++k) r.push_back(std::exp(l0 + (l1 - l0) * k / (n - 1)));
  r.back() = r1;
  return r;
}

const laws::PackingLaws& packing_of(const laws::Calibration& cal, const std::string& name) {
  return cal.packing(name);  // ConfigError on key "packing" naming the packings present
}

}  // namespace

Body validate_mission_input(const MissionInput& in) {
  require_positive(in.event.mass_kg, "event.mass_kg", "kg");
  require_positive(in.event.speed_m_s, "event.speed_m_s", "m/s");
  require_positive(in.event.source_radius_m, "event.source_radius_m", "m");
  require_positive(in.pressure.depth_m, "pressure.depth_m", "m");
  validate_distances(in.distances_m, "distances");
  if (in.thresholds.grain_diameter_m) require_positive(*in.thresholds.grain_diameter_m, "thresholds.grain_diameter_m", "m");
  for (double v : in.thresholds.user_speeds_m_s) require_positive(v, "thresholds.user_speeds_m_s", "m/s");
  if (in.far_side_distance_m) require_positive(*in.far_side_distance_m, "far_side.distance_m", "m");
  for (double d : in.thresholds.boulder_sizes_m) require_positive(d, "thresholds.boulder_sizes_m", "m");
  if (in.thresholds.displacement_m) require_positive(*in.thresholds.displacement_m, "thresholds.displacement_m", "m");
  const double mu = in.thresholds.friction_coefficient;
  if (!(std::isfinite(mu) && mu > 0 && mu <= 2))
    throw ConfigError("thresholds.friction_coefficient", "a friction coefficient in (0, 2] [-]", format_value(mu));
  const double lat = in.event.latitude_deg;
  if (!(std::isfinite(lat) && std::fabs(lat) <= 90))
    throw ConfigError("event.latitude_deg", "a latitude in [-90, 90] [deg]", format_value(lat));
  const SeismicEfficiency& eta = in.source.efficiency;
  if (!(eta.low > 0 && eta.low <= eta.central && eta.central <= eta.high && eta.high < 1))
    throw ConfigError("source.seismic_efficiency",
                      "0 < seismic_efficiency_low <= seismic_efficiency <= seismic_efficiency_high < 1 [-]",
                      format_value(eta.low) + ", " + format_value(eta.central) + ", " + format_value(eta.high));
  for (const Observation& o : in.observations) {
    if (o.compare == Observation::Compare::DecayExponent) {
      require_positive(o.from_m, "observations.distances_m", "m");
      if (!(o.to_m > o.from_m))
        throw ConfigError("observations.distances_m", "two distances, the second farther [m]",
                          format_value(o.from_m) + ", " + format_value(o.to_m));
    } else if (o.compare != Observation::Compare::Regime) {
      require_positive(o.distance_m, "observations.distance_m", "m");
    }
  }

  const Body b = derive_body(in.body);
  const double reach = farthest_distance_m(b, in.pressure);
  const std::string path_words = in.pressure.kind == PressureModel::Kind::Sphere
                                     ? "the body's diameter 2 R (the path runs through the centre)"
                                     : "half the circumference pi R (the path runs along the surface)";
  if (in.pressure.kind == PressureModel::Kind::NearSurface && in.pressure.depth_m >= b.radius_m)
    throw ConfigError("pressure.depth_m", "a depth below the body's radius " + distance_words(b.radius_m),
                      format_value(in.pressure.depth_m) + " m");
  if (in.event.source_radius_m >= reach)
    throw ConfigError("event.source_radius_m", "a source radius below " + distance_words(reach) + ", " + path_words,
                      format_value(in.event.source_radius_m) + " m");
  for (double r : in.distances_m)
    if (r > reach * (1 + 1e-12))
      throw ConfigError("distances", "distances up to " + distance_words(reach) + ", " + path_words,
                        format_value(r) + " m");
  if (in.far_side_distance_m && *in.far_side_distance_m > reach * (1 + 1e-12))
    throw ConfigError("far_side.distance_m", "a distance up to " + distance_words(reach) + ", " + path_words,
                      format_value(*in.far_side_distance_m) + " m");
  return b;
}

MissionResult run_mission(const MissionInput& in, const LoadedCalibration& calibration) {
  MissionResult out;
  out.name = in.name;
  out.event = in.event;
  out.body = validate_mission_input(in);
  const Body& body = *out.body;
  out.effective_gravity_m_s2 = body.effective_gravity_m_s2(in.event.latitude_deg);
  // Spin faster than the breakup rate at the event's latitude flings loose
  // ground off: no overburden, no threshold, no crater scaling make sense.
  if (!(out.effective_gravity_m_s2 > 0))
    throw ConfigError("body.spin_period_h",
                      "a spin slower than the body's breakup at latitude " + format_value(in.event.latitude_deg) +
                          " deg (effective gravity > 0; gravity " + format_value(body.gravity_m_s2) + " m/s^2)",
                      "an effective gravity of " + format_value(out.effective_gravity_m_s2) + " m/s^2");
  out.pressure_model = in.pressure;
  out.pressure = path_pressure(body, in.pressure, out.effective_gravity_m_s2);
  out.reach_m = farthest_distance_m(body, in.pressure);
  out.packing = in.packing;
  out.calibration = calibration;
  const laws::PackingLaws& L = packing_of(calibration.laws, in.packing);
  out.source = describe_source(in.event, in.source, body, out.effective_gravity_m_s2, out.pressure, L);
  out.event.source_radius_m = out.source.radius_m;
  out.event.source_radius_note = out.source.radius_origin;
  if (out.source.radius_m >= out.reach_m)
    throw ConfigError("event.source_radius_m", "a source radius below the path's length " + distance_words(out.reach_m),
                      format_value(out.source.radius_m) + " m (" + out.source.radius_origin + ")");
  describe_applied_laws(out, L);

  const Propagation p(L, out.source.propagation, out.pressure, out.reach_m, in.options);
  out.ln_a_source = p.ln_a_source();
  out.sigma_source = p.sigma_source();
  out.closed_form = p.closed_form();
  out.has_wave_speed = p.has_wave_speed();
  out.rows = p.rows(in.distances_m);
  out.curve = p.rows(log_samples(out.source.radius_m, out.reach_m, 160));

  out.thresholds = build_thresholds(
      in.thresholds, {body.escape_speed_m_s, out.effective_gravity_m_s2, out.source.pulse_duration_s});
  for (const Threshold& t : out.thresholds) out.threshold_results.push_back(evaluate_threshold(p, t));
  if (in.far_side_distance_m) out.far_side = evaluate_far_side(p, *in.far_side_distance_m, out.thresholds);
  out.extrapolation = extrapolation_notes(calibration.laws, L, p);
  out.fit_warnings = fit_warnings(calibration.laws, L, out.source.model);
  assess_regimes(out, p);
  out.observations = compare_observations(in.observations, out, p);
  out.verdict = verdict_text(in.name, p, out.threshold_results, out.far_side, out.thresholds);
  if (out.regime == Regime::Outside)
    out.verdict = in.name + ": outside the seismic regime (" + out.regime_warnings.front() + "). " + out.verdict;
  for (const ObservationResult& o : out.observations) out.verdict += " " + o.sentence + ".";

  // One line for `mission --all`.
  std::string s = in.name + ": " + source_model_name(out.source.model) + " source, v0 " +
                  speed_words(in.event.speed_m_s) + ", R_s " + distance_words(out.source.radius_m);
  if (out.regime == Regime::Outside) s += ", OUTSIDE the seismic regime";
  for (const ThresholdResult& r : out.threshold_results) {
    s += "; " + std::string(threshold_kind_name(r.threshold.kind)) + " " + speed_words(r.threshold.speed_m_s) + " ";
    switch (r.central().kind) {
      case Propagation::Crossing::Found: s += "to " + distance_words(r.central().distance_m); break;
      case Propagation::Crossing::InsideSource: s += "inside source radius"; break;
      case Propagation::Crossing::BeyondReach: s += "beyond the body"; break;
    }
  }
  if (out.far_side) {
    bool any = false;
    for (bool e : out.far_side->exceeds) any = any || e;
    s += "; far side " + distance_words(out.far_side->distance_m) + (any ? " reached" : " not reached");
  }
  int agree = 0, central = 0, compared = 0;
  for (const ObservationResult& o : out.observations)
    if (o.comparable) {
      ++compared;
      agree += o.agrees;
      central += o.central_agrees;
    }
  if (compared > 0)
    s += "; observations: " + std::to_string(agree) + " of " + std::to_string(compared) + " agree (" +
         std::to_string(central) + " at the central estimate)";
  s += "; law: " + std::string(calibration.laws.round_law ? "study round law" : calibration.laws.source);
  if (calibration.fell_back_to_round_law) s += " (default: no shipped calibration yet)";
  out.summary = s;
  return out;
}

MissionResult run_table(const TableInput& in, const LoadedCalibration& calibration) {
  require_positive(in.speed_m_s, "--speed-m-s", "m/s");
  require_positive(in.source_radius_m, "--source-radius-m", "m");
  validate_distances(in.distances_m, "--distances-m");
  MissionResult out;
  out.is_table = true;
  out.name = "distance-velocity table";
  out.event.description = "impact";
  out.event.speed_m_s = in.speed_m_s;
  out.event.source_radius_m = in.source_radius_m;
  out.packing = in.packing;
  out.calibration = calibration;
  const laws::PackingLaws& L = [&]() -> const laws::PackingLaws& {
    try {
      return packing_of(calibration.laws, in.packing);
    } catch (const ConfigError& e) {
      throw ConfigError("--packing", e.expected(), e.found());
    }
  }();
  out.source.model = SourceModel::Study;
  out.source.radius_m = in.source_radius_m;
  out.source.radius_origin = "as given (--source-radius-m)";
  out.source.wave_speed_m_s = std::numeric_limits<double>::quiet_NaN();
  out.source.pulse_duration_s = std::numeric_limits<double>::quiet_NaN();
  out.source.propagation = Source{in.speed_m_s, in.source_radius_m, std::nullopt};
  describe_applied_laws(out, L);
  const bool needs_pressure =
      !calibration.laws.round_law &&
      (L.attenuation.coefficients[2] != 0.0 || L.attenuation.covariance[8] != 0.0 || L.wave_speed.has_value());
  if (in.pressure_pa) require_positive(*in.pressure_pa, "--pressure-pa", "Pa");
  if (needs_pressure && !in.pressure_pa)
    throw ConfigError("--pressure-pa", "the pressure the wave travels at [Pa] (this calibration depends on it)",
                      "no --pressure-pa");
  out.pressure.kind = PathPressure::Kind::Constant;
  out.pressure.constant_pa = in.pressure_pa.value_or(1.0);  // unused by the law when not given
  out.pressure_given = in.pressure_pa.has_value();
  out.reach_m = std::max(in.source_radius_m, *std::max_element(in.distances_m.begin(), in.distances_m.end()));
  const Propagation p(L, out.source.propagation, out.pressure, out.reach_m);
  out.ln_a_source = p.ln_a_source();
  out.sigma_source = p.sigma_source();
  out.closed_form = p.closed_form();
  out.has_wave_speed = p.has_wave_speed();
  out.rows = p.rows(in.distances_m);
  if (!out.pressure_given)
    for (auto& row : out.rows) row.pressure_pa = std::numeric_limits<double>::quiet_NaN();  // none was stated
  out.extrapolation = extrapolation_notes(calibration.laws, L, p);
  out.fit_warnings = fit_warnings(calibration.laws, L, SourceModel::Study);
  assess_regimes(out, p);
  return out;
}

}  // namespace regoseis::mission
