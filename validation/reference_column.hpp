// The benchmark's reference scene: an HCP column of 3600 basalt grains of 2.5 cm
// (9 x 10 sites x 40 layers, about 82 cm tall in a 22.5 x 21.7 cm periodic
// cell), every contact loaded as under a few hundred pascals, friction on, the
// top layer kicked down at 0.5 m/s. Used by `regoseis bench`, bench/ and the
// peer comparison.
#pragma once

#include "dem_core/probes/slice_energy.hpp"
#include "dem_core/simulation.hpp"

namespace regoseis::validation {

struct ReferenceColumn {
  dem::SimulationSettings settings;
  dem::ParticleStore grains;
  dem::SliceGrid slices;   // 5 cm slices from the bottom
  double pressure_pa = 0;  // vertical stress the lattice is held at
};

/// `pressure_pa`: the vertical stress the compressed lattice carries (walls
/// placed so that the column is in equilibrium); `kick_m_s`: downward speed of
/// the top layer; `time_step_s` fixed.
ReferenceColumn reference_column(double pressure_pa = 300.0, double kick_m_s = 0.5, double time_step_s = 2e-6,
                                 int nx = 9, int ny = 10, int layers = 40);

}  // namespace regoseis::validation
