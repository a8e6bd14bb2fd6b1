// Where the column protocol stands, as plain data: the phase, the loop counters
// and the few quantities each phase carries from step to step. With the
// simulation's state it is a checkpoint, from which the protocol continues bit
// for bit as if it had never stopped; RunControl is how a caller stops it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem_core/simulation.hpp"

namespace regoseis::column {

enum class Phase { settle, ramp, decompress, relax, wait, record, done };
const char* phase_name(Phase p);

/// Time spent in one phase.
struct PhaseStats {
  Phase phase;
  double simulated_s = 0;
  std::int64_t steps = 0;
  double wall_s = 0;
  // The network at the end of the phase:
  double kinetic_energy_j = 0;
  double coordination = 0;
  double top_pressure_pa = 0, bottom_pressure_pa = 0;
};

/// The column's slow modes measured from its contacts (dissipation.cpp).
struct ColumnModes {
  double lowest_rad_s = 0, piston_critical_n_s_m = 0, transit_s = 0;
};

/// Everything the protocol's phases keep between steps besides the simulation.
struct ProtocolCursor {
  Phase phase = Phase::settle;
  bool entered = false;          // the current phase's set-up has run
  // The quiet-step loop in progress (PhaseRunner):
  bool loop_active = false;
  double loop_start_s = 0;       // simulated time at the loop's start
  double loop_dt_s = 0;          // last chosen step before clamping to the end
  std::int64_t loop_count = 0;   // steps taken in the loop
  // Settling: 0 = the main settle_time_s, 1..4 = the extra chunks.
  int settle_stage = 0;
  // Ramp and decompression: the current gravity or piston pressure and the
  // simulated time of their last update.
  double gravity_now_m_s2 = 0, pressure_now_pa = 0, last_update_s = 0;
  double start_pressure_pa = 0;  // where the decompression started
  // Relaxation: consecutive steady checks and the check clock.
  int steady_checks = 0;
  int rest_attempts = 0;         // relaxations run again after an unsteady wait
  double next_check_s = 0, check_interval_s = 0;
  // The dissipation's measured modes and when they were measured.
  bool modes_valid = false;
  ColumnModes modes;
  std::int64_t modes_step = 0;
  // The column's fixed quantities.
  double column_mass_kg = 0, piston_mass_kg = 0, initial_top_m = 0;
  // The phase log: finished phases and the start of the current one.
  std::vector<PhaseStats> phases;
  double log_time_s = 0;
  std::int64_t log_step = 0;
  double wall_before_s = 0;      // wall time spent before the last resume
};

/// A resumable protocol: the cursor and the simulation it drives.
struct Checkpoint {
  ProtocolCursor cursor;
  dem::SimulationSettings settings;
  dem::SimulationState state;
};

/// How a caller steers a long run without the protocol knowing why: a stop
/// request (a signal, in cli), polled after every step; and a sink for
/// checkpoints, called on a stop and every checkpoint_interval_s of wall time.
struct RunControl {
  std::function<bool()> stop_requested;
  std::function<void(const Checkpoint&)> save_checkpoint;  // empty: no checkpoints
  double checkpoint_interval_s = 300;                       // wall seconds
  std::string resume_hint;  // how to resume, for the Interrupted message
};

}  // namespace regoseis::column
