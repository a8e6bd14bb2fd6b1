#include "column/run_writer.hpp"

#include "column/packing_cache.hpp"
#include "column/state_group.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::column {

void write_run_file(const std::string& path, const ColumnScene& scene, const SettledColumn& settled,
                    const WaveRecord& rec, const Observables& o, const RunProvenance& prov, bool overwrite) {
  io::H5Output out(path, io::Layout{kRunLayout, kRunLayoutVersion}, overwrite);
  io::H5Group root = out.root();
  io::H5Group pv = io::write_provenance(root, prov.version, prov.git_commit, prov.date, prov.threads);
  pv.attribute("time_step_s", rec.time_step_s);
  pv.attribute("seed", static_cast<std::int64_t>(scene.packing.seed));
  pv.attribute("packing_from_cache", static_cast<std::int64_t>(prov.packing_from_cache));
  pv.attribute("packing_key", prov.packing_key);

  io::H5Group sc = root.group("scene");
  sc.attribute("name", scene.name);
  sc.attribute("file", scene.source_file);
  sc.write_text("text", scene.source_text);
  sc.attribute("packing", packing_kind_name(scene.packing.kind));
  if (scene.packing.kind == PackingKind::file) {
    sc.attribute("packing_file", scene.packing.file);
    sc.attribute("packing_digest", scene.packing.data ? lammps_data_digest(*scene.packing.data) : std::string());
  }
  sc.attribute("overburden_pa", scene.protocol.overburden_pa);
  sc.attribute("kick_speed_m_s", scene.protocol.kick_speed_m_s);
  sc.attribute("tensile_strength_pa", scene.contact.tensile_strength_pa);
  sc.write_text("key_text", packing_key_text(scene));

  write_settled(root.group("settled_packing"), settled);

  io::H5Group ts = root.group("series");
  ts.write("time_s", rec.time_s);
  ts.write("slice_centre_m", rec.slice_centre_m);
  ts.write_matrix("slice_kinetic_energy_j", rec.time_s.size(), static_cast<std::size_t>(rec.slices), rec.slice_energy_j);
  if (!rec.container_stress_pa.empty()) {
    ts.write_matrix("container_stress_pa", rec.time_s.size(), 9, rec.container_stress_pa);
    ts.write("container_pressure_pa", rec.container_pressure_pa);
    ts.write_matrix("principal_stress_pa", rec.time_s.size(), 3, rec.principal_stress_pa);
    ts.write_matrix("slice_vertical_stress_pa", rec.time_s.size(), static_cast<std::size_t>(rec.slices),
                    rec.slice_vertical_stress_pa);
  }
  ts.write("piston_force_n", rec.piston_force_n);
  ts.write("dissipated_j", rec.dissipated_j);
  ts.write("overburden_work_j", rec.overburden_work_j);
  ts.write("energy_budget_residual_j", rec.budget_residual_j);
  ts.attribute("kick_energy_j", rec.kick_energy_j);
  ts.attribute("kicked_grains", static_cast<std::int64_t>(rec.kicked_grains));
  ts.attribute("kick_height_m", rec.kick_height_m);
  ts.attribute("steps", static_cast<std::int64_t>(rec.steps));
  ts.attribute("wall_time_s", rec.wall_time_s);

  io::H5Group ob = root.group("observables");
  ob.attribute("wave_speed_m_s", o.wave_speed_m_s);
  ob.attribute("arrival_time_s", o.arrival_time_s);
  ob.attribute("travel_distance_m", o.travel_distance_m);
  ob.attribute("arrival_slice", static_cast<std::int64_t>(o.arrival_slice));
  ob.attribute("pressure_before_pa", o.pressure_before_pa);
  ob.attribute("pressure_rise_pa", o.pressure_rise_pa);
  ob.attribute("bottom_arrival_time_s", o.bottom_arrival_time_s);
  ob.attribute("dissipated_fraction", o.dissipated_fraction);
  ob.attribute("energy_budget_error", o.energy_budget_error);
  ob.attribute("arrived", static_cast<std::int64_t>(o.arrived));
  ob.attribute("note", o.note);
  ob.write("slice_arrival_time_s", o.slice_arrival_time_s);
  ob.write("slice_peak_energy_j", o.slice_peak_energy_j);
  ob.write("slice_depth_m", o.slice_depth_m);
  out.commit();
}

}  // namespace regoseis::column
