// The machine formats of a mission report: CSV and JSON (docs/mission.md, "Output").
#include "mission/report.hpp"
#include "mission/report_words.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "common/csv.hpp"
#include "common/errors.hpp"
#include "common/format.hpp"
#include "common/printable.hpp"
#include "common/provenance.hpp"

namespace regoseis::mission {

using namespace report_words;

namespace report_words {

// ------------------------------------------------------------------ csv

std::string render_csv(const MissionResult& r) {
  std::string o;
  // Provenance first, as '#' comment lines (readers skip them: docs/mission.md);
  // every one a single line, whatever the scenario's text holds.
  for (const auto& [k, v] : provenance(r)) o += csv::comment(k + ": " + v);
  if (!r.is_table) {
    o += csv::comment("event: " + event_words(r));
    if (r.body) o += csv::comment("body: " + body_words(*r.body));
  }
  for (const auto& [k, v] : source_lines(r)) o += csv::comment("source " + k + ": " + v);
  o += csv::comment("pressure: " + pressure_words(r)) + csv::comment(std::string("regime: ") + regime_name(r.regime));
  for (const auto& w : r.regime_warnings) o += csv::comment("regime warning: " + w);
  if (!r.is_table) {
    for (const ThresholdResult& t : r.threshold_results)
      o += csv::comment("threshold: " + t.threshold.label + " = " + csv_number(t.threshold.speed_m_s) +
                        " m/s, falls below at " + crossing_words(t.central(), r));
    if (r.far_side) o += csv::comment("far side: " + far_side_words(r));
    for (const ObservationResult& ob : r.observations) o += csv::comment("observation: " + ob.sentence);
    o += csv::comment("verdict: " + r.verdict);
  }
  o += csv::row(csv_columns());
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    const PropagationRow& row = r.rows[k];
    o += csv::row({csv_number(row.distance_m), row.inside_source_radius ? "true" : "false",
                   csv_number(row.energy_factor[1]), csv_number(row.ln_energy_factor[1] / kLn10),
                   csv_number(row.ground_speed_m_s[0]), csv_number(row.ground_speed_m_s[1]),
                   csv_number(row.ground_speed_m_s[2]), csv_number(row.energy_factor_constant_a),
                   csv_number(row.ground_speed_constant_a_m_s), csv_number(row.pressure_pa),
                   csv_number(row.wave_speed_m_s), csv_number(row.arrival_time_s),
                   csv_number(row.inside_source_radius ? std::nan("") : row.ln_ground_speed[1] / kLn10),
                   k < r.row_regimes.size() ? regime_name(r.row_regimes[k]) : ""});
  }
  return o;
}

}  // namespace report_words

namespace {

json::Value num_or_null(double x) { return std::isfinite(x) ? json::Value(x) : json::Value(); }

json::Value row_json(const PropagationRow& row, Regime regime) {
  json::Value j = json::Value::object();
  j["distance_m"] = row.distance_m;
  j["inside_source_radius"] = row.inside_source_radius;
  j["energy_factor"] = num_or_null(row.energy_factor[1]);
  j["log10_energy_factor"] = num_or_null(row.ln_energy_factor[1] / kLn10);
  j["energy_factor_low"] = num_or_null(row.energy_factor[0]);
  j["energy_factor_high"] = num_or_null(row.energy_factor[2]);
  j["ground_speed_low_m_s"] = num_or_null(row.ground_speed_m_s[0]);
  j["ground_speed_m_s"] = num_or_null(row.ground_speed_m_s[1]);
  j["ground_speed_high_m_s"] = num_or_null(row.ground_speed_m_s[2]);
  j["energy_factor_constant_a"] = num_or_null(row.energy_factor_constant_a);
  j["ground_speed_constant_a_m_s"] = num_or_null(row.ground_speed_constant_a_m_s);
  j["pressure_pa"] = num_or_null(row.pressure_pa);
  j["wave_speed_m_s"] = num_or_null(row.wave_speed_m_s);
  j["arrival_time_s"] = num_or_null(row.arrival_time_s);
  // Small speeds in logarithms too: far from the source they underflow to 0.
  j["log10_ground_speed"] = num_or_null(row.inside_source_radius ? std::nan("") : row.ln_ground_speed[1] / kLn10);
  j["log10_ground_speed_low"] = num_or_null(row.inside_source_radius ? std::nan("") : row.ln_ground_speed[0] / kLn10);
  j["log10_ground_speed_high"] = num_or_null(row.inside_source_radius ? std::nan("") : row.ln_ground_speed[2] / kLn10);
  j["regime"] = regime_name(regime);
  return j;
}

}  // namespace

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> cols = {
      "distance_m", "inside_source_radius", "energy_factor", "log10_energy_factor",
      "ground_speed_low_m_s", "ground_speed_m_s", "ground_speed_high_m_s", "energy_factor_constant_a",
      "ground_speed_constant_a_m_s", "pressure_pa", "wave_speed_m_s", "arrival_time_s", "log10_ground_speed",
      "regime"};
  return cols;
}

