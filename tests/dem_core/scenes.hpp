// Small scenes shared by the dem_core tests: two-grain collisions, chains,
// lattices and random packings in a periodic cell, with the study's basalt.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "dem_core/material.hpp"
#include "dem_core/packing.hpp"
#include "dem_core/simulation.hpp"
#include "dem_core/timestep.hpp"

namespace regoseis::dem::testing {

inline constexpr double kDiameter = 0.025;  // the study's 2.5 cm grains [m]
inline constexpr double kRadius = 0.5 * kDiameter;

/// Frictionless basalt contacts with restitution e (ledger on).
inline ContactModel basalt_contacts(double e, TangentialModel t = TangentialModel::none) {
  ContactModel m;
  m.material = basalt();
  m.restitution = e;
  m.tangential = t;
  m.energy_ledger = true;
  return m;
}

/// Settings for an open-topped periodic cell lx x ly with the given step.
inline SimulationSettings cell_settings(double lx, double ly, const ContactModel& m, double dt) {
  SimulationSettings s;
  s.contact = m;
  s.domain.lx = lx;
  s.domain.ly = ly;
  s.domain.bottom_z = 0;
  s.neighbors.skin_m = 0.1 * kDiameter;
  s.time_step_s = dt;
  return s;
}

/// Effective mass of two equal basalt grains of radius r.
inline double pair_mass(double r) { return 0.5 * sphere_mass(r, basalt().density_kg_m3); }

/// A pair of grains by their ids, smaller first.
using IdPair = std::pair<std::int64_t, std::int64_t>;
inline IdPair id_pair(const ParticleStore& p, std::size_t i, std::size_t j) {
  return {std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])};
}

}  // namespace regoseis::dem::testing
