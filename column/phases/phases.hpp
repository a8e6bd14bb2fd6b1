// The protocol's phases (docs/method.md §2), one file each: settle (with the
// release of gravity), decompress, relax, wait and the wave (record). A phase
// reads and writes only the simulation and the cursor, sets itself up once
// (cursor.entered) and ends through the phase log, which moves the cursor on;
// so cursor + simulation state is a checkpoint between any two steps.
// protocol.cpp strings them together.
#pragma once

#include "column/dissipation.hpp"
#include "column/phase_runner.hpp"

namespace regoseis::column::detail {

/// What every quiet phase works on.
struct PhaseContext {
  dem::Simulation& sim;
  const ColumnScene& scene;
  ProtocolCursor& cur;
  PhaseRunner& runner;
  PhaseLog& log;
};

/// The simulation a protocol starts with, and its cursor: the scene's initial
/// column under gravity beneath the falling lid, or a given packing at the wait
/// (settle.cpp).
dem::Simulation initial_simulation(const ColumnScene& scene, ProtocolCursor& cur);

/// 1. Settle under gravity beneath the piston (settle.cpp).
void settle_phase(PhaseContext& c);
/// 2. Release gravity quasi-statically (settle.cpp).
void gravity_ramp_phase(PhaseContext& c, Dissipation& dissipation);
/// 3. Move the piston's pressure to P quasi-statically (decompress.cpp).
void decompress_phase(PhaseContext& c, Dissipation& dissipation);
/// 4. Relax at P until steady and jammed, or the limit (relax.cpp).
void relax_phase(PhaseContext& c, Dissipation& dissipation);
/// 5. Drag off, the wave's restitution, wait (wait.cpp). Returns true when the
/// column is not at rest after it and must relax again (cursor back at relax).
bool wait_phase(PhaseContext& c, Dissipation& dissipation);

}  // namespace regoseis::column::detail
