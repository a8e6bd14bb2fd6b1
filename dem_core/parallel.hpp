// When to spread a loop over threads. Results never depend on the thread count
// (no floating-point reductions), so this is purely a speed decision: below a
// thousand items a parallel region costs more than it saves.
#pragma once

namespace regoseis::dem {

inline constexpr int kMinParallelItems = 1024;
/// A flat wall touches one layer of grains (90 to 180 in the study's columns);
/// waking the other threads for so few costs more than it saves, most of all
/// when idle threads sleep (OMP_WAIT_POLICY=passive), so walls are shared
/// out only for boxes wide enough to put a thousand grains against them.
inline constexpr int kMinParallelWallItems = 1024;

}  // namespace regoseis::dem
