// The column's dissipation while it settles and relaxes (docs/method.md §2,
// steps 2 to 4): its slow modes measured from the contacts, the drag and the
// piston's damping sized from them, and the pace of the quasi-static ramps.
#pragma once

#include "column/cursor.hpp"
#include "column/scene.hpp"
#include "dem_core/simulation.hpp"

namespace regoseis::column::detail {

/// The column's slow modes, measured from its contacts (the affine estimate of
/// its constrained modulus; dissipation.cpp gives the formula).
ColumnModes measured_modes(const dem::Simulation& sim, double m_col, double m_piston);

/// The column's dissipation while it relaxes, sized from its measured modes
/// (refreshed every 200 steps: they change slowly): a drag of drag_mode_fraction
/// of the lowest mode, and piston_damping_fraction of the piston's critical damping.
class Dissipation {
 public:
  Dissipation(dem::Simulation& sim, const ColumnScene& scene, ProtocolCursor& cur);
  const ColumnModes& modes();
  /// Piston at `pressure`; its weight on or off; drag and damping from the modes.
  void apply(double pressure, bool weight) { apply(pressure, weight, pr_.drag_mode_fraction * modes().lowest_rad_s); }
  /// The same for the relaxation at P, with the drag also held below
  /// sqrt(P / rho) / d, the rate at which P moves a grain by its own size (when
  /// the scene asks). The elastic rates go as P^(1/6), this one as P^(1/2): at
  /// 100 Pa the drag from the modes is ten times stronger, and a random column
  /// that must compact a little to find a static packing creeps under it instead,
  /// then collapses once the drag is off (docs/column.md, the low-pressure end).
  void apply_relaxation(double pressure);

 private:
  void apply(double pressure, bool weight, double drag);
  void measure();
  dem::Simulation& sim_;
  const ProtocolSpec& pr_;
  ProtocolCursor& cur_;
  double density_ = 0, diameter_ = 0;  // grain density [kg/m^3], mean diameter [m]
};

/// E-folds of a quasi-static ramp (gravity's release, the piston along a
/// pressure path) since its last update: one per pressure_ramp_transits column
/// transits at the current state. Marks the update.
double ramp_efolds(const dem::Simulation& sim, const ProtocolSpec& pr, Dissipation& dissipation, ProtocolCursor& cur);

}  // namespace regoseis::column::detail
