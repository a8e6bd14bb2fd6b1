// A simulation's whole state (and the settings to continue it), and a settled
// column, in an HDF5 group, bit for bit: the settled-packing cache, run files
// and checkpoints use it. Reading back gives a state that continues exactly as the original would.
#pragma once

#include "column/protocol.hpp"
#include "dem_core/simulation.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::column {

void write_state(io::H5Group& g, const dem::SimulationState& state);
dem::SimulationState read_state(const io::H5InGroup& g);

void write_settings(io::H5Group& g, const dem::SimulationSettings& settings);
dem::SimulationSettings read_settings(const io::H5InGroup& g);

/// A settled column (settings, state, the packing report, the settling's
/// cost and the piston): the packing cache's and the run file's group.
void write_settled(io::H5Group g, const SettledColumn& settled);
SettledColumn read_settled(const io::H5InGroup& g);

}  // namespace regoseis::column
