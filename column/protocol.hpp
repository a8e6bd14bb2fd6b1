// The seismic column protocol (docs/method.md §2): generate the packing, settle it
// under gravity beneath a pressure-controlled piston, ramp gravity away, relax at
// the overburden P until the network is steady and jammed, wait, kick the top
// grains, and record slice kinetic energies and stresses on the study's clock.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "column/cursor.hpp"
#include "column/scene.hpp"
#include "dem_core/simulation.hpp"

namespace regoseis::column {

/// One condition a phase waits for, and where it stands: it holds when
/// `value` is below `limit` (or above it, for `above`).
struct Criterion {
  std::string what;   // "kinetic energy"
  std::string unit;   // "J", "" for a ratio
  double value = 0;
  double limit = 0;
  bool above = false;
  bool holds() const { return above ? value > limit : value < limit; }
};

/// Progress of a long phase, for a progress line (cli decides how to show it).
struct Progress {
  Phase phase;
  double phase_time_s;      // simulated time into the phase
  double phase_length_s;    // expected length, or the maximum of a phase that ends on a condition; 0: no end but that
  std::int64_t steps;       // steps so far in the run
  double time_step_s;
  double wall_time_s;       // since the protocol started
  /// What a phase that ends on a condition waits for (the gravity ramp, the
  /// decompression, the relaxation's steady checks), as last measured.
  std::vector<Criterion> waiting_for{};
  int steady_in_a_row = 0, steady_needed = 0;  // the relaxation: checks passed in a row, and how many it takes
};
using ProgressCallback = std::function<void(const Progress&)>;

/// The state of the granular network before the kick (the checks that the
/// column is jammed and at its set pressure).
struct PackingReport {
  double coordination = 0;             // mean grain-grain contacts per grain
  double coordination_nonrattler = 0;  // over grains with >= 2 contacts
  double rattler_fraction = 0;
  double packing_fraction = 0;
  double height_m = 0;                 // bottom to piston face
  double top_pressure_pa = 0;          // force on the piston / area
  double bottom_pressure_pa = 0;       // force on the bottom wall / area
  double max_overlap_ratio = 0;        // largest xi / min(R_i, R_j)
  double unbalanced_force_ratio = 0;   // mean unbalanced / mean contact force (0: static equilibrium)
  double mean_friction_mobilisation = 0;  // mean |f_t| / (mu f_n) over grain contacts
  double sliding_contact_fraction = 0;    // grain contacts at the Coulomb limit
  double kinetic_energy_j = 0;         // translation and spin
  double reference_kick_energy_j = 0;  // what the steady check's reference kick would give [J]
  double piston_speed_m_s = 0;
  std::vector<double> slice_centre_m;        // bottom first
  std::vector<double> slice_vertical_stress_pa;  // sigma_zz per slice
  bool steady = false;   // every steady-state criterion held
  bool jammed = false;   // coordination above the scene's minimum
  std::string diagnosis; // in words, when not steady or not jammed
  std::vector<Criterion> criteria;  // the steady checks, value against limit (for progress)
};

/// The column after settling, relaxing and waiting: what the packing cache
/// stores. The wave phase always starts from this value, so a cached and a fresh
/// packing give bit-identical waves.
struct SettledColumn {
  dem::SimulationSettings settings;  // as at the end of the wait
  dem::SimulationState state;
  PackingReport report;
  double settle_wall_time_s = 0;     // how long settling took (from the cache: when it settled)
  std::int64_t settle_steps = 0;
  double piston_mass_kg = 0;
  double piston_damping_n_s_m = 0;   // critical damping at P (the piston gets a fraction)
  std::vector<PhaseStats> phases;
};

/// The recorded wave: samples on the probe clock from the kick (t = 0).
struct WaveRecord {
  std::vector<double> time_s;                     // sample times after the kick
  int slices = 0;
  std::vector<double> slice_centre_m;             // bottom first
  std::vector<double> slice_energy_j;             // samples x slices, row-major
  std::vector<double> container_stress_pa;        // samples x 9 (sigma, row-major)
  std::vector<double> container_pressure_pa;      // trace/3 per sample
  std::vector<double> principal_stress_pa;        // samples x 3, largest first
  std::vector<double> slice_vertical_stress_pa;   // samples x slices
  std::vector<double> piston_force_n;             // per sample
  std::vector<double> dissipated_j;               // damping + friction since the kick, per sample
  // Work the overburden did on the column since the kick: the piston's energy
  // (1/2 M v^2 + P A z) released, per sample. At high P a slow kick can set
  // off a compaction that the piston's pressure pays for many times over.
  std::vector<double> overburden_work_j;
  std::vector<double> budget_residual_j;          // E_mech - E_mech(kick) - work since the kick
  double kick_energy_j = 0;                       // kinetic energy given by the kick
  int kicked_grains = 0;
  double kick_height_m = 0;                       // mean height of the kicked grains' centres
  double time_step_s = 0;
  std::int64_t steps = 0;
  double wall_time_s = 0;
  /// The container's sigma_zz per sample [Pa] (empty without the stress probe).
  std::vector<double> container_vertical_stress_pa() const;
};

/// Builds the initial packing and the periodic cell for a scene (no settling).
struct InitialColumn {
  dem::ParticleStore grains;
  double lx = 0, ly = 0;
  double top_z = 0;   // the piston starts here
};
InitialColumn build_initial_column(const ColumnScene& scene);

/// Settles, relaxes and waits (phases settle..wait). Throws SimulationError when
/// the numerics fail. `control` may stop it (Interrupted, after a checkpoint);
/// `resume` continues from a checkpoint, bit for bit as the uninterrupted run.
SettledColumn settle_column(const ColumnScene& scene, const ProgressCallback& progress = {},
                            const RunControl& control = {}, const Checkpoint* resume = nullptr);

/// The same column at another overburden (the sweep's pressure path): from a
/// settled column, the piston pressure moves to the scene's P quasi-statically,
/// then relax and wait as in settle_column. Saves the settling under gravity.
/// A stop request interrupts it without a checkpoint (the sweep keeps the
/// packings it has reached in its cache and reruns the case).
SettledColumn repressurize(const ColumnScene& scene, const SettledColumn& from, const ProgressCallback& progress = {},
                           const RunControl& control = {});

/// Receives the grains at the kick and every snapshot interval after it.
using SnapshotCallback = std::function<void(double time_after_kick_s, const dem::ParticleStore&)>;

/// Kicks and records (phase record), starting from a settled column. A stop
/// request saves the checkpoint at the kick (record_checkpoint): the record
/// phase lasts seconds and restarts from the kick on resume.
WaveRecord run_wave(const ColumnScene& scene, const SettledColumn& settled, const ProgressCallback& progress = {},
                    const SnapshotCallback& snapshot = {}, const RunControl& control = {});

/// The checkpoint at the start of the record phase: the settled column, from
/// which settle_column(..., resume) returns at once.
Checkpoint record_checkpoint(const SettledColumn& settled);

/// A report on the network of a simulation now.
PackingReport report_packing(const dem::Simulation& sim, const ColumnScene& scene);

/// The kinetic energy a kick at the steady check's reference speed
/// (steady_kick_speed_m_s, or the scene's kick) would give the grains within
/// kick_depth_radii of their radii of the piston, as run_wave kicks them [J].
double reference_kick_energy_j(const dem::Simulation& sim, const ProtocolSpec& pr);

/// The rate at which a pressure P rearranges grains of density rho and mean
/// diameter d, sqrt(P / rho) / d [1/s]: the inverse of the time P takes to move
/// a grain by its own size from rest (P d^2 / (rho d^3) = d / t^2).
double rearrangement_rate_per_s(double pressure_pa, double density_kg_m3, double mean_diameter_m);

/// The drag rate of the relaxation at P [1/s]: drag_mode_fraction x the
/// column's lowest mode, held below drag_rearrangement_fraction x the
/// rearrangement rate when that is on (protocol step 4, docs/column.md).
double relaxation_drag_per_s(const ProtocolSpec& pr, double lowest_mode_rad_s, double pressure_pa,
                             double density_kg_m3, double mean_diameter_m);

/// How long the relaxation at P may last [s]: relax_max_s, or
/// relax_max_rearrangement_times rearrangement times where that is longer
/// (protocol step 4, docs/column.md).
double relaxation_limit_s(const ProtocolSpec& pr, double pressure_pa, double density_kg_m3, double mean_diameter_m);

/// The piston's mass and damping for a scene: a mass of one layer of grains
/// (or the scene's), and about critical damping of the piston on the column's
/// lowest mode at pressure P (a wave speed estimated from Hertz contacts in a
/// crystal at P).
struct PistonChoice {
  double mass_kg = 0;
  double damping_n_s_m = 0;
  double wave_speed_m_s = 0;       // the estimate used
  double lowest_mode_rad_s = 0;    // quarter-wave mode of the column
};
PistonChoice choose_piston(const ColumnScene& scene, const InitialColumn& column);

}  // namespace regoseis::column
