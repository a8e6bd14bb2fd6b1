#include "column/scene_reader.hpp"

#include <filesystem>
#include <memory>
#include <vector>

#include "common/errors.hpp"
#include "common/physical_ranges.hpp"
#include "io/file_kind.hpp"

namespace regoseis::column {

using io::Bounds;

namespace {

/// Keys that only settling reads, refused for a file packing with the reason.
void reject_settling_keys(io::TomlTable& t, const std::vector<std::string>& keys) {
  t.allow(keys);
  for (const std::string& k : keys)
    if (t.has(k))
      throw t.error(k, "no settling keys for packing.kind = \"file\" (the packing runs as given: fixed walls, "
                       "no gravity, no piston)",
                    "a settling key");
}

/// [packing] kind = "file": the data file (relative to the scene file), read
/// here at the edge, and the walls (default: the file's zlo and zhi).
void read_file_packing(io::TomlTable& pk, const std::string& scene_path, PackingSpec& p) {
  p.file = pk.string("file");
  std::filesystem::path path(p.file);
  if (path.is_relative()) path = std::filesystem::path(scene_path).parent_path() / path;
  std::error_code ec;
  if (p.file.empty() || !std::filesystem::exists(path, ec))
    throw pk.error("file", "an existing LAMMPS data file (atom_style sphere; a path relative to the scene file)",
                   "'" + p.file + "' (" + path.string() + " does not exist)");
  // A folder, a FIFO or a device: exit 3 before it is opened (io/file_kind.hpp).
  io::require_input_file(path.string(), "'" + pk.dotted("file") + "' at " + pk.location("file").to_string());
  try {
    p.data = std::make_shared<const LammpsData>(read_lammps_data(path.string()));
  } catch (const IoError& e) {
    throw pk.error("file", "a readable LAMMPS data file", e.what());
  }
  p.bottom_wall_z_m = pk.number_or("bottom_wall_z_m", p.data->box.zlo, io::within(physical::kWallHeight));
  p.top_wall_z_m = pk.number_or("top_wall_z_m", p.data->box.zhi, io::within(physical::kWallHeight));
  pk.allow({"grains", "diameter_min_m", "diameter_max_m", "target_height_m", "settled_packing_fraction", "seed",
            "sites_x", "sites_y", "layers", "diameter_m"});
  for (const char* k : {"grains", "diameter_min_m", "diameter_max_m", "target_height_m", "settled_packing_fraction",
                        "seed", "sites_x", "sites_y", "layers", "diameter_m"})
    if (pk.has(k)) throw pk.error(k, "no rcp or hcp keys in a file packing (the file holds the grains)", "a generator key");
}

}  // namespace

ColumnScene read_scene(const std::string& path) { return parse_scene(io::TomlDocument::parse_file(path)); }

ColumnScene parse_scene(const io::TomlDocument& doc) {
  ColumnScene s;
  s.source_file = doc.path();
  s.source_text = doc.text();
  s.name = std::filesystem::path(doc.path()).stem().string();
  io::TomlTable root = doc.root();
  try {
    s.name = root.string_or("name", s.name);

    io::TomlTable pk = root.table("packing");
    PackingSpec& p = s.packing;
    const std::string kind = pk.choice("kind", {"rcp", "hcp", "file"});
    p.kind = kind == "rcp" ? PackingKind::rcp : kind == "hcp" ? PackingKind::hcp : PackingKind::file;
    const bool given = p.kind == PackingKind::file;
    if (given) {
      read_file_packing(pk, doc.path(), p);
    } else if (p.kind == PackingKind::rcp) {
      p.grains = static_cast<int>(pk.integer("grains", 20, 10'000'000));
      p.diameter_min_m = pk.number("diameter_min_m", io::within(physical::kGrainDiameter));
      p.diameter_max_m = pk.number("diameter_max_m", io::within(physical::kGrainDiameter));
      p.target_height_m = pk.number_or("target_height_m", p.target_height_m, io::within(physical::kColumnHeight));
      p.settled_packing_fraction =
          pk.number_or("settled_packing_fraction", p.settled_packing_fraction, io::open(0.3, 0.75, "-"));
      p.seed = static_cast<std::uint64_t>(pk.integer_or("seed", 1, 0, INT64_MAX));
      pk.allow({"sites_x", "sites_y", "layers", "diameter_m"});
      for (const char* k : {"sites_x", "sites_y", "layers", "diameter_m"})
        if (pk.has(k)) throw pk.error(k, "no crystal keys in an rcp packing", "a crystal key");
    } else {
      p.sites_x = static_cast<int>(pk.integer("sites_x", 1, 10000));
      p.sites_y = static_cast<int>(pk.integer("sites_y", 2, 10000));
      p.layers = static_cast<int>(pk.integer("layers", 2, 100000));
      p.diameter_m = pk.number("diameter_m", io::within(physical::kGrainDiameter));
      pk.allow({"grains", "diameter_min_m", "diameter_max_m", "target_height_m", "settled_packing_fraction", "seed"});
      for (const char* k : {"grains", "diameter_min_m", "diameter_max_m", "target_height_m", "seed"})
        if (pk.has(k)) throw pk.error(k, "no random-packing keys in an hcp packing", "a random-packing key");
    }
    if (!given) {
      pk.allow({"file", "bottom_wall_z_m", "top_wall_z_m"});
      for (const char* k : {"file", "bottom_wall_z_m", "top_wall_z_m"})
        if (pk.has(k)) throw pk.error(k, "no file-packing keys unless kind = \"file\"", "a file-packing key");
    }
    pk.finish();

    io::TomlTable mt = root.table("material");
    s.material.density_kg_m3 = mt.number("density_kg_m3", io::within(physical::kGrainDensity));
    s.material.youngs_modulus_pa = mt.number("youngs_modulus_pa", io::within(physical::kYoungsModulus));
    s.material.poisson_ratio = mt.number("poisson_ratio", io::open(-1.0, 0.5, "-"));
    s.material.friction_coefficient = mt.number("friction_coefficient", io::closed(0, 10, "-"));
    mt.finish();

    io::TomlTable ef = root.table("effects");
    // A given packing is not settled: gravity stays off (the key may be omitted).
    const bool gravity = given ? ef.boolean_or("gravity_during_settling", false) : ef.boolean("gravity_during_settling");
    if (given && gravity)
      throw ef.error("gravity_during_settling", "false for a file packing (it is not settled here)", "true");
    const bool friction = ef.boolean("friction");
    const bool cohesion = ef.boolean("cohesion");
    s.probes.stress = ef.boolean("stress_probe");
    s.probes.snapshots = ef.boolean_or("snapshots", false);
    ef.finish();

    io::TomlTable ct = root.table("contact");
    ContactSpec& c = s.contact;
    const std::string law = ct.choice_or("tangential", "mindlin", {"mindlin", "linear"});
    c.tangential = !friction ? dem::TangentialModel::none
                             : (law == "linear" ? dem::TangentialModel::linear : dem::TangentialModel::mindlin);
    if (friction && law == "linear")
      c.tangential_stiffness_n_m = ct.number("tangential_stiffness_n_m", io::within(physical::kTangentialStiffness));
    else ct.allow({"tangential_stiffness_n_m"});
    c.tangential_damping_ratio = ct.number_or("tangential_damping_ratio", 0.0, io::within(physical::kDampingRatio));
    c.tensile_strength_pa = ct.number_or("tensile_strength_pa", 0.0, io::closed(0, 1000, "Pa"));
    if (cohesion && !(c.tensile_strength_pa > 0))
      throw ct.error("tensile_strength_pa", "a tensile strength in (0, 1000] Pa when effects.cohesion is true",
                     format_value(c.tensile_strength_pa));
    if (!cohesion && c.tensile_strength_pa > 0)
      throw ct.error("tensile_strength_pa", "0 (or effects.cohesion = true)", format_value(c.tensile_strength_pa));
    if (given) reject_settling_keys(ct, {"settle_restitution"});
    else c.settle_restitution = ct.number("settle_restitution", io::half_open(0, 1, "-"));
    c.wave_restitution = ct.number("wave_restitution", io::half_open(0, 1, "-"));
    ct.finish();

    io::TomlTable pr = root.table("protocol");
    ProtocolSpec& q = s.protocol;
    q.overburden_pa = pr.number("overburden_pa", io::within(physical::kOverburden));
    q.kick_speed_m_s = pr.number("kick_speed_m_s", io::within(physical::kKickSpeed));
    if (given) {
      // Fixed walls, no settling: the wait (default 0), the kick and the record only.
      reject_settling_keys(pr, {"gravity_m_s2", "settle_time_s", "relax_max_s", "piston_mass_kg", "settle_drag_per_s",
                                "drag_mode_fraction", "drag_rearrangement_fraction", "pressure_ramp_transits",
                                "relax_max_rearrangement_times",
                                "piston_damping_fraction", "rest_attempts", "steady"});
      q.wait_s = 0;
    }
    q.gravity_m_s2 = gravity ? pr.number_or("gravity_m_s2", q.gravity_m_s2, io::half_open(0, 1000, "m/s^2")) : 0.0;
    if (!gravity) pr.allow({"gravity_m_s2"});
    q.settle_time_s = pr.number_or("settle_time_s", q.settle_time_s, io::closed(0, 100, "s"));
    q.relax_max_s = pr.number_or("relax_max_s", q.relax_max_s, io::half_open(0, 1000, "s"));
    q.relax_max_rearrangement_times = pr.number_or("relax_max_rearrangement_times", q.relax_max_rearrangement_times,
                                                   io::closed(0, 1000, "rearrangement times"));
    q.wait_s = pr.number_or("wait_s", q.wait_s, io::closed(0, 100, "s"));
    q.kick_depth_radii = pr.number_or("kick_depth_radii", q.kick_depth_radii, io::closed(1, 20, "grain radii"));
    q.record_s = pr.number_or("record_s", q.record_s, io::half_open(0, 10, "s"));
    q.sample_interval_s = pr.number_or("sample_interval_s", q.sample_interval_s, io::half_open(0, 10, "s"));
    // At most 1000 x the column's mass, checked against the column (ColumnScene::validate).
    q.piston_mass_kg = pr.number_or("piston_mass_kg", q.piston_mass_kg, io::non_negative("kg"));
    q.settle_drag_per_s = pr.number_or("settle_drag_per_s", q.settle_drag_per_s, io::closed(0, 1e4, "1/s"));
    q.drag_mode_fraction = pr.number_or("drag_mode_fraction", q.drag_mode_fraction, io::closed(0, 100, "-"));
    q.drag_rearrangement_fraction =
        pr.number_or("drag_rearrangement_fraction", q.drag_rearrangement_fraction, io::closed(0, 100, "-"));
    q.pressure_ramp_transits =
        pr.number_or("pressure_ramp_transits", q.pressure_ramp_transits, io::closed(0.1, 1000, "-"));
    q.piston_damping_fraction =
        pr.number_or("piston_damping_fraction", q.piston_damping_fraction, io::closed(0, 10, "-"));
    q.rest_attempts = static_cast<int>(pr.integer_or("rest_attempts", q.rest_attempts, 0, 20));
    if (auto st = pr.optional_table("steady")) {
      q.steady_kinetic_fraction =
          st->number_or("kinetic_fraction", q.steady_kinetic_fraction, io::within(physical::kSteadyKineticFraction));
      q.steady_piston_speed_m_s =
          st->number_or("piston_speed_m_s", q.steady_piston_speed_m_s, io::within(physical::kSteadyPistonSpeed));
      q.steady_wall_force_tolerance =
          st->number_or("wall_force_tolerance", q.steady_wall_force_tolerance, io::open(0, 1, "-"));
      q.steady_min_coordination = st->number_or("min_coordination", q.steady_min_coordination, io::closed(0, 12, "-"));
      q.steady_unbalanced_force_ratio =
          st->number_or("unbalanced_force_ratio", q.steady_unbalanced_force_ratio, io::closed(0, 1, "-"));
      q.steady_kick_energy_fraction =
          st->number_or("kick_energy_fraction", q.steady_kick_energy_fraction, io::closed(0, 1, "-"));
      q.steady_kick_speed_m_s = st->number_or("kick_speed_m_s", q.steady_kick_speed_m_s, io::non_negative("m/s"));
      st->finish();
    }
    pr.finish();

    if (auto pb = root.optional_table("probes")) {
      s.probes.slice_thickness_m =
          pb->number_or("slice_thickness_m", s.probes.slice_thickness_m, io::within(physical::kSliceThickness));
      s.probes.snapshot_interval_s =
          pb->number_or("snapshot_interval_s", s.probes.snapshot_interval_s, io::half_open(0, 1000, "s"));
      pb->finish();
    }
    if (auto nm = root.optional_table("numerics")) {
      NumericsSpec& n = s.numerics;
      n.time_step_fraction = nm->number_or("time_step_fraction", n.time_step_fraction, io::closed(1e-6, 0.1, "-"));
      n.quiet_time_step_fraction =
          nm->number_or("quiet_time_step_fraction", n.quiet_time_step_fraction, io::closed(1e-6, 0.1, "-"));
      n.adaptive_quiet_steps = nm->boolean_or("adaptive_quiet_steps", n.adaptive_quiet_steps);
      // Both also against the grains: a skin up to the smallest diameter, a step
      // below a tenth of the collision time (ColumnScene::validate).
      n.skin_m = nm->number_or("skin_m", n.skin_m, io::half_open(0, 10, "m"));
      n.time_step_s = nm->optional_number("time_step_s", io::half_open(0, 1, "s"));
      nm->finish();
    }
    root.finish();
    s.validate();
  } catch (const ConfigError& e) {
    throw doc.locate(e);
  }
  return s;
}

void read_protocol_lengths(io::TomlTable& ov, std::vector<ColumnScene>& scenes) {
  for (auto& scene : scenes) {
    ProtocolSpec& pr = scene.protocol;
    pr.wait_s = ov.number_or("wait_s", pr.wait_s, io::closed(0, 100, "s"));
    pr.record_s = ov.number_or("record_s", pr.record_s, io::half_open(0, 10, "s"));
    pr.relax_max_s = ov.number_or("relax_max_s", pr.relax_max_s, io::half_open(0, 1000, "s"));
    pr.relax_max_rearrangement_times = ov.number_or("relax_max_rearrangement_times", pr.relax_max_rearrangement_times,
                                                    io::closed(0, 1000, "rearrangement times"));
    pr.settle_time_s = ov.number_or("settle_time_s", pr.settle_time_s, io::closed(0, 100, "s"));
  }
  ov.finish();
}

}  // namespace regoseis::column
