// Results of the last force evaluation, per contact: the force and torque each
// pair exerts on its partner grain, the overlaps, and the wall contact forces.
// Probes (stress, coordination, elastic energy) read these arrays directly.
#pragma once

#include <array>
#include <vector>

namespace regoseis::dem {

struct WallForces {  // aligned with NeighborList::{bottom,top}_candidates
  std::vector<double> fx, fy, fz;  // force of the wall on the grain [N]
  std::vector<double> tx, ty, tz;  // torque on the grain [N m]
  std::vector<double> overlap;     // xi [m], 0 when apart
  std::vector<double> damping_work, tangential_work;  // this step's work [J] (ledger runs)
};

struct ContactForces {
  std::vector<double> fx, fy, fz;     // force on partner j of pair q [N]; row grain i gets minus this
  std::vector<double> tix, tiy, tiz;  // torque on i [N m] (frictional runs)
  std::vector<double> tjx, tjy, tjz;  // torque on j [N m] (frictional runs)
  std::vector<double> overlap;        // xi [m], 0 when apart
  std::vector<double> damping_work, tangential_work;  // this step's work per pair [J] (ledger runs)
  std::array<WallForces, 2> walls;
};

/// Work integrals of the energy ledger (contact_model.energy_ledger). Per-grain
/// arrays follow the ParticleStore's order; every entry is the work done on the
/// grains [J] (negative when dissipating), so the budget reads
/// E_mech(t) - E_mech(0) = sum of all entries + external_work.
struct EnergyLedger {
  std::vector<double> normal_damping_work;  // Tsuji dashpots, pairs (on i's row) and walls
  std::vector<double> tangential_work;      // tangential forces (springs and slip)
  std::vector<double> background_work;      // background drag (relaxation only)
  double piston_damping_work = 0;           // the piston's dashpot, on the piston
  double external_work = 0;                 // kicks and a wall moved on a prescribed path
};

}  // namespace regoseis::dem
