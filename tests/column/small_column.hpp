// A small crystal column for the column tests: 4 x 4 sites x 12 layers of
// 2.5 cm basalt (192 grains, 26 cm tall), with the study's protocol shortened
// in time (settle 0.1 s, wait 0.05 s, record 4 ms) so the suite
// stays quick; the physics checks do not depend on those lengths.
#pragma once

#include <map>

#include <optional>

#include "column/protocol.hpp"
#include "column/packing_cache.hpp"
#include "column/run_writer.hpp"
#include "column/scene.hpp"

namespace regoseis::column::testing {

inline ColumnScene small_column(double pressure_pa, double kick_m_s) {
  ColumnScene s = study_hcp_scene(pressure_pa, kick_m_s);
  s.name = "small-hcp";
  s.packing.sites_x = 4;
  s.packing.sites_y = 4;
  s.packing.layers = 12;
  s.protocol.settle_time_s = 0.1;
  s.protocol.wait_s = 0.05;
  s.protocol.record_s = 0.004;
  return s;
}

/// The small column settled at P. Settling is the expensive part, and ctest runs
/// each test in its own process, so settled columns are shared through a packing
/// cache in the build tree (emptied by the ColumnTestCache.Clear fixture before
/// the column tests run).
inline const SettledColumn& settled_small_column(double pressure_pa) {
  static std::map<double, SettledColumn> memo;
  auto it = memo.find(pressure_pa);
  if (it != memo.end()) return it->second;
  const ColumnScene scene = small_column(pressure_pa, 0.5);
  const PackingCache cache(REGOSEIS_TEST_CACHE_DIR);
  std::optional<SettledColumn> s = cache.load(scene);
  if (!s) {
    s = settle_column(scene);
    cache.store(scene, *s);
  }
  return memo.emplace(pressure_pa, std::move(*s)).first->second;
}

}  // namespace regoseis::column::testing
