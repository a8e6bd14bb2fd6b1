// PackingProbe: the state of the granular network -- coordination number,
// packing fraction, wall forces -- the checks that a column is jammed and at
// its set pressure before it is kicked.
#pragma once

#include "dem_core/simulation.hpp"

namespace regoseis::dem {

struct PackingState {
  double coordination = 0;          // mean grain-grain contacts per grain, 2 C / N [-]
  double coordination_nonrattler = 0;  // the same over grains with >= 2 contacts (walls included) [-]
  double rattler_fraction = 0;      // grains with fewer than 2 contacts [-]
  double packing_fraction = 0;      // grain volume / (cell area x height between walls) [-]
  double bottom_force_n = 0;        // upward force of the bottom wall on the grains [N]
  double top_force_n = 0;           // force of the grains on the top wall, upward [N]
  double height_m = 0;              // top wall (or highest grain top) minus bottom [m]
  double max_overlap_ratio = 0;     // largest xi / min(R_i, R_j) [-]
  // Mean unbalanced force over mean contact force (contacts, walls and gravity;
  // not the relaxation's drag, which hides a creeping column): 0 in static
  // equilibrium, the usual DEM test for it (PFC's mechanical ratio).
  double unbalanced_force_ratio = 0;  // [-]
  // Friction mobilised: |f_t| / (mu f_n) over grain-grain contacts (0 for a
  // frictionless model; with cohesion f_n is the net normal force). A contact
  // at 1 slides; a packing whose contacts sit at the limit has lost their
  // tangential constraint and can creep.
  double mean_friction_mobilisation = 0;  // [-]
  double sliding_contact_fraction = 0;    // contacts with |f_t| >= 0.999 mu f_n [-]
};

struct PackingProbe {
  static PackingState sample(const Simulation& sim);
};

}  // namespace regoseis::dem
