// The reference column (validation/reference_column.hpp) as every benchmark
// times it: built, then 100 steps in, so that its contacts carry their springs.
#pragma once

#include "dem_core/simulation.hpp"
#include "validation/reference_column.hpp"

namespace regoseis::bench {

inline dem::Simulation reference_after_warmup() {
  const auto c = validation::reference_column();
  dem::Simulation s(c.settings, c.grains);
  s.run(100);
  return s;
}

}  // namespace regoseis::bench
