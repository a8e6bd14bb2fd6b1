#include "column/packing_cache.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "column/state_group.hpp"
#include "common/errors.hpp"
#include "common/format.hpp"
#include "common/hash.hpp"
#include "common/provenance.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::column {

namespace fs = std::filesystem;

std::string packing_key_text(const ColumnScene& s, const std::string& history) {
  std::ostringstream t;
  t.precision(17);
  const PackingSpec& p = s.packing;
  // The code that settles a packing, by content (a digest of dem_core/ and
  // column/ made at build time), not by commit: uncommitted trees differ too.
  t << "code " << build_info().packing_code << '\n';
  t << "packing " << packing_kind_name(p.kind);
  if (p.kind == PackingKind::file)
    // The grains themselves (a digest of what the file holds), not its name:
    // the same packing under another name is the same run, an edited file is not.
    t << " digest " << (p.data ? lammps_data_digest(*p.data) : std::string("none")) << " walls " << p.bottom_wall_z_m
      << ' ' << p.top_wall_z_m;
  else if (p.kind == PackingKind::rcp)
    t << " grains " << p.grains << " d " << p.diameter_min_m << ' ' << p.diameter_max_m << " height "
      << p.target_height_m << " phi " << p.settled_packing_fraction << " seed " << p.seed;
  else
    t << " sites " << p.sites_x << ' ' << p.sites_y << " layers " << p.layers << " d " << p.diameter_m;
  const dem::Material& m = s.material;
  t << "\nmaterial " << m.density_kg_m3 << ' ' << m.youngs_modulus_pa << ' ' << m.poisson_ratio << ' '
    << m.friction_coefficient;
  const ContactSpec& c = s.contact;
  t << "\ncontact " << static_cast<int>(c.tangential) << ' ' << c.tangential_stiffness_n_m << ' '
    << c.tangential_damping_ratio << ' ' << c.tensile_strength_pa << ' ' << c.settle_restitution << ' '
    << c.wave_restitution;
  const ProtocolSpec& q = s.protocol;
  t << "\nprotocol " << q.overburden_pa << ' ' << q.gravity_m_s2 << ' ' << q.settle_time_s
    << ' ' << q.relax_max_s << ' ' << q.wait_s << ' ' << q.steady_kinetic_fraction << ' ' << q.steady_piston_speed_m_s
    << ' ' << q.steady_wall_force_tolerance << ' ' << q.steady_min_coordination << ' ' << q.piston_mass_kg << ' '
    << q.settle_drag_per_s << ' ' << q.drag_mode_fraction << ' ' << q.piston_damping_fraction << ' '
    << q.pressure_ramp_transits << ' ' << q.rest_attempts;
  // Added later, each written only when on: a scene with them off keeps its old key.
  if (q.steady_unbalanced_force_ratio > 0) t << " unbalanced " << q.steady_unbalanced_force_ratio;
  if (q.drag_rearrangement_fraction > 0) t << " rearrangement_drag " << q.drag_rearrangement_fraction;
  if (q.relax_max_rearrangement_times > 0) t << " relax_rearrangements " << q.relax_max_rearrangement_times;
  if (q.steady_kick_energy_fraction > 0)
    t << " kick_energy " << q.steady_kick_energy_fraction << " reference_kick "
      << (q.steady_kick_speed_m_s > 0 ? q.steady_kick_speed_m_s : q.kick_speed_m_s);
  const NumericsSpec& n = s.numerics;
  t << "\nnumerics " << n.time_step_fraction << ' ' << n.quiet_time_step_fraction << ' ' << n.adaptive_quiet_steps
    << ' ' << n.skin_m << ' ' << s.probes.slice_thickness_m << '\n';
  if (!history.empty()) t << history << '\n';
  return t.str();
}

std::string packing_key(const ColumnScene& s, const std::string& history) {
  return text::hex16(fnv1a64(packing_key_text(s, history)));
}

std::string default_cache_dir() {
  if (const char* d = std::getenv("REGOSEIS_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "regoseis" / "packings").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".cache" / "regoseis" / "packings").string();
  return ".regoseis-cache";
}

std::string PackingCache::path_for(const std::string& key) const { return (fs::path(dir_) / (key + ".h5")).string(); }

bool PackingCache::has(const ColumnScene& scene, const std::string& history) const {
  std::error_code ec;
  return fs::is_regular_file(path_for(packing_key(scene, history)), ec);
}

std::optional<SettledColumn> PackingCache::load(const ColumnScene& scene, const std::string& history) const {
  const std::string path = path_for(packing_key(scene, history));
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  try {
    io::H5Input in(path, io::Layout{kPackingLayout, kPackingLayoutVersion});
    const io::H5InGroup root = in.root();
    if (root.text("key_text") != packing_key_text(scene, history)) return std::nullopt;  // a hash collision: settle anew
    return read_settled(root.group("settled"));
  } catch (const IoError&) {
    return std::nullopt;  // damaged or from another layout: settle again and overwrite
  }
}

void PackingCache::store(const ColumnScene& scene, const SettledColumn& settled, const std::string& history) const {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw IoError(dir_, "cannot create the packing cache folder (" + ec.message() + ")",
                        "Pass --cache-dir with a writable folder, or --no-cache");
  io::H5Output out(path_for(packing_key(scene, history)), io::Layout{kPackingLayout, kPackingLayoutVersion}, true);
  io::H5Group root = out.root();
  root.write_text("key_text", packing_key_text(scene, history));
  root.attribute("written_by", version_line());
  root.attribute("date", utc_timestamp());
  write_settled(root.group("settled"), settled);
  out.commit();
}

}  // namespace regoseis::column