json::Value to_json(const MissionResult& r) {
  json::Value j = json::Value::object();
  const BuildInfo b = build_info();
  j["regoseis"]["version"] = b.version;
  j["regoseis"]["git_commit"] = b.git_commit;
  j["kind"] = r.is_table ? "table" : "mission";
  j["name"] = r.name;
  j["scenario_file"] = r.is_table ? json::Value() : json::Value(r.scenario_file);
  json::Value& e = j["event"];
  e["description"] = r.event.description;
  if (!r.is_table) {
    e["mass_kg"] = r.event.mass_kg;
    e["kinetic_energy_j"] = r.event.kinetic_energy_j();
  }
  e["speed_m_s"] = r.event.speed_m_s;
  e["source_radius_m"] = r.event.source_radius_m;
  e["source_radius_note"] = r.event.source_radius_note;
  if (r.body) {
    json::Value& bj = j["body"];
    bj["name"] = r.body->name;
    bj["mass_kg"] = r.body->mass_kg;
    bj["radius_m"] = r.body->radius_m;
    bj["bulk_density_kg_m3"] = r.body->bulk_density_kg_m3;
    bj["stated_density_kg_m3"] = r.body->stated_density_kg_m3 ? json::Value(*r.body->stated_density_kg_m3) : json::Value();
    bj["gravity_m_s2"] = r.body->gravity_m_s2;
    bj["escape_speed_m_s"] = r.body->escape_speed_m_s;
  }
  json::Value& pj = j["pressure"];
  pj["description"] = pressure_words(r);
  pj["model"] = r.is_table ? "constant"
                           : (r.pressure_model.kind == PressureModel::Kind::Sphere ? "sphere" : "near_surface");
  if (!r.is_table) pj["depth_m"] = r.pressure_model.depth_m;
  j["reach_m"] = r.reach_m;

  json::Value& c = j["calibration"];
  c["requested"] = r.calibration.requested;
  c["origin"] = r.calibration.origin;
  c["note"] = r.calibration.note;
  c["fell_back_to_round_law"] = r.calibration.fell_back_to_round_law;
  c["source"] = r.calibration.laws.source;
  c["provenance"] = r.calibration.laws.provenance;
  c["round_law"] = r.calibration.laws.round_law;
  c["packing"] = r.packing;
  c["attenuation_law"] = r.attenuation_law;
  c["wave_speed_law"] = r.wave_speed_law;
  c["validity"] = r.validity;
  json::Value ex = json::Value::array();
  for (const auto& n : r.extrapolation) ex.push_back(n);
  c["extrapolation"] = ex;
  c["ln_a_at_source"] = r.ln_a_source;
  c["sigma_ln_a_at_source"] = r.sigma_source;
  c["model"] = model_words(r);

  json::Value& sj = j["source"];
  const SourceDescription& sd = r.source;
  sj["model"] = source_model_name(sd.model);
  sj["radius_m"] = sd.radius_m;
  sj["radius_origin"] = sd.radius_origin;
  if (sd.crater) {
    sj["crater_radius_m"] = sd.crater->radius_m;
    sj["crater_regime"] = sd.crater->gravity_regime ? "gravity" : "strength";
    sj["crater_regime_words"] = sd.crater->regime_words;
    sj["crater_pi2"] = sd.crater->pi2;
  } else {
    sj["crater_radius_m"] = json::Value();
  }
  sj["wave_speed_m_s"] = num_or_null(sd.wave_speed_m_s);
  sj["wave_speed_origin"] = sd.wave_speed_origin;
  sj["pulse_duration_s"] = num_or_null(sd.pulse_duration_s);
  sj["pulse_length_m"] = num_or_null(sd.pulse_length_m);
  sj["pulse_origin"] = sd.pulse_origin;
  if (sd.model == SourceModel::SeismicEnergy) {
    sj["seismic_energy_j"] = sd.seismic_energy_j[1];
    sj["seismic_energy_low_j"] = sd.seismic_energy_j[0];
    sj["seismic_energy_high_j"] = sd.seismic_energy_j[2];
    sj["density_kg_m3"] = sd.density_kg_m3;
    sj["density_origin"] = sd.density_origin;
    sj["ground_speed_at_source_m_s"] = sd.propagation.seismic->speed_m_s[1];
    sj["ground_speed_at_source_low_m_s"] = sd.propagation.seismic->speed_m_s[0];
    sj["ground_speed_at_source_high_m_s"] = sd.propagation.seismic->speed_m_s[2];
  }
  j["effective_gravity_m_s2"] = r.body ? json::Value(r.effective_gravity_m_s2) : json::Value();
  j["regime"] = regime_name(r.regime);
  json::Value rw = json::Value::array();
  for (const auto& w : r.regime_warnings) rw.push_back(w);
  j["regime_warnings"] = rw;
  json::Value fw = json::Value::array();
  for (const auto& w : r.fit_warnings) fw.push_back(w);
  j["fit_warnings"] = fw;
  json::Value rows = json::Value::array();
  for (std::size_t k = 0; k < r.rows.size(); ++k)
    rows.push_back(row_json(r.rows[k], k < r.row_regimes.size() ? r.row_regimes[k] : Regime::Seismic));
  j["rows"] = rows;

  if (!r.is_table) {
    json::Value th = json::Value::array();
    for (const ThresholdResult& t : r.threshold_results) {
      json::Value tj = json::Value::object();
      tj["label"] = t.threshold.label;
      tj["kind"] = threshold_kind(t.threshold.kind);
      tj["speed_m_s"] = t.threshold.speed_m_s;
      tj["result"] = crossing_kind(t.central());
      const auto d = [](const Propagation::CrossingResult& x) {
        return x.kind == Propagation::Crossing::Found ? json::Value(x.distance_m) : json::Value();
      };
      tj["distance_m"] = d(t.central());
      tj["distance_low_m"] = d(t.crossing[0]);
      tj["distance_high_m"] = d(t.crossing[2]);
      tj["result_low"] = crossing_kind(t.crossing[0]);
      tj["result_high"] = crossing_kind(t.crossing[2]);
      tj["size_m"] = t.threshold.size_m > 0 ? json::Value(t.threshold.size_m) : json::Value();
      tj["criterion"] = t.threshold.why;
      th.push_back(tj);
    }
    j["thresholds"] = th;
    json::Value obs = json::Value::array();
    for (const ObservationResult& ob : r.observations) {
      json::Value oj = json::Value::object();
      oj["description"] = ob.observation.description;
      oj["source"] = ob.observation.source;
      const bool decay = ob.observation.compare == Observation::Compare::DecayExponent;
      const bool distance = !decay && ob.observation.compare != Observation::Compare::Regime;
      oj["observed_distance_m"] = distance ? json::Value(ob.observation.distance_m) : json::Value();
      oj["observed_exponent"] = decay ? json::Value(ob.observation.exponent) : json::Value();
      oj["predicted_exponent"] = decay && ob.comparable ? json::Value(ob.predicted_m[1]) : json::Value();
      oj["comparable"] = ob.comparable;
      oj["predicted"] = ob.predicted;
      oj["predicted_distance_m"] = ob.comparable && distance ? json::Value(ob.predicted_m[1]) : json::Value();
      oj["predicted_distance_low_m"] = ob.comparable && distance ? json::Value(ob.predicted_m[0]) : json::Value();
      oj["predicted_distance_high_m"] = ob.comparable && distance ? json::Value(ob.predicted_m[2]) : json::Value();
      oj["agrees"] = ob.agrees;
      oj["central_agrees"] = ob.central_agrees;
      oj["sentence"] = ob.sentence;
      obs.push_back(oj);
    }
    j["observations"] = obs;
    if (r.far_side) {
      json::Value& f = j["far_side"];
      f["distance_m"] = r.far_side->distance_m;
      f["ground_speed_m_s"] = r.far_side->ground_speed_m_s[1];
      f["log10_ground_speed"] = r.far_side->ln_ground_speed[1] / kLn10;
      json::Value ex2 = json::Value::array();
      for (std::size_t k = 0; k < r.thresholds.size(); ++k) {
        json::Value x = json::Value::object();
        x["label"] = r.thresholds[k].label;
        x["exceeded"] = static_cast<bool>(r.far_side->exceeds[k]);
        ex2.push_back(x);
      }
      f["thresholds"] = ex2;
    } else {
      j["far_side"] = json::Value();
    }
    j["verdict"] = r.verdict;
    j["summary"] = r.summary;
    json::Value& cv = j["curve"];
    std::vector<double> d, lo, ce, hi, l10;
    for (const PropagationRow& row : r.curve) {
      d.push_back(row.distance_m);
      lo.push_back(row.ground_speed_m_s[0]);
      ce.push_back(row.ground_speed_m_s[1]);
      hi.push_back(row.ground_speed_m_s[2]);
      l10.push_back(row.ln_ground_speed[1] / kLn10);
    }
    cv["distance_m"] = json::Value(d);
    cv["ground_speed_low_m_s"] = json::Value(lo);
    cv["ground_speed_m_s"] = json::Value(ce);
    cv["ground_speed_high_m_s"] = json::Value(hi);
    cv["log10_ground_speed"] = json::Value(l10);
  }
  return j;
}

}  // namespace regoseis::mission
