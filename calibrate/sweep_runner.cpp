#include "calibrate/sweep_runner.hpp"

#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>

#include "column/checkpoint_file.hpp"
#include "column/experiment.hpp"
#include "common/errors.hpp"

namespace regoseis::calibrate {

CaseResult case_result(const Sweep& s, const Case& c, const column::SettledColumn& settled,
                       const column::WaveRecord& rec, const column::Observables& o) {
  CaseResult r;
  r.packing = s.packings[c.packing];
  r.overburden_pa = s.pressures_pa[c.pressure];
  r.kick_speed_m_s = s.kicks[c.kick].speed_m_s;
  r.kick_label = s.kicks[c.kick].label;
  r.tensile_strength_pa = s.tensile_strengths_pa[c.strength];
  r.seed = c.seed;
  r.arrived = o.arrived;
  r.jammed = settled.report.jammed;
  r.steady = settled.report.steady;
  r.settle_diagnosis = settled.report.diagnosis;
  r.kinetic_energy_at_kick_j = settled.report.kinetic_energy_j;
  r.unbalanced_force_ratio = settled.report.unbalanced_force_ratio;
  r.wave_speed_m_s = o.wave_speed_m_s;
  r.arrival_time_s = o.arrival_time_s;
  r.travel_distance_m = o.travel_distance_m;
  r.pressure_before_pa = o.pressure_before_pa;
  r.pressure_rise_pa = o.pressure_rise_pa;
  r.pressure_rise_stderr_pa = o.pressure_rise_stderr_pa;
  r.mean_pressure_rise_pa = o.mean_pressure_rise_pa;
  r.mean_pressure_rise_stderr_pa = o.mean_pressure_rise_stderr_pa;
  r.dissipated_fraction = o.dissipated_fraction;
  r.bottom_arrival_extrapolated = o.bottom_arrival_extrapolated;
  r.energy_budget_error = o.energy_budget_error;
  r.overburden_work_fraction = o.overburden_work_fraction;
  r.kick_energy_j = rec.kick_energy_j;
  r.bulk_density_kg_m3 = settled.report.packing_fraction * s.scenes[c.packing].material.density_kg_m3;
  r.coordination = settled.report.coordination;
  r.pulse_duration_s = o.pulse_duration_s;
  r.pulse_duration_stderr_s = o.pulse_duration_stderr_s;
  r.pulse_length_m = o.pulse_length_m;
  r.slice_depth_m = o.slice_depth_m;
  r.slice_peak_energy_j = o.slice_peak_energy_j;
  r.slice_arrival_time_s = o.slice_arrival_time_s;
  r.slice_dissipated_fraction = o.slice_dissipated_fraction;
  r.slice_pulse_duration_s = o.slice_pulse_duration_s;
  r.wave_steps = rec.steps;
  r.grains = static_cast<std::int64_t>(settled.state.particles.size());
  r.wall_time_s = rec.wall_time_s;
  return r;
}

std::string settle_checkpoint_path(const CaseStore& store, const CaseGroup& group) {
  return (std::filesystem::path(store.dir()) / ("settling_" + group.cases.front().id + ".checkpoint.h5")).string();
}

namespace {

/// Settles a group's first packing (or finds it in the cache), continuing the
/// checkpoint a stopped run left, writing one on a stop and periodically.
column::Packing settle_with_checkpoints(const column::Experiment& exp, const column::ColumnScene& scene,
                                        const std::string& path, const SweepOptions& o) {
  std::optional<column::Checkpoint> resume;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    try {
      resume = column::read_checkpoint(path, scene);
    } catch (const IoError&) {
      // Written for another scene (the sweep file changed) or damaged: not
      // trusted; the settle starts afresh and replaces it.
    }
  }
  column::RunControl control;
  control.stop_requested = o.control.stop_requested;
  control.resume_hint = o.control.resume_hint;
  control.checkpoint_interval_s = o.checkpoint_interval_s > 0 ? o.checkpoint_interval_s : 1e300;
  control.save_checkpoint = [&](const column::Checkpoint& ck) { column::write_checkpoint(path, scene, ck); };
  return exp.settle(scene, control, resume ? &*resume : nullptr);
}

}  // namespace

std::size_t run_sweep(const Sweep& s, const CaseStore& store, const SweepOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<CaseGroup> groups = plan(s);
  std::vector<const CaseGroup*> mine;
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (static_cast<int>(g % static_cast<std::size_t>(o.ranks)) == o.rank) mine.push_back(&groups[g]);
  SweepProgress p;
  std::size_t to_run = 0;
  for (const CaseGroup* g : mine)
    for (const Case& c : g->cases) {
      ++p.total;
      if (!store.has(c.id)) ++to_run;
      else ++p.done;
    }
  const std::size_t already = p.done;
  auto report = [&](const std::string& what) {
    if (!o.progress) return;
    p.current = what;
    p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t ran = p.done - already;
    p.eta_s = ran > 0 ? p.wall_s / static_cast<double>(ran) * static_cast<double>(p.total - p.done) : -1;
    o.progress(p);
  };
  // The wave and a path step are stop-only: they rerun from their start.
  column::RunControl stop_only;
  stop_only.stop_requested = o.control.stop_requested;
  stop_only.resume_hint = o.control.resume_hint;
  const column::Experiment exp({o.cache_dir, o.use_cache, o.column_progress, stop_only});
  std::size_t ran = 0;
  for (const CaseGroup* g : mine) {
    bool todo = false;
    for (const Case& c : g->cases) todo = todo || !store.has(c.id);
    if (!todo) continue;
    std::optional<column::Packing> settled;
    std::size_t settled_pressure = SIZE_MAX;
    // The settle or path step this run made for the next stored case (none
    // when the packing came from the cache): its cost, counted once.
    std::int64_t pending_steps = 0;
    double pending_wall_s = 0;
    std::ostringstream history;  // the pressures a path packing went through
    for (const Case& c : g->cases) {
      const column::ColumnScene scene = scene_for(s, c);
      if (c.pressure != settled_pressure) {
        // A new pressure: settle from scratch (the first of a group), or step
        // the piston from the previous pressure along the path.
        const bool first = !settled.has_value();
        if (first) {
          const std::string ck_path = settle_checkpoint_path(store, *g);
          std::error_code ec;
          report(c.id + (std::filesystem::exists(ck_path, ec) ? ": settling (from its checkpoint)" : ": settling"));
          settled = settle_with_checkpoints(exp, scene, ck_path, o);
          // The settle is done (or was in the cache): its checkpoint has served.
          std::filesystem::remove(ck_path, ec);
        } else {
          history << (history.tellp() > 0 ? " " : "path ") << s.pressures_pa[settled_pressure];
          report(c.id + ": repressurizing");
          settled = exp.repressurize(scene, *settled, history.str());
        }
        pending_steps = settled->steps;
        pending_wall_s = settled->wall_s;
        settled_pressure = c.pressure;
      }
      if (store.has(c.id)) continue;
      report(c.id + ": wave");
      const column::WaveRun wave = exp.wave(scene, settled->column);
      StoredCase sc;
      sc.id = c.id;
      sc.result = case_result(s, c, settled->column, wave.record, wave.observables);
      sc.result.settle_steps = pending_steps;
      sc.result.settle_wall_time_s = pending_wall_s;
      pending_steps = 0;
      pending_wall_s = 0;
      sc.time_s = wave.record.time_s;
      sc.container_vertical_stress_pa = wave.record.container_vertical_stress_pa();
      store.put(sc);
      ++ran;
      ++p.done;
      report(c.id + ": done");
    }
  }
  return ran;
}

}  // namespace regoseis::calibrate
