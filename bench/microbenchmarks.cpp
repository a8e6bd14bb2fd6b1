// Google Benchmark microbenchmarks on the reference column (validation/
// reference_column.hpp): the contact kernel per contact, the neighbour build
// per grain, and a whole step per grain (also with the energy ledger, a wave
// run's step), each at 1 and 2 threads.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "dem_core/force_loop.hpp"
#include "dem_core/simulation.hpp"
#include "validation/reference_column.hpp"

namespace {

using namespace regoseis;

dem::Simulation& reference_simulation() {
  static dem::Simulation sim = [] {
    const auto c = validation::reference_column();
    dem::Simulation s(c.settings, c.grains);
    s.run(100);
    return s;
  }();
  return sim;
}

void BM_FullStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  dem::Simulation sim = reference_simulation();
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.particles().size()));
  state.counters["grains"] = static_cast<double>(sim.particles().size());
}
BENCHMARK(BM_FullStep)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_FullStepWithLedger(benchmark::State& state) {
  // The wave run's step: the same column with the energy ledger integrating
  // every contact's dissipated and stored work.
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const dem::Simulation& ref = reference_simulation();
  dem::SimulationSettings settings = ref.settings();
  settings.contact.energy_ledger = true;
  dem::Simulation sim(settings, ref.state());
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.particles().size()));
  state.counters["grains"] = static_cast<double>(sim.particles().size());
}
BENCHMARK(BM_FullStepWithLedger)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMicrosecond)->UseRealTime();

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
