#include "calibrate/case_store.hpp"

#include <filesystem>
#include <limits>
#include <optional>
#include <type_traits>

#include "common/errors.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::calibrate {

namespace fs = std::filesystem;

namespace {

/// A field that cases stored before it was measured lack: read as NaN.
struct Later {
  double& value;
};
struct LaterConst {
  const double& value;
};

/// Every field of a stored case under its name in the file, once: the writer
/// and the reader walk this one list, so a new field is one line here.
template <class Stored, class F>
void case_fields(Stored& s, F&& f) {
  auto& c = s.result;
  f("id", s.id);
  f("packing", c.packing);
  f("overburden_pa", c.overburden_pa);
  f("kick_speed_m_s", c.kick_speed_m_s);
  f("kick_label", c.kick_label);
  f("tensile_strength_pa", c.tensile_strength_pa);
  f("seed", c.seed);
  f("arrived", c.arrived);
  f("jammed", c.jammed);
  f("steady", c.steady);
  f("wave_speed_m_s", c.wave_speed_m_s);
  f("arrival_time_s", c.arrival_time_s);
  f("travel_distance_m", c.travel_distance_m);
  f("pressure_before_pa", c.pressure_before_pa);
  f("pressure_rise_pa", c.pressure_rise_pa);
  f("dissipated_fraction", c.dissipated_fraction);
  f("energy_budget_error", c.energy_budget_error);
  f("kick_energy_j", c.kick_energy_j);
  f("bulk_density_kg_m3", c.bulk_density_kg_m3);
  f("coordination", c.coordination);
  f("wall_time_s", c.wall_time_s);
  f("settle_diagnosis", c.settle_diagnosis);
  f("kinetic_energy_at_kick_j", c.kinetic_energy_at_kick_j);
  f("unbalanced_force_ratio", c.unbalanced_force_ratio);
  f("pressure_rise_stderr_pa", c.pressure_rise_stderr_pa);
  f("mean_pressure_rise_pa", c.mean_pressure_rise_pa);
  f("mean_pressure_rise_stderr_pa", c.mean_pressure_rise_stderr_pa);
  f("bottom_arrival_extrapolated", c.bottom_arrival_extrapolated);
  f("pulse_duration_s", c.pulse_duration_s);
  f("pulse_duration_stderr_s", c.pulse_duration_stderr_s);
  f("pulse_length_m", c.pulse_length_m);
  if constexpr (std::is_const_v<Stored>)
    f("overburden_work_fraction", LaterConst{c.overburden_work_fraction});
  else
    f("overburden_work_fraction", Later{c.overburden_work_fraction});
  f("settle_steps", c.settle_steps);
  f("wave_steps", c.wave_steps);
  f("grains", c.grains);
  f("settle_wall_time_s", c.settle_wall_time_s);
  f("slice_depth_m", c.slice_depth_m);
  f("slice_peak_energy_j", c.slice_peak_energy_j);
  f("slice_arrival_time_s", c.slice_arrival_time_s);
  f("slice_dissipated_fraction", c.slice_dissipated_fraction);
  f("slice_pulse_duration_s", c.slice_pulse_duration_s);
  f("time_s", s.time_s);
  f("container_vertical_stress_pa", s.container_vertical_stress_pa);
}

}  // namespace

void write_stored_case(io::H5Group& g, const StoredCase& s) {
  case_fields(s, [&g](const char* name, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, std::vector<double>>)
      g.write(name, v);
    else if constexpr (std::is_same_v<T, std::optional<bool>>) {
      if (v) g.attribute(name, static_cast<std::int64_t>(*v));  // absent: unknown
    } else if constexpr (std::is_same_v<T, LaterConst>)
      g.attribute(name, v.value);
    else if constexpr (std::is_same_v<T, bool> || std::is_integral_v<T>)
      g.attribute(name, static_cast<std::int64_t>(v));
    else
      g.attribute(name, v);  // double, string
  });
}

StoredCase read_stored_case(const io::H5InGroup& g) {
  StoredCase s;
  case_fields(s, [&g](const char* name, auto&& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, std::vector<double>>)
      v = g.doubles(name);
    else if constexpr (std::is_same_v<T, std::optional<bool>>) {
      if (g.has_attribute(name)) v = g.attribute_int(name) != 0;
    } else if constexpr (std::is_same_v<T, Later>)
      v.value = g.has_attribute(name) ? g.attribute_double(name) : std::numeric_limits<double>::quiet_NaN();
    else if constexpr (std::is_same_v<T, bool>)
      v = g.attribute_int(name) != 0;
    else if constexpr (std::is_integral_v<T>)
      v = static_cast<T>(g.attribute_int(name));
    else if constexpr (std::is_same_v<T, std::string>)
      v = g.attribute_string(name);
    else
      v = g.attribute_double(name);
  });
  return s;
}

CaseStore::CaseStore(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_, ec))
    throw IoError(dir_, "cannot create the folder for finished cases (" + ec.message() + ")",
                  "Choose a writable output location (--out)");
}

std::string CaseStore::path_for(const std::string& id) const { return (fs::path(dir_) / (id + ".h5")).string(); }

bool CaseStore::has(const std::string& id) const {
  std::error_code ec;
  if (!fs::exists(path_for(id), ec)) return false;
  try {
    io::H5Input in(path_for(id), io::Layout{kCaseLayout, kCaseLayoutVersion});
    return in.root().has_attribute("complete");
  } catch (const IoError&) {
    return false;  // damaged: run it again
  }
}

void CaseStore::put(const StoredCase& s) const {
  io::H5Output out(path_for(s.id), io::Layout{kCaseLayout, kCaseLayoutVersion}, true);
  io::H5Group g = out.root();
  write_stored_case(g, s);
  g.attribute("complete", static_cast<std::int64_t>(1));
  out.commit();
}

StoredCase CaseStore::get(const std::string& id) const {
  io::H5Input in(path_for(id), io::Layout{kCaseLayout, kCaseLayoutVersion});
  const io::H5InGroup g = in.root();
  if (!g.has_attribute("complete"))
    throw IoError(path_for(id), "the case file is incomplete", "Rerun the sweep with --resume");
  return read_stored_case(g);
}

}  // namespace regoseis::calibrate
