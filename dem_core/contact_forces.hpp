// Results of the last force evaluation, per contact: the force and torque each
// pair exerts on its partner grain, the overlaps, and the wall contact forces.
// Probes (stress, coordination, elastic energy) read these arrays directly.
#pragma once

#include <array>
#include <vector>

#include "dem_core/staggered_allocator.hpp"

namespace regoseis::dem {

struct WallForces {  // aligned with NeighborList::{bottom,top}_candidates
  std::vector<double> fx, fy, fz;  // force of the wall on the grain [N]
  std::vector<double> tx, ty, tz;  // torque on the grain [N m]
  std::vector<double> overlap;     // xi [m], 0 when apart
  std::vector<double> damping_power, tangential_power;  // power on the grain now [W] (ledger runs)
};

struct ContactForces {
  PairArray fx, fy, fz;     // force on partner j of pair q [N]; row grain i gets minus this
  PairArray tix, tiy, tiz;  // torque on i [N m] (frictional runs)
  PairArray tjx, tjy, tjz;  // torque on j [N m] (frictional runs)
  PairArray overlap;        // xi [m], 0 when apart
  PairArray damping_power, tangential_power;  // power on the pair now [W] (ledger runs)
  std::array<WallForces, 2> walls;
};

/// Work integrals of the energy ledger (contact_model.energy_ledger). Per-grain
/// arrays follow the ParticleStore's order; every entry is the work done on the
/// grains [J] (negative when dissipating), so the budget reads
/// E_mech(t) - E_mech(0) = sum of all entries + external_work.
///
/// A contact's work over a step is the trapezoid of its power at the step's two
/// ends, (P(n) + P(n+1)) dt / 2, the power being the force on the velocities
/// that produced it (predicted to the evaluation, force_loop.hpp). Those differ
/// from the full-step velocities by (dt/2) dF/m, O(dt^2), so the work is second
/// order in dt like the step (tests/dem_core/energy_ledger_test.cpp measures
/// the order). Powers are summed per grain (its row of pairs and its walls):
/// the ledger keeps two numbers a grain between steps, none per contact, and
/// gathers no velocities beyond those the forces use.
struct EnergyLedger {
  std::vector<double> normal_damping_work;  // Tsuji dashpots, pairs (on i's row) and walls
  std::vector<double> tangential_work;      // tangential forces (springs and slip)
  std::vector<double> background_work;      // background drag (relaxation only)
  // The contacts' power at the last evaluation [W], per grain as above: sized
  // with the grains when the ledger is on, empty otherwise.
  std::vector<double> normal_damping_power, tangential_power;
  double piston_damping_work = 0;           // the piston's dashpot, on the piston
  double external_work = 0;                 // kicks and a wall moved on a prescribed path

  template <class F>
  void for_each_memory_array(F&& f) {
    f(normal_damping_power);
    f(tangential_power);
  }
};

}  // namespace regoseis::dem
