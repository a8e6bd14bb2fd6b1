#include "column/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/errors.hpp"
#include "common/format.hpp"
#include "common/physical_ranges.hpp"
#include "dem_core/timestep.hpp"

namespace regoseis::column {

namespace {

void require(bool ok, const char* key, const std::string& expected, double found) {
  if (!ok) throw ConfigError(key, expected, format_value(found));
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

// Magnitudes a grain can have. Values such as 1e308 or 1e-300 are numbers to
// the parser, but the run derives t_c^5 ~ m*^2 / (R* E*^2 v) and masses ~ rho d^3
// from them, which overflow or underflow to 0 (a time step of zero, an empty
// cell); within these ranges (microns to metres, aerogel to beyond tungsten,
// gels to diamond) every derived quantity stays a normal finite double.
constexpr double kMinDiameterM = 1e-6, kMaxDiameterM = 10;
constexpr double kMinDensityKgM3 = 1, kMaxDensityKgM3 = 1e5;
constexpr double kMinYoungsPa = 1e3, kMaxYoungsPa = 1e13;
constexpr double kMaxFriction = 10;
constexpr double kMaxGrains = 1e7;       // as for random packings (packing.grains)
constexpr double kMaxRecordSteps = 1e9;  // beyond, a run would not end in weeks
constexpr double kMaxPistonToColumnMass = 1e3;

bool within(double v, double lo, double hi) { return v >= lo && v <= hi; }  // false for NaN

/// A given packing: grains of sensible sizes and of the scene's density, in a
/// box, between walls that cut none of them (an overlap up to 5% of a radius,
/// the simulation's limit, is a loaded contact, not a cut).
void validate_file_packing(const PackingSpec& p, const dem::Material& material) {
  if (!p.data || p.data->grains.size() == 0)
    throw ConfigError("packing.file", "a packing read from a LAMMPS data file", "no grains");
  const dem::ParticleStore& g = p.data->grains;
  const std::string where = p.file.empty() ? std::string("the packing") : p.file;
  require(static_cast<double>(g.size()) <= kMaxGrains, "packing.file", "at most 1e7 grains",
          static_cast<double>(g.size()));
  const double d_min = p.smallest_diameter_m(), d_max = p.largest_diameter_m();
  if (!within(d_min, kMinDiameterM, kMaxDiameterM) || !within(d_max, kMinDiameterM, kMaxDiameterM))
    throw ConfigError("packing.file", "grain diameters in [1e-6, 10] m",
                      format_value(d_min) + " to " + format_value(d_max) + " m in " + where);
  // The file's densities must be the scene's: LAMMPS takes them from the file,
  // regoseis from [material], and a peer comparison needs the same grains.
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double rho = g.mass[i] / (4.0 / 3.0 * std::numbers::pi * g.radius[i] * g.radius[i] * g.radius[i]);
    if (!(std::fabs(rho / material.density_kg_m3 - 1) <= 1e-9))
      throw ConfigError("material.density_kg_m3",
                        "the density of the grains in " + where + " (atom " + std::to_string(i + 1) + ": " +
                            format_value(rho) + " kg/m^3)",
                        format_value(material.density_kg_m3));
  }
  const LammpsBox& b = p.data->box;
  if (!(b.xhi > b.xlo) || !(b.yhi > b.ylo) || !std::isfinite(b.xhi - b.xlo) || !std::isfinite(b.yhi - b.ylo))
    throw ConfigError("packing.file", "a data file with an x-y box of positive size (xlo xhi, ylo yhi)",
                      format_value(b.xhi - b.xlo) + " m x " + format_value(b.yhi - b.ylo) + " m in " + where);
  require(std::isfinite(p.bottom_wall_z_m), "packing.bottom_wall_z_m", "a finite height [m]", p.bottom_wall_z_m);
  require(std::isfinite(p.top_wall_z_m) && p.top_wall_z_m > p.bottom_wall_z_m, "packing.top_wall_z_m",
          "a top wall above the bottom wall (at " + format_value(p.bottom_wall_z_m) + " m) [m]", p.top_wall_z_m);
  std::size_t low = 0, high = 0;  // the grains reaching furthest through each wall, in radii
  double low_cut = -1e300, high_cut = -1e300;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double below = (p.bottom_wall_z_m - (g.z[i] - g.radius[i])) / g.radius[i];
    const double above = ((g.z[i] + g.radius[i]) - p.top_wall_z_m) / g.radius[i];
    if (below > low_cut) low_cut = below, low = i;
    if (above > high_cut) high_cut = above, high = i;
  }
  constexpr double kCut = 0.05;  // SimulationSettings::overlap_limit
  if (!(low_cut <= kCut))
    throw ConfigError("packing.bottom_wall_z_m",
                      "a bottom wall that cuts no grain (overlaps at most 5% of a radius); atom " +
                          std::to_string(low + 1) + " of " + where + " reaches down to z = " +
                          format_value(g.z[low] - g.radius[low]) + " m",
                      format_value(p.bottom_wall_z_m));
  if (!(high_cut <= kCut))
    throw ConfigError("packing.top_wall_z_m",
                      "a top wall that cuts no grain (overlaps at most 5% of a radius); atom " +
                          std::to_string(high + 1) + " of " + where + " reaches up to z = " +
                          format_value(g.z[high] + g.radius[high]) + " m",
                      format_value(p.top_wall_z_m));
}

}  // namespace

