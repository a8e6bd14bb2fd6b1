// The container: a cell periodic in x and y, a flat solid bottom, and a flat top
// wall that is absent, fixed, moved on a prescribed path, or a piston imposing a
// pressure. Walls use the grains' contact law (a sphere of infinite radius and mass).
#pragma once

#include <vector>

namespace regoseis::dem {

/// Piecewise-linear wall trajectory z(t) through knots (time_s, z_m); constant
/// velocity between knots, at rest at the last knot's height after it.
struct WallPath {
  std::vector<double> time_s;  // strictly increasing [s]
  std::vector<double> z_m;     // [m]
  double position(double t) const;
  double velocity(double t) const;  // dz/dt on the segment holding t [m/s]
  void validate() const;
};

/// A top wall driven by a set pressure: M dv/dt = F_grains - P A - c v + M g_z,
/// the last term only when it feels gravity (a lid that settles with the grains).
/// The damping c is chosen by the caller, e.g. near the critical damping of the
/// column's lowest mode (see column/protocol).
struct Piston {
  double pressure_pa = 0;     // P [Pa], >= 0
  double mass_kg = 0;         // M [kg], > 0
  double damping_n_s_m = 0;   // c [N s/m], >= 0
  bool feels_gravity = false;
};

enum class TopWallMode { none, fixed, path, piston };

struct TopWall {
  TopWallMode mode = TopWallMode::none;
  double z = 0;      // height of the wall's face [m]
  double v = 0;      // vertical velocity [m/s] (half-step value inside a step)
  double v_predicted = 0;  // velocity at the force evaluation, for the dashpots (force_loop.hpp: GrainKinematics)
  double accel = 0;  // last acceleration [m/s^2] (piston)
  double grain_force_n = 0;  // upward force the grains exert on it, last step [N]
  WallPath path;
  Piston piston;
};

struct Domain {
  double lx = 0, ly = 0;  // periodic cell [m], > 0
  double bottom_z = 0;    // height of the bottom wall's face [m]
  TopWall top;

  double area() const { return lx * ly; }
  bool has_top() const { return top.mode != TopWallMode::none; }
  /// Throws ConfigError for a non-positive cell or an inconsistent top wall.
  void validate() const;
};

}  // namespace regoseis::dem
