#include "column/scene.hpp"

#include <cmath>
#include <numbers>

#include "common/errors.hpp"

namespace regoseis::column {

namespace {

void require(bool ok, const char* key, const std::string& expected, double found) {
  if (!ok) throw ConfigError(key, expected, format_value(found));
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

void ColumnScene::validate() const {
  material.validate();
  const PackingSpec& p = packing;
  if (p.kind == PackingKind::rcp) {
    require(p.grains >= 20 && p.grains <= 10'000'000, "packing.grains", "a grain count in [20, 1e7]", p.grains);
    require(finite_positive(p.diameter_min_m), "packing.diameter_min_m", "a diameter > 0 [m]", p.diameter_min_m);
    require(std::isfinite(p.diameter_max_m) && p.diameter_max_m >= p.diameter_min_m, "packing.diameter_max_m",
            "a diameter >= diameter_min_m [m]", p.diameter_max_m);
    require(finite_positive(p.target_height_m) && p.target_height_m > 4 * p.diameter_max_m,
            "packing.target_height_m", "a column height above four diameters [m]", p.target_height_m);
    require(std::isfinite(p.settled_packing_fraction) && p.settled_packing_fraction > 0.3 &&
                p.settled_packing_fraction < 0.75,
            "packing.settled_packing_fraction", "a packing fraction in (0.3, 0.75) [-]", p.settled_packing_fraction);
  } else {
    require(p.sites_x >= 1 && p.sites_x <= 10000, "packing.sites_x", "an integer in [1, 10000]", p.sites_x);
    require(p.sites_y >= 2 && p.sites_y <= 10000 && p.sites_y % 2 == 0, "packing.sites_y",
            "an even integer in [2, 10000] (rows alternate, so the cell must hold pairs)", p.sites_y);
    require(p.layers >= 2 && p.layers <= 100000, "packing.layers", "an integer in [2, 100000]", p.layers);
    require(finite_positive(p.diameter_m), "packing.diameter_m", "a diameter > 0 [m]", p.diameter_m);
  }

  const ContactSpec& c = contact;
  for (auto [v, key] : {std::pair{c.settle_restitution, "contact.settle_restitution"},
                        std::pair{c.wave_restitution, "contact.wave_restitution"}})
    require(std::isfinite(v) && v > 0 && v <= 1, key, "a coefficient of restitution in (0, 1] [-]", v);
  contact_model(c.wave_restitution, false).validate();

  const ProtocolSpec& pr = protocol;
  require(std::isfinite(pr.overburden_pa) && pr.overburden_pa > 0 && pr.overburden_pa <= 1e8,
          "protocol.overburden_pa", "an overburden pressure in (0, 1e8] [Pa]", pr.overburden_pa);
  require(std::isfinite(pr.gravity_m_s2) && pr.gravity_m_s2 >= 0 && pr.gravity_m_s2 <= 1000,
          "protocol.gravity_m_s2", "a settling gravity in [0, 1000] [m/s^2]", pr.gravity_m_s2);
  require(std::isfinite(pr.settle_time_s) && pr.settle_time_s >= 0 && pr.settle_time_s <= 100,
          "protocol.settle_time_s", "a time in [0, 100] [s]", pr.settle_time_s);
  require(finite_positive(pr.relax_max_s) && pr.relax_max_s <= 1000, "protocol.relax_max_s",
          "a time in (0, 1000] [s]", pr.relax_max_s);
  require(std::isfinite(pr.wait_s) && pr.wait_s >= 0 && pr.wait_s <= 100, "protocol.wait_s",
          "a time in [0, 100] [s]", pr.wait_s);
  require(finite_positive(pr.kick_speed_m_s), "protocol.kick_speed_m_s", "a kick speed > 0 [m/s]", pr.kick_speed_m_s);
  // Hertz contacts between elastic spheres mean nothing once the impact is
  // faster than sound in the grain: the material would shatter or melt.
  const double sound = std::sqrt(material.youngs_modulus_pa / material.density_kg_m3);
  require(pr.kick_speed_m_s < 0.1 * sound, "protocol.kick_speed_m_s",
          "a kick speed below a tenth of the grains' sound speed sqrt(E/rho) = " + format_value(sound) +
              " m/s (beyond it elastic Hertz contacts do not apply)",
          pr.kick_speed_m_s);
  require(std::isfinite(pr.kick_depth_radii) && pr.kick_depth_radii >= 1 && pr.kick_depth_radii <= 20,
          "protocol.kick_depth_radii", "a depth in [1, 20] grain radii [-]", pr.kick_depth_radii);
  require(finite_positive(pr.record_s) && pr.record_s <= 10, "protocol.record_s", "a time in (0, 10] [s]",
          pr.record_s);
  require(finite_positive(pr.sample_interval_s) && pr.sample_interval_s <= pr.record_s,
          "protocol.sample_interval_s", "an interval in (0, record_s] [s]", pr.sample_interval_s);
  require(pr.record_s / pr.sample_interval_s <= 1e6, "protocol.sample_interval_s",
          "at most a million samples per run", pr.sample_interval_s);
  require(finite_positive(pr.steady_kinetic_fraction), "protocol.steady_kinetic_fraction", "a fraction > 0 [-]",
          pr.steady_kinetic_fraction);
  require(finite_positive(pr.steady_piston_speed_m_s), "protocol.steady_piston_speed_m_s", "a speed > 0 [m/s]",
          pr.steady_piston_speed_m_s);
  require(finite_positive(pr.steady_wall_force_tolerance) && pr.steady_wall_force_tolerance < 1,
          "protocol.steady_wall_force_tolerance", "a fraction in (0, 1) [-]", pr.steady_wall_force_tolerance);
  require(std::isfinite(pr.steady_min_coordination) && pr.steady_min_coordination >= 0 &&
              pr.steady_min_coordination < 12,
          "protocol.steady_min_coordination", "a coordination number in [0, 12) [-]", pr.steady_min_coordination);
  require(std::isfinite(pr.piston_mass_kg) && pr.piston_mass_kg >= 0, "protocol.piston_mass_kg",
          "a mass >= 0 [kg] (0: one layer of grains)", pr.piston_mass_kg);
  require(std::isfinite(pr.settle_drag_per_s) && pr.settle_drag_per_s >= 0 && pr.settle_drag_per_s <= 1e4,
          "protocol.settle_drag_per_s", "a drag rate in [0, 1e4] [1/s]", pr.settle_drag_per_s);
  require(std::isfinite(pr.drag_mode_fraction) && pr.drag_mode_fraction >= 0 && pr.drag_mode_fraction <= 100,
          "protocol.drag_mode_fraction", "a fraction in [0, 100] [-]", pr.drag_mode_fraction);
  require(std::isfinite(pr.pressure_ramp_transits) && pr.pressure_ramp_transits >= 0.1 &&
              pr.pressure_ramp_transits <= 1000,
          "protocol.pressure_ramp_transits", "a number of column transits in [0.1, 1000] [-]",
          pr.pressure_ramp_transits);
  require(std::isfinite(pr.piston_damping_fraction) && pr.piston_damping_fraction >= 0 &&
              pr.piston_damping_fraction <= 10,
          "protocol.piston_damping_fraction", "a fraction of critical damping in [0, 10] [-]",
          pr.piston_damping_fraction);

  require(finite_positive(probes.slice_thickness_m), "probes.slice_thickness_m", "a thickness > 0 [m]",
          probes.slice_thickness_m);
  require(finite_positive(probes.snapshot_interval_s), "probes.snapshot_interval_s", "an interval > 0 [s]",
          probes.snapshot_interval_s);

  const NumericsSpec& n = numerics;
  require(std::isfinite(n.time_step_fraction) && n.time_step_fraction > 0 && n.time_step_fraction <= 0.1,
          "numerics.time_step_fraction", "a fraction of the collision time in (0, 0.1] [-]", n.time_step_fraction);
  require(std::isfinite(n.quiet_time_step_fraction) && n.quiet_time_step_fraction > 0 &&
              n.quiet_time_step_fraction <= 0.1,
          "numerics.quiet_time_step_fraction", "a fraction of the collision time in (0, 0.1] [-]",
          n.quiet_time_step_fraction);
  if (n.time_step_s)
    require(finite_positive(*n.time_step_s), "numerics.time_step_s", "a time step > 0 [s]", *n.time_step_s);
  const double d_min = p.kind == PackingKind::rcp ? p.diameter_min_m : p.diameter_m;
  require(finite_positive(n.skin_m) && n.skin_m <= d_min, "numerics.skin_m",
          "a Verlet skin in (0, smallest diameter] [m]", n.skin_m);
  require(probes.slice_thickness_m >= d_min, "probes.slice_thickness_m",
          "slices at least one grain diameter thick [m]", probes.slice_thickness_m);
}

dem::ContactModel ColumnScene::contact_model(double restitution, bool ledger) const {
  dem::ContactModel m;
  m.material = material;
  m.restitution = restitution;
  m.tangential = contact.tangential;
  m.linear_stiffness_n_m = contact.tangential_stiffness_n_m;
  m.tangential_damping_ratio = contact.tangential_damping_ratio;
  m.tensile_strength_pa = contact.tensile_strength_pa;
  m.energy_ledger = ledger;
  return m;
}

ColumnScene study_hcp_scene(double overburden_pa, double kick_speed_m_s) {
  ColumnScene s;
  s.name = "study-hcp";
  s.packing.kind = PackingKind::hcp;
  s.protocol.overburden_pa = overburden_pa;
  s.protocol.kick_speed_m_s = kick_speed_m_s;
  return s;
}

ColumnScene study_rcp_scene(double overburden_pa, double kick_speed_m_s) {
  ColumnScene s;
  s.name = "study-rcp";
  s.packing.kind = PackingKind::rcp;
  s.protocol.overburden_pa = overburden_pa;
  s.protocol.kick_speed_m_s = kick_speed_m_s;
  return s;
}

}  // namespace regoseis::column