const char* packing_kind_name(PackingKind k) {
  switch (k) {
    case PackingKind::rcp: return "rcp";
    case PackingKind::hcp: return "hcp";
    case PackingKind::file: return "file";
  }
  return "?";
}

double PackingSpec::smallest_diameter_m() const {
  if (kind == PackingKind::rcp) return diameter_min_m;
  if (kind == PackingKind::hcp) return diameter_m;
  if (!data || data->grains.size() == 0) return 0;
  return 2 * *std::min_element(data->grains.radius.begin(), data->grains.radius.end());
}

double PackingSpec::largest_diameter_m() const {
  if (kind == PackingKind::rcp) return diameter_max_m;
  if (kind == PackingKind::hcp) return diameter_m;
  if (!data || data->grains.size() == 0) return 0;
  return 2 * *std::max_element(data->grains.radius.begin(), data->grains.radius.end());
}

void ColumnScene::validate() const {
  material.validate();
  require(within(material.density_kg_m3, kMinDensityKgM3, kMaxDensityKgM3), "material.density_kg_m3",
          "a grain density in [1, 1e5] [kg/m^3]", material.density_kg_m3);
  require(within(material.youngs_modulus_pa, kMinYoungsPa, kMaxYoungsPa), "material.youngs_modulus_pa",
          "a Young's modulus in [1e3, 1e13] [Pa]", material.youngs_modulus_pa);
  require(within(material.friction_coefficient, 0, kMaxFriction), "material.friction_coefficient",
          "a friction coefficient in [0, 10] [-]", material.friction_coefficient);
  const PackingSpec& p = packing;
  if (p.kind == PackingKind::rcp) {
    require(p.grains >= 20 && p.grains <= 10'000'000, "packing.grains", "a grain count in [20, 1e7]", p.grains);
    require(within(p.diameter_min_m, kMinDiameterM, kMaxDiameterM), "packing.diameter_min_m",
            "a diameter in [1e-6, 10] [m]", p.diameter_min_m);
    require(within(p.diameter_max_m, p.diameter_min_m, kMaxDiameterM), "packing.diameter_max_m",
            "a diameter in [diameter_min_m, 10] [m]", p.diameter_max_m);
    require(finite_positive(p.target_height_m) && p.target_height_m > 4 * p.diameter_max_m &&
                p.target_height_m <= physical::kColumnHeight.max,
            "packing.target_height_m", "a column height above four diameters and at most 1000 m [m]",
            p.target_height_m);
    require(std::isfinite(p.settled_packing_fraction) && p.settled_packing_fraction > 0.3 &&
                p.settled_packing_fraction < 0.75,
            "packing.settled_packing_fraction", "a packing fraction in (0.3, 0.75) [-]", p.settled_packing_fraction);
  } else if (p.kind == PackingKind::file) {
    validate_file_packing(p, material);
  } else {
    require(p.sites_x >= 1 && p.sites_x <= 10000, "packing.sites_x", "an integer in [1, 10000]", p.sites_x);
    require(p.sites_y >= 2 && p.sites_y <= 10000 && p.sites_y % 2 == 0, "packing.sites_y",
            "an even integer in [2, 10000] (rows alternate, so the cell must hold pairs)", p.sites_y);
    require(p.layers >= 2 && p.layers <= 100000, "packing.layers", "an integer in [2, 100000]", p.layers);
    require(within(p.diameter_m, kMinDiameterM, kMaxDiameterM), "packing.diameter_m",
            "a diameter in [1e-6, 10] [m]", p.diameter_m);
    // The product overflows int (and memory) long before the factors' limits do.
    const double sites = static_cast<double>(p.sites_x) * p.sites_y * p.layers;
    require(sites <= kMaxGrains, "packing.layers",
            "at most 1e7 grains (sites_x x sites_y x layers)", sites);
  }

  const ContactSpec& c = contact;
  for (auto [v, key] : {std::pair{c.settle_restitution, "contact.settle_restitution"},
                        std::pair{c.wave_restitution, "contact.wave_restitution"}})
    require(std::isfinite(v) && v > 0 && v <= 1, key, "a coefficient of restitution in (0, 1] [-]", v);
  contact_model(c.wave_restitution, false).validate();

  const ProtocolSpec& pr = protocol;
  require(physical::kOverburden.admits(pr.overburden_pa), "protocol.overburden_pa", physical::kOverburden.describe(),
          pr.overburden_pa);
  require(std::isfinite(pr.gravity_m_s2) && pr.gravity_m_s2 >= 0 && pr.gravity_m_s2 <= 1000,
          "protocol.gravity_m_s2", "a settling gravity in [0, 1000] [m/s^2]", pr.gravity_m_s2);
  require(std::isfinite(pr.settle_time_s) && pr.settle_time_s >= 0 && pr.settle_time_s <= 100,
          "protocol.settle_time_s", "a time in [0, 100] [s]", pr.settle_time_s);
  require(finite_positive(pr.relax_max_s) && pr.relax_max_s <= 1000, "protocol.relax_max_s",
          "a time in (0, 1000] [s]", pr.relax_max_s);
  require(std::isfinite(pr.wait_s) && pr.wait_s >= 0 && pr.wait_s <= 100, "protocol.wait_s",
          "a time in [0, 100] [s]", pr.wait_s);
  require(physical::kKickSpeed.admits(pr.kick_speed_m_s), "protocol.kick_speed_m_s",
          physical::kKickSpeed.describe(), pr.kick_speed_m_s);
  // Hertz contacts between elastic spheres mean nothing once the impact is
  // faster than sound in the grain: the material would shatter or melt. The
  // message states the limit itself (494 m/s for basalt), then where it comes from.
  const double sound = std::sqrt(material.youngs_modulus_pa / material.density_kg_m3);
  require(std::isfinite(sound) && pr.kick_speed_m_s < 0.1 * sound, "protocol.kick_speed_m_s",
          "a kick speed below " + text::general(0.1 * sound, 4) +
              " m/s (a tenth of the grains' bar sound speed sqrt(E/rho) = " + text::general(sound, 5) +
              " m/s; beyond it elastic Hertz contacts do not apply)",
          pr.kick_speed_m_s);
  require(std::isfinite(pr.kick_depth_radii) && pr.kick_depth_radii >= 1 && pr.kick_depth_radii <= 20,
          "protocol.kick_depth_radii", "a depth in [1, 20] grain radii [-]", pr.kick_depth_radii);
  require(finite_positive(pr.record_s) && pr.record_s <= 10, "protocol.record_s", "a time in (0, 10] [s]",
          pr.record_s);
  require(finite_positive(pr.sample_interval_s) && pr.sample_interval_s <= pr.record_s,
          "protocol.sample_interval_s", "an interval in (0, record_s] [s]", pr.sample_interval_s);
  require(pr.record_s / pr.sample_interval_s <= 1e6, "protocol.sample_interval_s",
          "at most a million samples per run", pr.sample_interval_s);
  require(physical::kSteadyKineticFraction.admits(pr.steady_kinetic_fraction), "protocol.steady_kinetic_fraction",
          physical::kSteadyKineticFraction.describe(), pr.steady_kinetic_fraction);
  require(physical::kSteadyPistonSpeed.admits(pr.steady_piston_speed_m_s), "protocol.steady_piston_speed_m_s",
          physical::kSteadyPistonSpeed.describe(), pr.steady_piston_speed_m_s);
  require(finite_positive(pr.steady_wall_force_tolerance) && pr.steady_wall_force_tolerance < 1,
          "protocol.steady_wall_force_tolerance", "a fraction in (0, 1) [-]", pr.steady_wall_force_tolerance);
  require(std::isfinite(pr.steady_min_coordination) && pr.steady_min_coordination >= 0 &&
              pr.steady_min_coordination < 12,
          "protocol.steady_min_coordination", "a coordination number in [0, 12) [-]", pr.steady_min_coordination);
  // Closed ranges, finite.
  auto within = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  require(within(pr.steady_unbalanced_force_ratio, 0, 1), "protocol.steady_unbalanced_force_ratio",
          "a ratio in [0, 1] (0: unchecked) [-]", pr.steady_unbalanced_force_ratio);
  require(within(pr.steady_kick_energy_fraction, 0, 1), "protocol.steady_kick_energy_fraction",
          "a fraction in [0, 1] (0: unchecked) [-]", pr.steady_kick_energy_fraction);
  require(std::isfinite(pr.steady_kick_speed_m_s) && pr.steady_kick_speed_m_s >= 0,
          "protocol.steady_kick_speed_m_s", "a speed >= 0 (0: the scene's kick) [m/s]", pr.steady_kick_speed_m_s);
  require(within(pr.drag_rearrangement_fraction, 0, 100), "protocol.drag_rearrangement_fraction",
          "a fraction in [0, 100] (0: off) [-]", pr.drag_rearrangement_fraction);
  require(within(pr.relax_max_rearrangement_times, 0, 1000), "protocol.relax_max_rearrangement_times",
          "a number of rearrangement times in [0, 1000] (0: off) [-]", pr.relax_max_rearrangement_times);
  require(std::isfinite(pr.piston_mass_kg) && pr.piston_mass_kg >= 0, "protocol.piston_mass_kg",
          "a mass >= 0 [kg] (0: one layer of grains)", pr.piston_mass_kg);
  require(within(pr.settle_drag_per_s, 0, 1e4), "protocol.settle_drag_per_s", "a drag rate in [0, 1e4] [1/s]",
          pr.settle_drag_per_s);
  require(within(pr.drag_mode_fraction, 0, 100), "protocol.drag_mode_fraction", "a fraction in [0, 100] [-]",
          pr.drag_mode_fraction);
  require(within(pr.pressure_ramp_transits, 0.1, 1000), "protocol.pressure_ramp_transits",
          "a number of column transits in [0.1, 1000] [-]", pr.pressure_ramp_transits);
  require(within(pr.piston_damping_fraction, 0, 10), "protocol.piston_damping_fraction",
          "a fraction of critical damping in [0, 10] [-]", pr.piston_damping_fraction);
  require(pr.rest_attempts >= 0 && pr.rest_attempts <= 20, "protocol.rest_attempts",
          "a number of further relaxations in [0, 20] [-]", static_cast<double>(pr.rest_attempts));

  require(physical::kSliceThickness.admits(probes.slice_thickness_m), "probes.slice_thickness_m",
          physical::kSliceThickness.describe(), probes.slice_thickness_m);
  // Frames are taken every round(snapshot / sample interval) samples: the ratio must fit a long.
  require(finite_positive(probes.snapshot_interval_s) && probes.snapshot_interval_s <= 1000,
          "probes.snapshot_interval_s", "an interval in (0, 1000] [s]", probes.snapshot_interval_s);

  const NumericsSpec& n = numerics;
  // Below 1e-6 a collision takes a million steps: a step of zero in effect.
  require(within(n.time_step_fraction, 1e-6, 0.1), "numerics.time_step_fraction",
          "a fraction of the collision time in [1e-6, 0.1] [-]", n.time_step_fraction);
  require(within(n.quiet_time_step_fraction, 1e-6, 0.1), "numerics.quiet_time_step_fraction",
          "a fraction of the collision time in [1e-6, 0.1] [-]", n.quiet_time_step_fraction);
  if (n.time_step_s)
    require(finite_positive(*n.time_step_s), "numerics.time_step_s", "a time step > 0 [s]", *n.time_step_s);
  const double d_min = p.smallest_diameter_m();
  const double d_max = p.largest_diameter_m();
  require(finite_positive(n.skin_m) && n.skin_m <= d_min, "numerics.skin_m",
          "a Verlet skin in (0, smallest diameter] [m]", n.skin_m);
  require(probes.slice_thickness_m >= d_min, "probes.slice_thickness_m",
          "slices at least one grain diameter thick [m]", probes.slice_thickness_m);

  // The periodic cell, as the packing will build it, must be at least three
  // neighbour cells (largest diameter + skin) wide: the neighbour list needs it
  // so that a pair touches through one periodic image only. Checked here so that
  // a zero-width or too narrow cell fails at its key, before anything is built.
  const double reach = 3 * (d_max + n.skin_m);
  double column_mass_kg = 0;
  if (p.kind == PackingKind::hcp) {
    const double lx = p.sites_x * p.diameter_m, ly = p.sites_y * p.diameter_m * std::sqrt(3.0) / 2.0;
    require(lx >= reach, "packing.sites_x",
            "enough sites for a periodic cell at least 3 x (diameter + skin) = " + format_value(reach) +
                " m wide (sites_x x diameter_m)",
            p.sites_x);
    require(ly >= reach, "packing.sites_y",
            "enough rows for a periodic cell at least 3 x (diameter + skin) = " + format_value(reach) +
                " m deep (sites_y x diameter_m x sqrt(3)/2)",
            p.sites_y);
    column_mass_kg = static_cast<double>(p.sites_x) * p.sites_y * p.layers *
                     dem::sphere_mass(0.5 * p.diameter_m, material.density_kg_m3);
  } else if (p.kind == PackingKind::file) {
    const LammpsBox& b = p.data->box;
    for (double w : {b.xhi - b.xlo, b.yhi - b.ylo})
      if (!(w >= reach))
        throw ConfigError("packing.file",
                          "a periodic cell at least 3 x (largest diameter + skin) = " + format_value(reach) +
                              " m wide and deep (the data file's x-y box)",
                          format_value(b.xhi - b.xlo) + " m x " + format_value(b.yhi - b.ylo) + " m in " + p.file);
    for (double m : p.data->grains.mass) column_mass_kg += m;
  } else {
    // The random packing's square cell holds the grains' volume at the settled
    // packing fraction over the target height (column/initial_column.cpp).
    const double volume = random_grain_volume_m3(p);
    const double side = cell_width_m(*this);
    if (!(side >= reach))
      throw ConfigError("packing.grains",
                        "enough grains for a periodic cell at least 3 x (largest diameter + skin) = " +
                            format_value(reach) + " m wide at the target height",
                        std::to_string(p.grains) + " grains give a cell of " + format_value(side) + " m");
    column_mass_kg = volume * material.density_kg_m3;
  }
  require(pr.piston_mass_kg <= kMaxPistonToColumnMass * column_mass_kg, "protocol.piston_mass_kg",
          "a piston mass in [0, 1000 x the column's mass " + format_value(column_mass_kg) + " kg] [kg]",
          pr.piston_mass_kg);

  // The wave phase's step, from the two smallest grains colliding at the kick
  // speed (the protocol adds the static overlap's speed, which only shortens
  // it): it must be positive and leave a record of a bounded number of steps.
  const double r_min = 0.5 * d_min, m_min = dem::sphere_mass(r_min, material.density_kg_m3);
  const double t_c = dem::hertz_collision_time(0.5 * m_min, 0.5 * r_min, material.effective_modulus_pa(),
                                               pr.kick_speed_m_s);
  const double t_r = dem::rayleigh_time(r_min, material);
  const double max_stable = std::min(t_c / 10, t_r);
  if (n.time_step_s) {
    require(*n.time_step_s <= max_stable, "numerics.time_step_s",
            "a time step <= " + format_value(max_stable) + " s (a tenth of the collision time " + format_value(t_c) +
                " s at the kick speed, at most the Rayleigh time " + format_value(t_r) + " s)",
            *n.time_step_s);
    require(pr.record_s / *n.time_step_s <= kMaxRecordSteps, "numerics.time_step_s",
            "a time step >= protocol.record_s / 1e9 = " + format_value(pr.record_s / kMaxRecordSteps) +
                " s (at most 1e9 steps in the record)",
            *n.time_step_s);
  }
  const double dt = n.time_step_s ? *n.time_step_s : std::min(n.time_step_fraction * t_c, t_r);
  require(finite_positive(dt) && pr.record_s / dt <= kMaxRecordSteps, "protocol.record_s",
          "a record of at most 1e9 time steps of " + format_value(dt) + " s (the step at the kick speed)",
          pr.record_s);
}

