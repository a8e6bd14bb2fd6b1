#include "column/state_group.hpp"

#include <cstring>
#include <limits>
#include <optional>

#include "common/errors.hpp"
#include "dem_core/contact_kernel.hpp"

namespace regoseis::column {

using namespace dem;

namespace {

// HDF5 datasets are double or int64; narrower integer arrays widen on the way
// out. Every array is copied (the force loop's, dem::PairArray, have their own
// allocator): a state is written a few times a run (checkpoints, the packing
// cache, the run file), where the copy costs nothing that matters.
template <class T, class A>
void put(io::H5Group& g, const std::string& name, const std::vector<T, A>& v) {
  if constexpr (std::is_same_v<T, double>) {
    g.write(name, std::vector<double>(v.begin(), v.end()));
  } else {
    g.write(name, std::vector<std::int64_t>(v.begin(), v.end()));
  }
}

template <class T, class A>
void get(const io::H5InGroup& g, const std::string& name, std::vector<T, A>& v) {
  if constexpr (std::is_same_v<T, double>) {
    const std::vector<double> w = g.doubles(name);
    v.assign(w.begin(), w.end());
  } else {
    const auto w = g.integers(name);
    v.assign(w.begin(), w.end());
  }
}

// The field lists: one per struct, used both ways so they cannot disagree.
template <class Memory, class F>
void memory_fields(Memory& m, F&& f) {
  f("sx", m.sx); f("sy", m.sy); f("sz", m.sz);
}

template <class List, class F>
void list_fields(List& nl, F&& f) {
  f("offsets", nl.offsets); f("partner", nl.partner); f("row", nl.row);
  f("shift_x", nl.shift_x); f("shift_y", nl.shift_y);
  f("incoming_offsets", nl.incoming_offsets); f("incoming", nl.incoming);
  f("k_n", nl.k_n); f("damp_base", nl.damp_base);
  f("coh_plateau", nl.coh_plateau); f("coh_inv_width", nl.coh_inv_width);
  f("bottom_candidates", nl.bottom_candidates); f("top_candidates", nl.top_candidates);
  f("bottom_slot", nl.bottom_slot); f("top_slot", nl.top_slot);
  f("ref_x", nl.ref_x); f("ref_y", nl.ref_y); f("ref_z", nl.ref_z);
}

template <class Forces, class F>
void force_fields(Forces& c, F&& f) {
  f("fx", c.fx); f("fy", c.fy); f("fz", c.fz);
  f("tix", c.tix); f("tiy", c.tiy); f("tiz", c.tiz); f("tjx", c.tjx); f("tjy", c.tjy); f("tjz", c.tjz);
  f("overlap", c.overlap); f("damping_power", c.damping_power); f("tangential_power", c.tangential_power);
}

template <class Wall, class F>
void wall_force_fields(Wall& w, F&& f) {
  f("fx", w.fx); f("fy", w.fy); f("fz", w.fz); f("tx", w.tx); f("ty", w.ty); f("tz", w.tz);
  f("overlap", w.overlap); f("damping_power", w.damping_power); f("tangential_power", w.tangential_power);
}

template <class Ledger, class F>
void ledger_fields(Ledger& l, F&& f) {
  f("normal_damping_work", l.normal_damping_work); f("tangential_work", l.tangential_work);
  f("background_work", l.background_work);
  f("normal_damping_power", l.normal_damping_power); f("tangential_power", l.tangential_power);
}

void write_top(io::H5Group g, const TopWall& t) {
  g.attribute("mode", static_cast<std::int64_t>(t.mode));
  g.attribute("z", t.z);
  g.attribute("v", t.v);
  g.attribute("v_predicted", t.v_predicted);
  g.attribute("accel", t.accel);
  g.attribute("grain_force_n", t.grain_force_n);
  g.attribute("pressure_pa", t.piston.pressure_pa);
  g.attribute("mass_kg", t.piston.mass_kg);
  g.attribute("damping_n_s_m", t.piston.damping_n_s_m);
  g.attribute("feels_gravity", static_cast<std::int64_t>(t.piston.feels_gravity));
  g.write("path_time_s", t.path.time_s);
  g.write("path_z_m", t.path.z_m);
}

TopWall read_top(const io::H5InGroup& g) {
  TopWall t;
  const auto mode = g.attribute_int("mode");
  if (mode < 0 || mode > 3) throw IoError(g.file(), "unknown top wall mode " + std::to_string(mode), "");
  t.mode = static_cast<TopWallMode>(mode);
  t.z = g.attribute_double("z");
  t.v = g.attribute_double("v");
  t.v_predicted = g.attribute_double("v_predicted");
  t.accel = g.attribute_double("accel");
  t.grain_force_n = g.attribute_double("grain_force_n");
  t.piston.pressure_pa = g.attribute_double("pressure_pa");
  t.piston.mass_kg = g.attribute_double("mass_kg");
  t.piston.damping_n_s_m = g.attribute_double("damping_n_s_m");
  t.piston.feels_gravity = g.attribute_int("feels_gravity") != 0;
  t.path.time_s = g.doubles("path_time_s");
  t.path.z_m = g.doubles("path_z_m");
  return t;
}

}  // namespace

void write_state(io::H5Group& g, const SimulationState& st) {
  auto& s = const_cast<SimulationState&>(st);  // the field visitors take mutable refs; nothing is changed
  io::H5Group p = g.group("particles");
  s.particles.for_each_named_array([&](const char* name, auto& a) { put(p, name, a); });
  io::H5Group n = g.group("neighbors");
  list_fields(s.neighbors, [&](const char* name, auto& a) { put(n, name, a); });
  n.attribute("ref_top_z", s.neighbors.ref_top_z);
  n.attribute("builds", static_cast<std::int64_t>(s.neighbors.builds));
  io::H5Group h = g.group("history");
  io::H5Group hp = h.group("pairs");
  memory_fields(s.history.pairs, [&](const char* name, auto& a) { put(hp, name, a); });
  for (int w = 0; w < 2; ++w) {
    io::H5Group hw = h.group(w == kBottom ? "bottom_wall" : "top_wall");
    memory_fields(s.history.walls[w], [&](const char* name, auto& a) { put(hw, name, a); });
  }
  io::H5Group f = g.group("forces");
  force_fields(s.forces, [&](const char* name, auto& a) { put(f, name, a); });
  for (int w = 0; w < 2; ++w) {
    io::H5Group fw = f.group(w == kBottom ? "bottom_wall" : "top_wall");
    wall_force_fields(s.forces.walls[w], [&](const char* name, auto& a) { put(fw, name, a); });
  }
  io::H5Group l = g.group("ledger");
  ledger_fields(s.ledger, [&](const char* name, auto& a) { put(l, name, a); });
  l.attribute("piston_damping_work", s.ledger.piston_damping_work);
  l.attribute("external_work", s.ledger.external_work);
  write_top(g.group("top_wall"), s.top);
  g.attribute("time_s", s.time_s);
  g.attribute("step", static_cast<std::int64_t>(s.step));
}

SimulationState read_state(const io::H5InGroup& g) {
  SimulationState s;
  const io::H5InGroup p = g.group("particles");
  s.particles.for_each_named_array([&](const char* name, auto& a) { get(p, name, a); });
  const std::size_t n = s.particles.size();
  bool consistent = true;
  s.particles.for_each_array([&](const auto& a) { consistent = consistent && a.size() == n; });
  if (!consistent || n == 0)
    throw IoError(g.file(), "the stored grains are inconsistent (arrays of different lengths)",
                  "The file is damaged; regenerate it");
  const io::H5InGroup nl = g.group("neighbors");
  list_fields(s.neighbors, [&](const char* name, auto& a) { get(nl, name, a); });
  s.neighbors.ref_top_z = nl.attribute_double("ref_top_z");
  s.neighbors.builds = nl.attribute_int("builds");
  if (s.neighbors.offsets.size() != n + 1 || s.neighbors.partner.size() != s.neighbors.row.size())
    throw IoError(g.file(), "the stored neighbour list does not match the grains", "The file is damaged; regenerate it");
  const io::H5InGroup h = g.group("history");
  const io::H5InGroup hp = h.group("pairs");
  memory_fields(s.history.pairs, [&](const char* name, auto& a) { get(hp, name, a); });
  for (int w = 0; w < 2; ++w) {
    const io::H5InGroup hw = h.group(w == kBottom ? "bottom_wall" : "top_wall");
    memory_fields(s.history.walls[w], [&](const char* name, auto& a) { get(hw, name, a); });
  }
  const io::H5InGroup f = g.group("forces");
  force_fields(s.forces, [&](const char* name, auto& a) { get(f, name, a); });
  for (int w = 0; w < 2; ++w) {
    const io::H5InGroup fw = f.group(w == kBottom ? "bottom_wall" : "top_wall");
    wall_force_fields(s.forces.walls[w], [&](const char* name, auto& a) { get(fw, name, a); });
  }
  const io::H5InGroup l = g.group("ledger");
  ledger_fields(s.ledger, [&](const char* name, auto& a) { get(l, name, a); });
  s.ledger.piston_damping_work = l.attribute_double("piston_damping_work");
  s.ledger.external_work = l.attribute_double("external_work");
  s.top = read_top(g.group("top_wall"));
  s.time_s = g.attribute_double("time_s");
  s.step = g.attribute_int("step");
  return s;
}

void write_settings(io::H5Group& g, const SimulationSettings& s) {
  const ContactModel& c = s.contact;
  g.attribute("density_kg_m3", c.material.density_kg_m3);
  g.attribute("youngs_modulus_pa", c.material.youngs_modulus_pa);
  g.attribute("poisson_ratio", c.material.poisson_ratio);
  g.attribute("friction_coefficient", c.material.friction_coefficient);
  g.attribute("restitution", c.restitution);
  g.attribute("tangential", static_cast<std::int64_t>(c.tangential));
  g.attribute("tangential_stiffness_n_m", c.tangential_stiffness_n_m);
  g.attribute("tangential_damping_ratio", c.tangential_damping_ratio);
  g.attribute("tensile_strength_pa", c.tensile_strength_pa);
  g.attribute("energy_ledger", static_cast<std::int64_t>(c.energy_ledger));
  g.attribute("cell_x_m", s.domain.lx);
  g.attribute("cell_y_m", s.domain.ly);
  g.attribute("bottom_z_m", s.domain.bottom_z);
  write_top(g.group("top_wall"), s.domain.top);
  g.attribute("skin_m", s.neighbors.skin_m);
  g.write("gravity_m_s2", std::vector<double>{s.gravity.x, s.gravity.y, s.gravity.z});
  g.attribute("background_damping_per_s", s.background_damping);
  g.attribute("time_step_s", s.time_step_s);
  g.attribute("overlap_limit", s.overlap_limit);
}

SimulationSettings read_settings(const io::H5InGroup& g) {
  SimulationSettings s;
  ContactModel& c = s.contact;
  c.material.density_kg_m3 = g.attribute_double("density_kg_m3");
  c.material.youngs_modulus_pa = g.attribute_double("youngs_modulus_pa");
  c.material.poisson_ratio = g.attribute_double("poisson_ratio");
  c.material.friction_coefficient = g.attribute_double("friction_coefficient");
  c.restitution = g.attribute_double("restitution");
  const auto t = g.attribute_int("tangential");
  const std::optional<TangentialModel> law = tangential_model_from_code(t);
  if (!law) throw IoError(g.file(), "unknown tangential model " + std::to_string(t), "");
  c.tangential = *law;
  c.tangential_stiffness_n_m = g.attribute_double("tangential_stiffness_n_m");
  c.tangential_damping_ratio = g.attribute_double("tangential_damping_ratio");
  c.tensile_strength_pa = g.attribute_double("tensile_strength_pa");
  c.energy_ledger = g.attribute_int("energy_ledger") != 0;
  s.domain.lx = g.attribute_double("cell_x_m");
  s.domain.ly = g.attribute_double("cell_y_m");
  s.domain.bottom_z = g.attribute_double("bottom_z_m");
  s.domain.top = read_top(g.group("top_wall"));
  s.neighbors.skin_m = g.attribute_double("skin_m");
  const auto gv = g.doubles("gravity_m_s2");
  if (gv.size() != 3) throw IoError(g.file(), "gravity must have three components", "The file is damaged");
  s.gravity = Vec3{gv[0], gv[1], gv[2]};
  s.background_damping = g.attribute_double("background_damping_per_s");
  s.time_step_s = g.attribute_double("time_step_s");
  s.overlap_limit = g.attribute_double("overlap_limit");
  return s;
}

namespace {

void write_report(io::H5Group g, const PackingReport& r) {
  g.attribute("coordination", r.coordination);
  g.attribute("coordination_nonrattler", r.coordination_nonrattler);
  g.attribute("rattler_fraction", r.rattler_fraction);
  g.attribute("packing_fraction", r.packing_fraction);
  g.attribute("height_m", r.height_m);
  g.attribute("top_pressure_pa", r.top_pressure_pa);
  g.attribute("bottom_pressure_pa", r.bottom_pressure_pa);
  g.attribute("max_overlap_ratio", r.max_overlap_ratio);
  g.attribute("unbalanced_force_ratio", r.unbalanced_force_ratio);
  g.attribute("mean_friction_mobilisation", r.mean_friction_mobilisation);
  g.attribute("sliding_contact_fraction", r.sliding_contact_fraction);
  g.attribute("kinetic_energy_j", r.kinetic_energy_j);
  g.attribute("piston_speed_m_s", r.piston_speed_m_s);
  g.attribute("steady", static_cast<std::int64_t>(r.steady));
  g.attribute("jammed", static_cast<std::int64_t>(r.jammed));
  g.attribute("diagnosis", r.diagnosis);
  g.write("slice_centre_m", r.slice_centre_m);
  g.write("slice_vertical_stress_pa", r.slice_vertical_stress_pa);
}

PackingReport read_report(const io::H5InGroup& g) {
  PackingReport r;
  r.coordination = g.attribute_double("coordination");
  r.coordination_nonrattler = g.attribute_double("coordination_nonrattler");
  r.rattler_fraction = g.attribute_double("rattler_fraction");
  r.packing_fraction = g.attribute_double("packing_fraction");
  r.height_m = g.attribute_double("height_m");
  r.top_pressure_pa = g.attribute_double("top_pressure_pa");
  r.bottom_pressure_pa = g.attribute_double("bottom_pressure_pa");
  r.max_overlap_ratio = g.attribute_double("max_overlap_ratio");
  // Packings cached before these were measured: unknown.
  auto later = [&g](const char* name) {
    return g.has_attribute(name) ? g.attribute_double(name) : std::numeric_limits<double>::quiet_NaN();
  };
  r.unbalanced_force_ratio = later("unbalanced_force_ratio");
  r.mean_friction_mobilisation = later("mean_friction_mobilisation");
  r.sliding_contact_fraction = later("sliding_contact_fraction");
  r.kinetic_energy_j = g.attribute_double("kinetic_energy_j");
  r.piston_speed_m_s = g.attribute_double("piston_speed_m_s");
  r.steady = g.attribute_int("steady") != 0;
  r.jammed = g.attribute_int("jammed") != 0;
  r.diagnosis = g.attribute_string("diagnosis");
  r.slice_centre_m = g.doubles("slice_centre_m");
  r.slice_vertical_stress_pa = g.doubles("slice_vertical_stress_pa");
  return r;
}

}  // namespace

void write_settled(io::H5Group g, const SettledColumn& s) {
  io::H5Group settings = g.group("settings");
  write_settings(settings, s.settings);
  io::H5Group st = g.group("state");
  write_state(st, s.state);
  write_report(g.group("report"), s.report);
  g.attribute("settle_wall_time_s", s.settle_wall_time_s);
  g.attribute("settle_steps", static_cast<std::int64_t>(s.settle_steps));
  g.attribute("piston_mass_kg", s.piston_mass_kg);
  g.attribute("piston_damping_n_s_m", s.piston_damping_n_s_m);
}

SettledColumn read_settled(const io::H5InGroup& g) {
  SettledColumn s;
  s.settings = read_settings(g.group("settings"));
  s.state = read_state(g.group("state"));
  s.report = read_report(g.group("report"));
  s.settle_wall_time_s = g.attribute_double("settle_wall_time_s");
  s.settle_steps = g.attribute_int("settle_steps");
  s.piston_mass_kg = g.attribute_double("piston_mass_kg");
  s.piston_damping_n_s_m = g.attribute_double("piston_damping_n_s_m");
  return s;
}

}  // namespace regoseis::column
