// When to spread a loop over threads. Results never depend on the thread count
// (no floating-point reductions), so this is purely a speed decision: below a
// thousand items a parallel region costs more than it saves.
#pragma once

namespace regoseis::dem {

inline constexpr int kMinParallelItems = 1024;
/// A flat wall touches one layer of grains (90 to 180 in the study's columns);
/// sharing so few out saves nothing measurable and, when idle threads sleep
/// (OMP_WAIT_POLICY=passive), costs 7% of a ledger step on two threads
/// (docs/performance.md), so walls are shared out only for boxes wide enough
/// to put a thousand grains against them.
inline constexpr int kMinParallelWallItems = 1024;

}  // namespace regoseis::dem