dem::ContactModel ColumnScene::contact_model(double restitution, bool ledger) const {
  dem::ContactModel m;
  m.material = material;
  m.restitution = restitution;
  m.tangential = contact.tangential;
  m.tangential_stiffness_n_m = contact.tangential_stiffness_n_m;
  m.tangential_damping_ratio = contact.tangential_damping_ratio;
  m.tensile_strength_pa = contact.tensile_strength_pa;
  m.energy_ledger = ledger;
  return m;
}

double random_grain_volume_m3(const PackingSpec& p) {
  // E[d^3] for d uniform in [a, b]: (b^4 - a^4) / (4 (b - a)).
  const double a = p.diameter_min_m, b = p.diameter_max_m;
  const double mean_cube = b > a ? (b * b * b * b - a * a * a * a) / (4 * (b - a)) : a * a * a;
  return p.grains * std::numbers::pi / 6 * mean_cube;
}

double cell_width_m(const ColumnScene& scene) {
  const PackingSpec& p = scene.packing;
  if (p.kind == PackingKind::hcp) return p.sites_x * p.diameter_m;
  if (p.kind == PackingKind::file) return p.data ? p.data->box.xhi - p.data->box.xlo : 0.0;
  // The square cell holds the grains' volume at the settled packing fraction
  // over the target height.
  return std::sqrt(random_grain_volume_m3(p) / (p.settled_packing_fraction * p.target_height_m));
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
