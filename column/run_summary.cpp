// What `regoseis simulate` prints about one column run: the settled packing
// (its phases and network), the wave and its observables, and where the run
// came from, as a summary for people or as JSON.
#include "column/run_summary.hpp"

#include <fmt/printf.h>

#include <cmath>
#include <sstream>

#include "column/snapshots.hpp"
#include "common/provenance.hpp"

namespace regoseis::column {

namespace {

// printf-style specs for the summary's numbers, into strings that grow (common/format's {fmt}).
std::string fmt(double v, const char* spec = "%.4g") { return fmt::sprintf(spec, v); }

}  // namespace

json::Value run_summary_json(const RunSummary& run) {
  const ColumnScene& scene = run.scene;
  const SettledColumn& settled = run.packing.column;
  const WaveRecord& rec = run.wave.record;
  const Observables& obs = run.wave.observables;
  const PackingReport& r = settled.report;
  const std::size_t grains = settled.state.particles.size();
  json::Value d = json::Value::object();
  d["scene"] = run.scene_path;
  d["packing"] = packing_kind_name(scene.packing.kind);
  if (scene.packing.kind == PackingKind::file) d["packing_file"] = scene.packing.file;
  if (!run.exported_packing.empty()) d["exported_packing"] = run.exported_packing;
  d["grains"] = static_cast<long>(grains);
  d["overburden_pa"] = scene.protocol.overburden_pa;
  d["kick_speed_m_s"] = scene.protocol.kick_speed_m_s;
  d["wave_speed_m_s"] = obs.wave_speed_m_s;
  d["arrival_time_s"] = obs.arrival_time_s;
  d["travel_distance_m"] = obs.travel_distance_m;
  d["pressure_rise_pa"] = obs.pressure_rise_pa;
  d["pressure_before_pa"] = obs.pressure_before_pa;
  d["dissipated_fraction"] = obs.dissipated_fraction;
  d["slice_arrival_time_s"] = json::Value(obs.slice_arrival_time_s);
  d["slice_peak_energy_j"] = json::Value(obs.slice_peak_energy_j);
  d["slice_centre_m"] = json::Value(rec.slice_centre_m);
  d["energy_budget_error"] = obs.energy_budget_error;
  d["kick_energy_j"] = rec.kick_energy_j;
  d["arrived"] = obs.arrived;
  if (!obs.note.empty()) d["note"] = obs.note;
  d["time_step_s"] = rec.time_step_s;
  d["wall_time_s"] = run.wall_time_s;
  d["wave_wall_time_s"] = rec.wall_time_s;
  d["settle_wall_time_s"] = run.packing.from_cache ? 0.0 : settled.settle_wall_time_s;
  // The settling's phase log, as the text summary prints it; empty for a
  // packing from the cache, which keeps the state, not the log.
  d["settle_steps"] = static_cast<long>(settled.settle_steps);
  json::Value phases = json::Value::array();
  for (const auto& ph : settled.phases) {
    json::Value e = json::Value::object();
    e["phase"] = phase_name(ph.phase);
    e["simulated_s"] = ph.simulated_s;
    e["steps"] = static_cast<long>(ph.steps);
    e["wall_s"] = ph.wall_s;
    e["kinetic_energy_j"] = ph.kinetic_energy_j;
    e["coordination"] = ph.coordination;
    e["top_pressure_pa"] = ph.top_pressure_pa;
    e["bottom_pressure_pa"] = ph.bottom_pressure_pa;
    phases.push_back(std::move(e));
  }
  d["settle_phases"] = phases;
  json::Value pk = json::Value::object();
  pk["from_cache"] = run.packing.from_cache;
  pk["key"] = run.provenance.packing_key;
  pk["coordination"] = r.coordination;
  pk["packing_fraction"] = r.packing_fraction;
  pk["height_m"] = r.height_m;
  pk["top_pressure_pa"] = r.top_pressure_pa;
  pk["bottom_pressure_pa"] = r.bottom_pressure_pa;
  if (std::isfinite(r.unbalanced_force_ratio)) pk["unbalanced_force_ratio"] = r.unbalanced_force_ratio;
  if (std::isfinite(r.sliding_contact_fraction)) {
    pk["mean_friction_mobilisation"] = r.mean_friction_mobilisation;
    pk["sliding_contact_fraction"] = r.sliding_contact_fraction;
  }
  pk["jammed"] = r.jammed;
  pk["steady"] = r.steady;
  pk["vertical_stress_profile_pa"] = json::Value(r.slice_vertical_stress_pa);
  if (!r.diagnosis.empty()) pk["diagnosis"] = r.diagnosis;
  d["settled_packing"] = pk;
  json::Value pv = json::Value::object();
  pv["version"] = run.provenance.version;
  pv["git_commit"] = run.provenance.git_commit;
  pv["date"] = run.provenance.date;
  pv["threads"] = run.provenance.threads;
  pv["seed"] = static_cast<long>(scene.packing.seed);
  d["provenance"] = pv;
  if (!run.output.empty()) d["output"] = run.output;
  return d;
}

std::string run_summary_text(const RunSummary& run) {
  const ColumnScene& scene = run.scene;
  const SettledColumn& settled = run.packing.column;
  const WaveRecord& rec = run.wave.record;
  const Observables& obs = run.wave.observables;
  const PackingReport& r = settled.report;
  const std::size_t grains = settled.state.particles.size();
  std::ostringstream s;
  s << "regoseis simulate: " << run.scene_path << " (" << packing_kind_name(scene.packing.kind)
    << ", " << grains << " grains), overburden " << fmt(scene.protocol.overburden_pa) << " Pa, kick "
    << fmt(scene.protocol.kick_speed_m_s) << " m/s\n";
  s << "  made by " << version_line() << ", " << run.provenance.threads << " thread(s), seed " << scene.packing.seed << "\n";
  if (scene.packing.kind == PackingKind::file)
    s << "Packing   given: " << scene.packing.file << " (walls fixed at z = " << fmt(scene.packing.bottom_wall_z_m, "%.6g")
      << " and " << fmt(scene.packing.top_wall_z_m, "%.6g") << " m; not settled)\n";
  else
    s << "Packing   " << (run.packing.from_cache ? "from the cache (key " + run.provenance.packing_key + ")"
                                     : "settled in " + fmt(settled.settle_wall_time_s, "%.1f") + " s (" +
                                           std::to_string(settled.settle_steps) + " steps)")
      << "\n";
  for (const auto& ph : settled.phases)
    s << "  " << phase_name(ph.phase) << ": " << fmt(ph.simulated_s, "%.4g") << " s simulated, " << ph.steps
      << " steps, " << fmt(ph.wall_s, "%.1f") << " s; then kinetic " << fmt(ph.kinetic_energy_j, "%.3g")
      << " J, coordination " << fmt(ph.coordination, "%.2f") << ", top " << fmt(ph.top_pressure_pa, "%.3g")
      << " Pa, bottom " << fmt(ph.bottom_pressure_pa, "%.3g") << " Pa\n";
  s << "  coordination " << fmt(r.coordination, "%.2f") << " (load-bearing grains " << fmt(r.coordination_nonrattler, "%.2f")
    << ", rattlers " << fmt(100 * r.rattler_fraction, "%.1f") << "%), packing fraction " << fmt(r.packing_fraction, "%.3f")
    << ", height " << fmt(r.height_m, "%.3f") << " m\n";
  if (std::isfinite(r.unbalanced_force_ratio))
    s << "  unbalanced force " << fmt(r.unbalanced_force_ratio, "%.3g")
      << " of the mean contact force (0 in static equilibrium)\n";
  if (std::isfinite(r.sliding_contact_fraction))
    s << "  friction mobilised: mean |f_t| / (mu f_n) " << fmt(r.mean_friction_mobilisation, "%.3f") << ", "
      << fmt(100 * r.sliding_contact_fraction, "%.1f") << "% of contacts at the Coulomb limit\n";
  s << "  wall pressures: top " << fmt(r.top_pressure_pa) << " Pa, bottom " << fmt(r.bottom_pressure_pa) << " Pa; "
    << (r.jammed ? "jammed" : "NOT JAMMED") << ", " << (r.steady ? "steady" : "NOT STEADY") << "\n";
  if (!r.diagnosis.empty()) s << "  warning: " << r.diagnosis << "\n";
  s << "  vertical stress by slice [Pa], bottom first:";
  for (double v : r.slice_vertical_stress_pa) s << ' ' << fmt(v, "%.3g");
  s << "\nWave      time step " << fmt(rec.time_step_s, "%.3g") << " s, " << rec.steps << " steps, "
    << fmt(rec.wall_time_s, "%.2f") << " s; " << rec.kicked_grains << " grains kicked, "
    << fmt(rec.kick_energy_j, "%.3g") << " J\n";
  if (obs.arrived) {
    s << "  arrival at slice " << obs.arrival_slice + 1 << " from the bottom (centre "
      << fmt(rec.slice_centre_m[obs.arrival_slice], "%.3f") << " m): " << fmt(1e3 * obs.arrival_time_s, "%.4f")
      << " ms after the kick\n";
    s << "  wave speed " << fmt(obs.wave_speed_m_s, "%.4g") << " m/s over " << fmt(obs.travel_distance_m, "%.3f")
      << " m (kicked grains' mean centre to that slice's centre)\n";
    s << "  pressure rise at arrival " << fmt(obs.pressure_rise_pa) << " Pa (container sigma_zz, from "
      << fmt(obs.pressure_before_pa) << " Pa)\n";
  } else {
    s << "  no arrival: " << obs.note << "\n";
  }
  if (std::isfinite(obs.dissipated_fraction))
    s << "  dissipated when the peak reaches the bottom: " << fmt(100 * obs.dissipated_fraction, "%.1f")
      << "% of the kick energy\n";
  s << "  energy budget closes to " << fmt(100 * obs.energy_budget_error, "%.3f") << "% of the kick energy\n";
  s << "  slice peak times [ms], bottom first:";
  for (double t : obs.slice_arrival_time_s) s << ' ' << (std::isfinite(t) ? fmt(1e3 * t, "%.3f") : std::string("-"));
  s << "\n";
  if (!run.output.empty()) s << "Output    " << run.output << "\n";
  if (!run.exported_packing.empty()) s << "Packing   written to " << run.exported_packing << " (LAMMPS data file)\n";
  if (!run.snapshots_path.empty())
    s << "Snapshots " << run.snapshot_frames << " frames in " << run.snapshots_path << " (open "
      << SnapshotWriter::xdmf_path_for(run.snapshots_path) << " in ParaView)\n";
  s << "Wall time " << fmt(run.wall_time_s, "%.1f") << " s\n";
  return s.str();
}

}  // namespace regoseis::column
