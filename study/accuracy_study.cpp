#include "study/accuracy_study.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "column/experiment.hpp"
#include "column/scene_reader.hpp"
#include "common/errors.hpp"
#include "common/physical_ranges.hpp"
#include "io/file_kind.hpp"

namespace regoseis::study {

namespace fs = std::filesystem;

namespace {

constexpr Knob kKnobs[] = {Knob::time_step_fraction, Knob::skin, Knob::sample_interval, Knob::cells_across,
                           Knob::settle_tolerance};

// The largest knob list and the largest study a file may ask for (a hostile
// file of a few lines could otherwise plan millions of column runs).
constexpr std::size_t kMaxValues = 32;
constexpr std::size_t kMaxRuns = 10000;

io::Bounds bounds_of(Knob k) {
  switch (k) {
    case Knob::time_step_fraction: return io::half_open(0, 0.2, "-");
    case Knob::skin: return io::half_open(0, 0.1, "m");
    case Knob::sample_interval: return io::half_open(0, 0.01, "s");
    case Knob::cells_across: return io::closed(3, 100, "-");
    case Knob::settle_tolerance: return io::closed(1e-3, 1e3, "-");
  }
  return io::positive("-");
}

// The converged end of a knob when the file names none: the finest step, probe
// clock and tolerance, the widest cell, the largest skin (the skin changes no
// physics, only how often the list is rebuilt; the largest lists every pair the
// others do).
double finest(Knob k, const std::vector<double>& v) {
  return k == Knob::cells_across || k == Knob::skin ? v.back() : v.front();
}

double mean_diameter_m(const column::PackingSpec& p) {
  return 0.5 * (p.smallest_diameter_m() + p.largest_diameter_m());
}

// Two settings are the same when they differ by less than this (a knob's
// default may be written with fewer digits than the scene computes it).
bool same_setting(double a, double b) { return std::fabs(a - b) <= 1e-6 * std::max(std::fabs(a), std::fabs(b)); }

}  // namespace

const char* knob_name(Knob k) {
  switch (k) {
    case Knob::time_step_fraction: return "time_step_fraction";
    case Knob::skin: return "skin_m";
    case Knob::sample_interval: return "sample_interval_s";
    case Knob::cells_across: return "cells_across";
    case Knob::settle_tolerance: return "settle_tolerance_factor";
  }
  return "?";
}

const char* knob_unit(Knob k) {
  switch (k) {
    case Knob::skin: return "m";
    case Knob::sample_interval: return "s";
    default: return "-";
  }
}

bool is_packing_knob(Knob k) { return k == Knob::cells_across || k == Knob::settle_tolerance; }

double default_value(const column::ColumnScene& scene, Knob k) {
  switch (k) {
    case Knob::time_step_fraction: return scene.numerics.time_step_fraction;
    case Knob::skin: return scene.numerics.skin_m;
    case Knob::sample_interval: return scene.protocol.sample_interval_s;
    case Knob::cells_across: return column::cell_width_m(scene) / mean_diameter_m(scene.packing);
    case Knob::settle_tolerance: return 1.0;
  }
  return 0;
}

column::ColumnScene with_knob(const column::ColumnScene& scene, Knob k, double value) {
  column::ColumnScene s = scene;
  if (is_packing_knob(k) && s.packing.kind == column::PackingKind::file)
    throw ConfigError(std::string("knobs.") + knob_name(k), "a scene that builds and settles its packing (rcp or hcp)",
                      "a given packing (packing.kind = \"file\")");
  switch (k) {
    case Knob::time_step_fraction: s.numerics.time_step_fraction = value; break;
    case Knob::skin: s.numerics.skin_m = value; break;
    case Knob::sample_interval: s.protocol.sample_interval_s = value; break;
    case Knob::cells_across: {
      column::PackingSpec& p = s.packing;
      if (p.kind == column::PackingKind::hcp) {
        if (value != std::round(value))
          throw ConfigError("knobs.cells_across", "whole numbers of lattice sites for a crystal", format_value(value));
        // Rows of a triangular layer are d sqrt(3)/2 apart: the even row count
        // nearest a square cell.
        p.sites_x = static_cast<int>(value);
        p.sites_y = std::max(2, 2 * static_cast<int>(std::lround(value / std::sqrt(3.0))));
      } else {
        // The square cell's side grows as the square root of the grain count
        // at a fixed height and packing fraction.
        const double ratio = value / default_value(scene, Knob::cells_across);
        p.grains = static_cast<int>(std::lround(p.grains * ratio * ratio));
      }
      break;
    }
    case Knob::settle_tolerance: {
      column::ProtocolSpec& q = s.protocol;
      q.steady_kinetic_fraction *= value;
      q.steady_piston_speed_m_s *= value;
      q.steady_wall_force_tolerance *= value;
      q.steady_unbalanced_force_ratio *= value;
      break;
    }
  }
  s.validate();
  return s;
}

AccuracyStudy read_accuracy_study(const std::string& path) {
  return parse_accuracy_study(io::TomlDocument::parse_file(path));
}

AccuracyStudy parse_accuracy_study(const io::TomlDocument& doc) {
  AccuracyStudy s;
  s.source_file = doc.path();
  s.source_text = doc.text();
  s.name = fs::path(doc.path()).stem().string();
  const fs::path folder = fs::path(doc.path()).parent_path();
  try {
    io::TomlTable root = doc.root();
    s.name = root.string_or("name", s.name);
    io::TomlTable st = root.table("study");
    for (const std::string& rel : st.string_array("scenes")) {
      const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : folder / rel;
      std::error_code ec;
      if (!fs::exists(p, ec))
        throw st.error("scenes", "scene files that exist (relative to the study's folder)", "\"" + rel + "\"");
      io::require_input_file(p.string(), "'" + st.dotted("scenes") + "' at " + st.location("scenes").to_string());
      s.scenes.push_back(column::read_scene(p.string()));
    }
    s.pressures_pa = st.number_array("pressures_pa", io::within(physical::kOverburden));
    s.kicks_m_s = st.number_array("kick_speeds_m_s", io::within(physical::kKickSpeed));
    st.finish();

    io::TomlTable knobs = root.table("knobs");
    for (Knob k : kKnobs) {
      auto t = knobs.optional_table(knob_name(k));
      if (!t) continue;
      KnobSweep ks;
      ks.knob = k;
      ks.values = t->number_array("values", bounds_of(k));
      std::sort(ks.values.begin(), ks.values.end());
      if (ks.values.size() > kMaxValues)
        throw t->error("values", "at most " + std::to_string(kMaxValues) + " settings", std::to_string(ks.values.size()));
      if (std::adjacent_find(ks.values.begin(), ks.values.end()) != ks.values.end())
        throw t->error("values", "distinct settings", "a setting listed twice");
      ks.reference = t->number_or("reference", finest(k, ks.values), bounds_of(k));
      if (std::find(ks.values.begin(), ks.values.end(), ks.reference) == ks.values.end())
        throw t->error("reference", "one of the listed values", format_value(ks.reference));
      t->finish();
      s.knobs.push_back(ks);
    }
    if (s.knobs.empty()) throw knobs.error("time_step_fraction", "at least one knob table", "none");
    knobs.finish();

    // Protocol lengths for every scene (as in a sweep file), e.g. a shorter wait.
    if (auto ov = root.optional_table("protocol")) column::read_protocol_lengths(*ov, s.scenes);
    root.finish();
    if (count_runs(s) > kMaxRuns)
      throw ConfigError("study.kick_speeds_m_s", "at most " + std::to_string(kMaxRuns) + " runs",
                        std::to_string(count_runs(s)) + " runs");
    // Every setting must make a valid scene, checked before anything runs.
    for (const auto& scene : s.scenes)
      for (double p : s.pressures_pa)
        for (double v : s.kicks_m_s) {
          column::ColumnScene c = scene;
          c.protocol.overburden_pa = p;
          c.protocol.kick_speed_m_s = v;
          for (const KnobSweep& ks : s.knobs)
            for (double x : ks.values) {
              try {
                (void)with_knob(c, ks.knob, x);
              } catch (const ConfigError& e) {
                throw ConfigError(std::string("knobs.") + knob_name(ks.knob) + ".values", e.expected(),
                                  format_value(x) + " (" + e.key() + " of scene " + scene.name + ": " + e.found() + ")");
              }
            }
        }
  } catch (const ConfigError& e) {
    throw doc.locate(e);
  }
  return s;
}

namespace {
// A knob's settings as run for one scene: the listed values and the scene's own
// (the default), added when the list does not hold it.
std::vector<double> settings_for(const KnobSweep& ks, const column::ColumnScene& scene) {
  std::vector<double> v = ks.values;
  const double d = default_value(scene, ks.knob);
  if (std::none_of(v.begin(), v.end(), [&](double x) { return same_setting(x, d); })) {
    v.push_back(d);
    std::sort(v.begin(), v.end());
  }
  return v;
}
}  // namespace

std::size_t count_runs(const AccuracyStudy& s) {
  std::size_t per_case = 0;
  for (const auto& scene : s.scenes)
    for (const KnobSweep& ks : s.knobs) per_case += settings_for(ks, scene).size();
  return per_case * s.pressures_pa.size() * s.kicks_m_s.size();
}

std::vector<AccuracyRow> run_accuracy_study(const AccuracyStudy& s, const StudyOptions& o) {
  const column::Experiment exp({o.cache_dir, o.use_cache, o.column_progress, o.control});
  StudyProgress progress;
  progress.total = count_runs(s);
  auto report = [&](const std::string& what) {
    progress.current = what;
    if (o.progress) o.progress(progress);
  };
  // A packing settles once per setting and is shared by the kicks: from the
  // packing cache, or settled here (and stored).
  auto settle = [&](const column::ColumnScene& scene) {
    report(scene.name + " at " + format_value(scene.protocol.overburden_pa) + " Pa: " +
           (exp.has_cached(scene) ? "packing from the cache" : "settling"));
    return exp.settle(scene).column;
  };

  std::vector<AccuracyRow> rows;
  for (const column::ColumnScene& scene0 : s.scenes)
    for (double pressure : s.pressures_pa) {
      column::ColumnScene base = scene0;
      base.protocol.overburden_pa = pressure;
      const column::SettledColumn settled = settle(base);
      std::map<std::pair<int, double>, column::SettledColumn> variants;  // packing knob settings
      for (double kick : s.kicks_m_s) {
        column::ColumnScene sc = base;
        sc.protocol.kick_speed_m_s = kick;
        for (const KnobSweep& ks : s.knobs) {
          const std::size_t first = rows.size();
          for (double value : settings_for(ks, sc)) {
            const column::ColumnScene v = with_knob(sc, ks.knob, value);
            const bool is_default = same_setting(value, default_value(sc, ks.knob));
            const column::SettledColumn* from = &settled;
            if (is_packing_knob(ks.knob) && !is_default) {
              const auto key = std::make_pair(static_cast<int>(ks.knob), value);
              auto it = variants.find(key);
              if (it == variants.end()) it = variants.emplace(key, settle(v)).first;
              from = &it->second;
            }
            report(sc.name + " " + format_value(pressure) + " Pa " + format_value(kick) + " m/s: " +
                   knob_name(ks.knob) + " = " + format_value(value));
            const column::WaveRun wave = exp.wave(v, *from);
            const column::WaveRecord& rec = wave.record;
            ++progress.done;
            for (const column::PeakLocation how : {column::PeakLocation::interpolated, column::PeakLocation::largest_sample}) {
              if (how == column::PeakLocation::largest_sample && ks.knob != Knob::sample_interval) break;
              const column::Observables ob =
                  how == column::PeakLocation::interpolated ? wave.observables : column::compute_observables(rec, how);
              AccuracyRow r;
              r.scene = sc.name;
              r.packing = column::packing_kind_name(sc.packing.kind);
              r.overburden_pa = pressure;
              r.kick_m_s = kick;
              r.knob = ks.knob;
              r.value = value;
              r.interpolated = how == column::PeakLocation::interpolated;
              r.is_reference = same_setting(value, ks.reference) && r.interpolated;
              r.is_default = is_default && r.interpolated;
              r.grains = static_cast<int>(from->state.particles.size());
              r.arrived = ob.arrived;
              r.steady = from->report.steady;
              r.jammed = from->report.jammed;
              r.wave_speed_m_s = ob.wave_speed_m_s;
              r.arrival_time_s = ob.arrival_time_s;
              r.energy_budget_error = ob.energy_budget_error;
              r.time_step_s = rec.time_step_s;
              r.wave_wall_s = rec.wall_time_s;
              r.settle_wall_s = from->settle_wall_time_s;
              r.cost_s = r.wave_wall_s + (is_packing_knob(ks.knob) ? r.settle_wall_s : 0.0);
              rows.push_back(r);
            }
          }
          // Deviations from this knob's converged setting.
          const auto ref = std::find_if(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.end(),
                                        [](const AccuracyRow& r) { return r.is_reference; });
          const double v_ref = ref != rows.end() && ref->arrived ? ref->wave_speed_m_s : std::nan("");
          for (std::size_t k = first; k < rows.size(); ++k)
            rows[k].deviation = rows[k].arrived ? rows[k].wave_speed_m_s / v_ref - 1 : std::nan("");
        }
      }
    }
  return rows;
}

std::vector<DefaultsSummary> summarize_defaults(const std::vector<AccuracyRow>& rows) {
  std::vector<DefaultsSummary> out;
  for (const AccuracyRow& r : rows) {
    if (!r.is_default) continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const DefaultsSummary& d) {
      return d.scene == r.scene && d.overburden_pa == r.overburden_pa && d.kick_m_s == r.kick_m_s;
    });
    if (it == out.end()) {
      DefaultsSummary d;
      d.scene = r.scene;
      d.packing = r.packing;
      d.overburden_pa = r.overburden_pa;
      d.kick_m_s = r.kick_m_s;
      d.worst_deviation = -1;
      out.push_back(d);
      it = out.end() - 1;
    }
    // A deviation that could not be measured (no arrival) counts as the worst.
    const double dev = std::isfinite(r.deviation) ? std::fabs(r.deviation) : INFINITY;
    if (dev > it->worst_deviation) {
      it->worst_deviation = dev;
      it->worst_knob = r.knob;
    }
    it->total_deviation += std::isfinite(r.deviation) ? std::fabs(r.deviation) : INFINITY;
    if (r.knob == Knob::time_step_fraction || it->wave_wall_s == 0) {
      it->wave_wall_s = r.wave_wall_s;
      it->settle_wall_s = r.settle_wall_s;
    }
  }
  return out;
}

}  // namespace regoseis::study
