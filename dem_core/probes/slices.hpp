// Horizontal slices of the column (5 cm in the study), numbered from the bottom.
// Probes that report per slice (kinetic energy, stress) share this grid.
#pragma once

#include <algorithm>
#include <cmath>

namespace regoseis::dem {

struct SliceGrid {
  double z0 = 0;         // bottom of slice 0 [m]
  double thickness = 0;  // [m], > 0
  int count = 0;         // number of slices

  /// Slice holding height z, clamped into [0, count).
  int slice_of(double z) const {
    return std::clamp(static_cast<int>(std::floor((z - z0) / thickness)), 0, count - 1);
  }
  double centre(int k) const { return z0 + (k + 0.5) * thickness; }
};

/// Slices of `thickness` covering [z0, z1] (the last may stick out above z1).
inline SliceGrid make_slices(double z0, double z1, double thickness) {
  return SliceGrid{z0, thickness, std::max(1, static_cast<int>(std::ceil((z1 - z0) / thickness - 1e-9)))};
}

}  // namespace regoseis::dem
