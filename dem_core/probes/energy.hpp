// EnergyProbe: where the energy is. Mechanical energy (kinetic, elastic, cohesive,
// gravitational, piston) and the ledger's work integrals, so that a run can show
// that its budget closes: E_mech(t) - E_mech(0) = total work.
#pragma once

#include "dem_core/simulation.hpp"

namespace regoseis::dem {

struct EnergyBudget {
  double kinetic = 0;          // sum 1/2 m v^2 [J]
  double rotational = 0;       // sum 1/2 I w^2 [J]
  double elastic = 0;          // Hertz, sum 2/5 k_n xi^(5/2), pairs and walls [J]
  double cohesive = 0;         // cohesion potential (negative) [J]
  double gravitational = 0;    // -sum m g.x (unwrapped x), and the piston's if it feels gravity [J]
  double piston = 0;           // 1/2 M v^2 + P A z of a pressure-driven top wall [J]
  double spring = 0;           // stored in tangential springs, sum 1/2 k_t |s|^2 [J] (part of the work below)
  double damping_work = 0;     // work of the normal dashpots [J], <= 0
  double tangential_work = 0;  // work of tangential forces [J]
  double background_work = 0;  // work of background drag [J], <= 0
  double piston_damping_work = 0;  // [J], <= 0
  double external_work = 0;    // kicks and prescribed wall motion [J]

  double mechanical() const { return kinetic + rotational + elastic + cohesive + gravitational + piston; }
  double work() const {
    return damping_work + tangential_work + background_work + piston_damping_work + external_work;
  }
  /// Energy lost to friction proper: tangential work not stored in the springs.
  double friction_dissipated() const { return -tangential_work - spring; }
};

struct EnergyProbe {
  static EnergyBudget sample(const Simulation& sim);
};

}  // namespace regoseis::dem
