#include "calibrate/calibration_file.hpp"

#include <sstream>

#include "calibrate/fit_file.hpp"
#include "calibrate/laws/law_file.hpp"
#include "common/errors.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::calibrate {

std::string CalibrationProvenance::line() const {
  std::ostringstream s;
  s << "regoseis " << version << " (commit " << git_commit << "), " << date << ", " << ranks << " rank(s) x "
    << threads << " thread(s)";
  if (wall_time_s > 0) s << ", sweep " << static_cast<long>(wall_time_s + 0.5) << " s";
  return s.str();
}

void write_calibration_file(const std::string& path, const Sweep& sweep, const std::vector<StoredCase>& cases,
                            const FitReport& fits, const laws::Calibration& laws_, const CalibrationProvenance& prov,
                            bool overwrite) {
  io::H5Output out(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion}, overwrite);
  io::H5Group root = out.root();
  io::H5Group pv = root.group("provenance");
  pv.attribute("version", prov.version);
  pv.attribute("git_commit", prov.git_commit);
  pv.attribute("date", prov.date);
  pv.attribute("ranks", static_cast<std::int64_t>(prov.ranks));
  pv.attribute("threads", static_cast<std::int64_t>(prov.threads));
  pv.attribute("sweep_wall_time_s", prov.wall_time_s);
  pv.attribute("line", prov.line());
  io::H5Group sw = root.group("sweep");
  sw.attribute("name", sweep.name);
  sw.attribute("file", sweep.source_file);
  sw.write_text("text", sweep.source_text);
  sw.write("pressures_pa", sweep.pressures_pa);
  io::H5Group cs = root.group("cases");
  cs.attribute("count", static_cast<std::int64_t>(cases.size()));
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const StoredCase& s = cases[k];
    const CaseResult& c = s.result;
    io::H5Group g = cs.group("case_" + std::to_string(k));
    g.attribute("id", s.id);
    g.attribute("packing", c.packing);
    g.attribute("overburden_pa", c.overburden_pa);
    g.attribute("kick_speed_m_s", c.kick_speed_m_s);
    g.attribute("kick_label", c.kick_label);
    g.attribute("tensile_strength_pa", c.tensile_strength_pa);
    g.attribute("seed", static_cast<std::int64_t>(c.seed));
    g.attribute("arrived", static_cast<std::int64_t>(c.arrived));
    g.attribute("jammed", static_cast<std::int64_t>(c.jammed));
    g.attribute("wave_speed_m_s", c.wave_speed_m_s);
    g.attribute("arrival_time_s", c.arrival_time_s);
    g.attribute("travel_distance_m", c.travel_distance_m);
    g.attribute("pressure_before_pa", c.pressure_before_pa);
    g.attribute("pressure_rise_pa", c.pressure_rise_pa);
    g.attribute("dissipated_fraction", c.dissipated_fraction);
    g.attribute("energy_budget_error", c.energy_budget_error);
    g.attribute("kick_energy_j", c.kick_energy_j);
    g.attribute("bulk_density_kg_m3", c.bulk_density_kg_m3);
    g.attribute("coordination", c.coordination);
    g.attribute("wall_time_s", c.wall_time_s);
    g.write("slice_depth_m", c.slice_depth_m);
    g.write("slice_peak_energy_j", c.slice_peak_energy_j);
    g.write("time_s", s.time_s);
    g.write("container_vertical_stress_pa", s.container_vertical_stress_pa);
  }
  write_fits(root, fits);
  laws::write_laws(root, laws_);
  out.commit();
}

CalibrationContents read_calibration_file(const std::string& path) {
  io::H5Input in(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion});
  const io::H5InGroup root = in.root();
  CalibrationContents out;
  for (const char* g : {"provenance", "sweep", "cases", "fits", "laws"})
    if (!root.has(g))
      throw IoError(path, std::string("the calibration has no /") + g + " group",
                    "It was not written by `regoseis calibrate`, or is damaged: regenerate it");
  out.provenance = root.group("provenance").attribute_string("line");
  out.sweep_text = root.group("sweep").text("text");
  const io::H5InGroup cs = root.group("cases");
  const auto n = cs.attribute_int("count");
  for (std::int64_t k = 0; k < n; ++k) {
    const io::H5InGroup g = cs.group("case_" + std::to_string(k));
    StoredCase s;
    s.id = g.attribute_string("id");
    CaseResult& c = s.result;
    c.packing = g.attribute_string("packing");
    c.overburden_pa = g.attribute_double("overburden_pa");
    c.kick_speed_m_s = g.attribute_double("kick_speed_m_s");
    c.kick_label = g.attribute_string("kick_label");
    c.tensile_strength_pa = g.attribute_double("tensile_strength_pa");
    c.seed = static_cast<std::uint64_t>(g.attribute_int("seed"));
    c.arrived = g.attribute_int("arrived") != 0;
    c.jammed = g.attribute_int("jammed") != 0;
    c.wave_speed_m_s = g.attribute_double("wave_speed_m_s");
    c.arrival_time_s = g.attribute_double("arrival_time_s");
    c.travel_distance_m = g.attribute_double("travel_distance_m");
    c.pressure_before_pa = g.attribute_double("pressure_before_pa");
    c.pressure_rise_pa = g.attribute_double("pressure_rise_pa");
    c.dissipated_fraction = g.attribute_double("dissipated_fraction");
    c.energy_budget_error = g.attribute_double("energy_budget_error");
    c.kick_energy_j = g.attribute_double("kick_energy_j");
    c.bulk_density_kg_m3 = g.attribute_double("bulk_density_kg_m3");
    c.coordination = g.attribute_double("coordination");
    c.wall_time_s = g.attribute_double("wall_time_s");
    c.slice_depth_m = g.doubles("slice_depth_m");
    c.slice_peak_energy_j = g.doubles("slice_peak_energy_j");
    s.time_s = g.doubles("time_s");
    s.container_vertical_stress_pa = g.doubles("container_vertical_stress_pa");
    out.cases.push_back(std::move(s));
  }
  out.fits = read_fits(root);
  out.laws = laws::read_calibration(path);
  return out;
}

}  // namespace regoseis::calibrate
