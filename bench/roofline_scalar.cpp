// The roofline's ceiling for the pair phase's first pass (docs/performance.md,
// "Roofline"): loads through an index one at a time, compiled without loop
// vectorisation as dem_core/pair_geometry.cpp is (bench/CMakeLists.txt).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdint>
#include <vector>

#include "dem_core/grain_kinematics.hpp"
#include "dem_core/simulation.hpp"
#include "validation/reference_column.hpp"

namespace {

using namespace regoseis;

/// For every pair of the reference column in the list's order, the ten doubles
/// of both grains' packed kinematics copied through the pair's indices into a
/// block of 20 contiguous arrays of 128, with no arithmetic: what the load and
/// store ports allow the first pass. Items are doubles loaded through an index.
void BM_IndexedLoadPeak(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const auto c = validation::reference_column();
  dem::Simulation sim(c.settings, c.grains);
  const dem::NeighborList& nl = sim.neighbors();
  const auto np = static_cast<std::int32_t>(nl.pairs());
  dem::ForceWorkspace ws;
  dem::pack_kinematics(sim.particles(), c.settings.time_step_s, ws);
  const dem::GrainKinematics* __restrict kin = ws.kin.data();
  const std::int32_t* __restrict row = nl.row.data();
  const std::int32_t* __restrict partner = nl.partner.data();
  constexpr std::int32_t kBlock = 128;
  for (auto _ : state) {
#pragma omp parallel
    {
      alignas(64) double o[20][kBlock];
#pragma omp for schedule(static)
      for (std::int32_t q0 = 0; q0 < np; q0 += kBlock) {
        const std::int32_t m = np - q0 < kBlock ? np - q0 : kBlock;
        for (std::int32_t l = 0; l < m; ++l) {
          const dem::GrainKinematics& a = kin[row[q0 + l]];
          const dem::GrainKinematics& b = kin[partner[q0 + l]];
          o[0][l] = a.x, o[1][l] = a.y, o[2][l] = a.z, o[3][l] = a.radius, o[4][l] = a.ux;
          o[5][l] = a.uy, o[6][l] = a.uz, o[7][l] = a.uwx, o[8][l] = a.uwy, o[9][l] = a.uwz;
          o[10][l] = b.x, o[11][l] = b.y, o[12][l] = b.z, o[13][l] = b.radius, o[14][l] = b.ux;
          o[15][l] = b.uy, o[16][l] = b.uz, o[17][l] = b.uwx, o[18][l] = b.uwy, o[19][l] = b.uwz;
        }
        benchmark::DoNotOptimize(o);
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * np * 20);
}
BENCHMARK(BM_IndexedLoadPeak)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
