// Google Benchmark microbenchmarks on the reference column (validation/
// reference_column.hpp): the contact kernel per contact, the neighbour build
// per grain, and a whole step per grain (also with the energy ledger, a wave
// run's step), each at 1 and 2 threads; and a step on a random packing.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "dem_core/force_loop.hpp"
#include "dem_core/material.hpp"
#include "dem_core/packing.hpp"
#include "dem_core/simulation.hpp"
#include "reference_simulation.hpp"
#include "validation/reference_column.hpp"

namespace {

using namespace regoseis;

dem::Simulation& reference_simulation() {
  static dem::Simulation sim = bench::reference_after_warmup();
  return sim;
}

/// A random packing the size of the study's random column: 3120 grains of 2 to
/// 3 cm, uniform in diameter, in its 23.2 cm periodic cell between walls 82 cm
/// apart (packing fraction 0.60), placed by overlap removal (overlaps of up to
/// 1e-3 of a radius remain); friction on, no gravity. 62% of its listed
/// pairs touch (fewer as the timed steps let those overlaps relax), against
/// 41 to 44% in the study's random column as it relaxes (and all in the crystal).
dem::Simulation& random_simulation() {
  static dem::Simulation sim = [] {
    const dem::Material m = dem::basalt();
    const int n = 3120;
    const double d_min = 0.02, d_max = 0.03, lx = 0.2323, height = 0.82;
    dem::Rng rng(1);
    dem::ParticleStore grains =
        dem::relaxed_random_packing(n, d_min, d_max, lx, lx, 0.0, height, m.density_kg_m3, 1e-3, rng);
    dem::SimulationSettings s;
    s.contact.material = m;
    s.contact.restitution = 0.1;
    s.contact.tangential = dem::TangentialModel::mindlin;
    s.domain.lx = s.domain.ly = lx;
    s.domain.bottom_z = 0;
    s.domain.top.mode = dem::TopWallMode::fixed;
    s.domain.top.z = height;
    s.neighbors.skin_m = 0.0025;  // the shipped scenes' skin
    s.time_step_s = 2e-6;
    dem::Simulation packed(s, std::move(grains));
    packed.run(100);
    return packed;
  }();
  return sim;
}

double touching_share(const dem::Simulation& sim) {
  const auto& ov = sim.forces().overlap;
  return static_cast<double>(std::count_if(ov.begin(), ov.end(), [](double o) { return o > 0; })) /
         static_cast<double>(std::max<std::size_t>(ov.size(), 1));
}

/// Times whole steps of `sim` on range(0) threads; items are particle-steps.
void time_steps(benchmark::State& state, dem::Simulation& sim) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.particles().size()));
  state.counters["grains"] = static_cast<double>(sim.particles().size());
}

void BM_FullStep(benchmark::State& state) {
  dem::Simulation sim = reference_simulation();
  time_steps(state, sim);
}
BENCHMARK(BM_FullStep)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_FullStepWithLedger(benchmark::State& state) {
  // The wave run's step: the same column with the energy ledger integrating
  // every contact's dissipated and stored work.
  const dem::Simulation& ref = reference_simulation();
  dem::SimulationSettings settings = ref.settings();
  settings.contact.energy_ledger = true;
  dem::Simulation sim(settings, ref.state());
  time_steps(state, sim);
}
BENCHMARK(BM_FullStepWithLedger)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_FullStepRandomPacking(benchmark::State& state) {
  // A quiet phase's step on a random packing (no ledger; random_simulation).
  // The share is the fixture's, read before the timed steps move the grains,
  // so that it does not depend on how many steps the benchmark chose to run.
  dem::Simulation sim = random_simulation();
  const double touching = touching_share(sim);
  time_steps(state, sim);
  state.counters["touching"] = touching;
}
BENCHMARK(BM_FullStepRandomPacking)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_ContactKernel(benchmark::State& state) {
  // The force evaluation alone (pairs, walls, gather), per contact.
  omp_set_num_threads(static_cast<int>(state.range(0)));
  dem::Simulation sim = reference_simulation();
  dem::SimulationState st = sim.state();
  dem::Domain d = sim.domain();
  const dem::AnyKernel kernel = dem::select_kernel(sim.settings().contact);
  dem::ForceWorkspace ws;
  const dem::ForceInputs in{sim.settings().time_step_s, {}, 0.0, 0.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        dem::compute_forces(kernel, st.particles, st.neighbors, st.history, st.forces, st.ledger, d, in, ws));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(st.neighbors.pairs()));
  state.counters["contacts"] = static_cast<double>(st.neighbors.pairs());
}
BENCHMARK(BM_ContactKernel)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_NeighborBuild(benchmark::State& state) {
  // Sort by cell and build the half list, per grain.
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const dem::Simulation& sim = reference_simulation();
  dem::ParticleStore p = sim.particles();
  const dem::Domain d = sim.domain();
  dem::NeighborList nl;
  for (auto _ : state) {
    dem::sort_by_cell(p, d, sim.settings().neighbors);
    dem::build_pairs(p, d, sim.settings().neighbors, nl);
    benchmark::DoNotOptimize(nl.partner.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.size()));
}
BENCHMARK(BM_NeighborBuild)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
