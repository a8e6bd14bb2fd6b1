// When to spread a loop over threads. Results never depend on the thread count
// (no floating-point reductions), so this is purely a speed decision: below a
// thousand items a parallel region costs more than it saves.
#pragma once

namespace regoseis::dem {

inline constexpr int kMinParallelItems = 1024;
/// Wall contacts are heavier per item (and serial work caps the speed-up).
inline constexpr int kMinParallelWallItems = 64;

}  // namespace regoseis::dem
