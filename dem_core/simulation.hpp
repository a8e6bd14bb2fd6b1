// A DEM run: grains, neighbour list, contact history, the selected kernel and a
// velocity-Verlet integrator, composed (no god object: each part is a plain
// struct with one job). Its whole state is one value, so a checkpoint restores a
// run bit for bit, and many runs can live side by side in one process.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem_core/box.hpp"
#include "dem_core/contact_forces.hpp"
#include "dem_core/contact_history.hpp"
#include "dem_core/contact_kernel.hpp"
#include "dem_core/contact_model.hpp"
#include "dem_core/force_loop.hpp"
#include "dem_core/neighbor_list.hpp"
#include "dem_core/particles.hpp"
#include "dem_core/vec3.hpp"

namespace regoseis::dem {

struct SimulationSettings {
  ContactModel contact;
  Domain domain;
  NeighborSettings neighbors;
  Vec3 gravity;                     // [m/s^2]
  double background_damping = 0;    // drag rate [1/s], F = -c m v; relaxation only
  double time_step_s = 0;           // [s], see timestep.hpp
  double overlap_limit = 0.05;      // stop when an overlap exceeds this fraction of the smaller radius

  void validate() const;  // ConfigError naming the field
};

/// Everything that evolves. Restoring it restores the run exactly.
struct SimulationState {
  ParticleStore particles;
  NeighborList neighbors;
  ContactHistory history;
  ContactForces forces;
  EnergyLedger ledger;
  TopWall top;
  double time_s = 0;
  std::int64_t step = 0;
};

class Simulation {
 public:
  /// Starts from grains at rest or moving; builds the list and evaluates the
  /// initial forces (springs not advanced).
  Simulation(SimulationSettings settings, ParticleStore grains);
  /// Continues exactly from a saved state (a checkpoint).
  Simulation(SimulationSettings settings, SimulationState state);

  /// One velocity-Verlet step (kick-drift-kick; velocities predicted to the
  /// time of the force evaluation drive the velocity-dependent forces:
  /// force_loop.hpp, ARCHITECTURE.md rule 6). Throws SimulationError on NaN,
  /// excessive overlap, or grains outside the box.
  void step();
  void run(std::int64_t steps);

  // Protocol controls: each takes effect from the next step.
  void set_gravity(Vec3 g) { s_.gravity = g; }
  void set_background_damping(double rate_per_s);
  void set_time_step(double dt_s);
  void set_top_wall(const TopWall& top);
  /// Changes a piston's pressure, damping or weight without disturbing the
  /// wall's position and motion (no rebuild). The top wall must be a piston.
  void set_piston(const Piston& piston);
  /// Replaces the contact model (e.g. restitution 0.1 -> 0.5, ledger on); keeps
  /// the history of contacts that persist.
  void set_contact_model(const ContactModel& model);
  /// Adds dv to the velocity of grains (indices); the kinetic energy added is
  /// booked as external work in the ledger.
  void add_velocity(const std::vector<std::int32_t>& grains, Vec3 dv);
  /// Forces an immediate neighbour rebuild (re-sort, wrap, history transfer).
  void rebuild();
  /// Changes the Verlet skin. The list is rebuilt in the next step, after its
  /// drift, as a displacement beyond the skin would have it; until then the
  /// forces and probes are those of the current list.
  void set_skin(double skin_m);

  const ParticleStore& particles() const { return st_.particles; }
  ParticleStore& particles_for_update() { return st_.particles; }  // caller keeps forces consistent
  const NeighborList& neighbors() const { return st_.neighbors; }
  const ContactHistory& history() const { return st_.history; }
  const ContactForces& forces() const { return st_.forces; }
  const EnergyLedger& ledger() const { return st_.ledger; }
  const TopWall& top_wall() const { return st_.top; }
  const Domain& domain() const { return domain_; }
  const SimulationSettings& settings() const { return s_; }
  const SimulationState& state() const { return st_; }
  double time() const { return st_.time_s; }
  std::int64_t step_count() const { return st_.step; }
  std::string kernel_name() const;
  /// The compiled kernel the contact model selected: its laws, for callers
  /// that evaluate them outside the step (the energy probe).
  const AnyKernel& kernel() const { return kernel_; }
  double smallest_radius() const { return r_min_; }

 private:
  void resize_memory();
  /// Contact and ledger memory sized for the settings; a ledger that had none
  /// gets last step's dissipative forces for its first trapezoid.
  void fit_memory_to_settings(bool ledger_had_memory);
  void predict_current_velocities();  // u = v, for evaluations outside a step
  /// Forces at the current positions and velocities; springs advance by dt
  /// (0 on construction and after changing the model); then velocities get
  /// the half kick `kick` with the new forces (dt/2 in a step, else 0).
  double evaluate_forces(double dt, double kick);
  void check_overlaps(double max_overlap) const;
  /// The rebuild, with `step` the step number that errors name: inside step()
  /// the positions are those of the step being taken (st_.step + 1).
  void rebuild_at(std::int64_t step);
  void check_grains(std::int64_t step) const;

  SimulationSettings s_;
  SimulationState st_;
  Domain domain_;  // s_.domain with the live top wall
  AnyKernel kernel_;
  ForceWorkspace workspace_;  // scratch, not state
  double r_min_ = 0;
};

}  // namespace regoseis::dem
