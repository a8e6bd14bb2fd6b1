// A column scene: everything one seismic column experiment needs (docs/method.md
// section 2), as typed, unit-named fields. Parsed from TOML at the edge
// (scene_reader.hpp); the protocol and the core never see a key.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "column/lammps_data.hpp"
#include "dem_core/contact_model.hpp"
#include "dem_core/material.hpp"

namespace regoseis::column {

// rcp and hcp are built and settled here; file is a given packing (a LAMMPS
// data file, e.g. settled elsewhere) that runs as it stands: fixed walls, no
// settling, no gravity.
enum class PackingKind { rcp, hcp, file };
const char* packing_kind_name(PackingKind k);  // "rcp", "hcp", "file"

struct PackingSpec {
  PackingKind kind = PackingKind::hcp;
  // Random packing: grains with diameters uniform in [min, max], placed at
  // random (overlap removal, packing.hpp) and settled; the periodic cell is
  // square and sized so that the settled column stands about target_height_m.
  int grains = 3120;
  double diameter_min_m = 0.02;
  double diameter_max_m = 0.03;
  double target_height_m = 0.82;
  double settled_packing_fraction = 0.60;  // used only to size the cell
  std::uint64_t seed = 1;
  // Crystal: sites_x x sites_y sites per (0001) layer, `layers` layers, ABAB.
  int sites_x = 9;
  int sites_y = 10;
  int layers = 40;
  double diameter_m = 0.025;
  // A given packing (kind file), read at the edge (scene_reader.cpp): the grains
  // in the data file's order with the scene's material density, in a periodic
  // cell from the file's x-y box (shifted to start at 0), between fixed walls.
  std::string file;                          // the data file as the scene names it
  std::shared_ptr<const LammpsData> data;    // its grains and box
  double bottom_wall_z_m = 0;                // bottom wall's face [m] (default: the file's zlo)
  double top_wall_z_m = 0;                   // top wall's face [m] (default: the file's zhi)
  /// Smallest and largest grain diameter of the packing [m].
  double smallest_diameter_m() const;
  double largest_diameter_m() const;
};

struct ContactSpec {
  dem::TangentialModel tangential = dem::TangentialModel::mindlin;
  double tangential_stiffness_n_m = 0;   // linear spring only
  double tangential_damping_ratio = 0;   // gamma_t / gamma_n
  double tensile_strength_pa = 0;        // Rumpf cohesion; 0 = cohesionless
  double settle_restitution = 0.1;       // while settling and relaxing
  double wave_restitution = 0.5;         // for the wait, the kick and the record
};

/// The protocol, in the study's order (column/protocol.hpp): settle under
/// gravity beneath the piston; release gravity slower than the column responds;
/// relax at P until steady; wait; kick; record.
struct ProtocolSpec {
  double overburden_pa = 100;         // P imposed by the piston [Pa]
  double gravity_m_s2 = 9.81;         // while settling [m/s^2]
  double settle_time_s = 0.25;        // minimum time under full gravity [s]
  // e-folding time of gravity's release and of the piston pressure along a
  // sweep's pressure path, in column transit times at the current pressure [-]
  double pressure_ramp_transits = 20;
  double relax_max_s = 2.0;           // give up (report unjammed) after this [s]
  // The relaxation may go on to this many of the pressure's rearrangement
  // times d / sqrt(P / rho) where that is longer than relax_max_s: a random
  // column's collapse to a static packing takes about as many at every P
  // (1.4 s each at 1 Pa, 0.14 s at 100 Pa); 0: off [-]
  double relax_max_rearrangement_times = 0;
  double wait_s = 0.5;                // after settling is finished, before the kick [s]
  double kick_speed_m_s = 0.5;        // downward speed given to the top grains [m/s]
  double kick_depth_radii = 1.5;      // grains within this many own radii of the piston
  double record_s = 0.015;            // recorded after the kick [s]
  double sample_interval_s = 5e-5;    // probe clock [s]
  // Steady state (all must hold): kinetic energy per grain below
  // steady_kinetic_j_per_grain... relative to P d^3; piston speed below
  // steady_piston_speed_m_s; top and bottom wall forces within
  // steady_wall_force_tolerance; mean coordination above steady_min_coordination.
  double steady_kinetic_fraction = 1e-6;    // sum KE / (P A H) [-]
  double steady_piston_speed_m_s = 1e-5;    // [m/s]
  double steady_wall_force_tolerance = 0.02;  // |F_top - F_bottom| / (P A) [-]
  double steady_min_coordination = 3.0;     // [-]
  // Static equilibrium: mean unbalanced force over mean contact force below
  // this (PackingState::unbalanced_force_ratio); 0 leaves it unchecked [-]
  double steady_unbalanced_force_ratio = 1e-4;
  // Quiet relative to the kick as well: kinetic energy below this fraction of
  // the energy a kick at steady_kick_speed_m_s gives the grains it would kick.
  // Motion left in the column when the kick comes is dissipated during the
  // record and booked as the kick's; at high P the P A H limit alone admits
  // more than a slow kick carries. 0: off [-]
  double steady_kick_energy_fraction = 1e-3;
  // The kick that limit refers to; 0: this scene's kick_speed_m_s. A sweep
  // sets its slowest kick, so that all its kicks share one packing [m/s].
  double steady_kick_speed_m_s = 0;
  double piston_mass_kg = 0;                // 0: one layer of grains' mass
  // Dissipation while relaxing (off for the wait):
  double settle_drag_per_s = 30.0;          // background drag F = -c m v under gravity [1/s]
  double drag_mode_fraction = 0.2;          // afterwards: c = this x the column's lowest mode frequency [-]
  // Relaxation at P only: the drag is at most this x the rate at which the
  // pressure rearranges grains, sqrt(P / rho) / d (a column that must collapse
  // a little to find a static packing does so instead of creeping); 0: off [-]
  double drag_rearrangement_fraction = 0;
  double piston_damping_fraction = 0.05;    // of the piston's critical damping on the column [-]
  // A column not at rest after the wait (the drag off, the wave's restitution)
  // is relaxed and waited again, at most this many times [-]
  int rest_attempts = 0;
};

struct ProbeSpec {
  double slice_thickness_m = 0.05;  // horizontal slices [m]
  bool stress = true;               // container and slice stress tensors
  bool snapshots = false;           // grain positions and velocities to HDF5 + XDMF
  double snapshot_interval_s = 5e-4;
};

struct NumericsSpec {
  double time_step_fraction = 0.02;         // of the collision time in dynamic phases
  std::optional<double> time_step_s;        // override for the wave phase
  // Of the collision time at the actual state, in quiet phases. A grain in a
  // crystal has up to twelve contacts, so this must stay near the dynamic
  // fraction: at 0.05 the piston and the top layer of the crystal chattered
  // (a period-two oscillation) at 100 Pa; 0.02 is stable.
  double quiet_time_step_fraction = 0.02;
  bool adaptive_quiet_steps = true;         // follow overlaps and speeds while settling and waiting
  double skin_m = 0.0025;                   // Verlet skin [m]
};

struct ColumnScene {
  std::string name;         // the file's stem, e.g. "hcp"
  std::string source_file;  // where it was read ("" when built in code)
  std::string source_text;  // the file's text, for provenance
  PackingSpec packing;
  dem::Material material = dem::basalt();
  ContactSpec contact;
  ProtocolSpec protocol;
  ProbeSpec probes;
  NumericsSpec numerics;

  /// Checks every field, naming it ("protocol.kick_speed_m_s") with its range
  /// and unit. Also checks physical consistency: a kick faster than the grain
  /// material's sound speed, a cell too narrow for the grains, more grains than fit.
  void validate() const;

  /// The contact model for a phase (restitution set; ledger on for the wave).
  dem::ContactModel contact_model(double restitution, bool ledger) const;
};

/// The grains' total volume of a random packing [m^3] (diameters uniform in
/// [min, max]) and the periodic cell's width along x [m], as
/// build_initial_column makes them (a random packing's cell is square).
double random_grain_volume_m3(const PackingSpec& p);
double cell_width_m(const ColumnScene& scene);

/// The study's scenes: its crystal (9 x 10 x 40 = 3600 grains of 2.5 cm) and
/// its random packing (3120 grains, 2-3 cm), basalt, at overburden P and kick v.
ColumnScene study_hcp_scene(double overburden_pa, double kick_speed_m_s);
ColumnScene study_rcp_scene(double overburden_pa, double kick_speed_m_s);

}  // namespace regoseis::column
