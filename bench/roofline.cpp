// The roofline's measurements (docs/performance.md, "Roofline"): what this
// CPU allows (memory bandwidth at the pair phase's working set, for its own
// mix of streams, beyond the caches, and in each core's own caches; the
// grains' records loaded through the pairs' indices; vector multiply-add and
// square-root/divide throughput, with the project's own flags: -O3
// -march=native -ffp-contract=off, so a multiply and an add are two
// instructions, as in the pair loop), and the phases of a step
// that the step's own benchmarks do not time alone: the pair phase and the
// slice probe; and what opening a team of threads costs against a barrier in
// one. Each on 1 and 2 threads.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem_core/force_loop.hpp"
#include "dem_core/pair_geometry.hpp"
#include "dem_core/probes/slice_energy.hpp"
#include "dem_core/simulation.hpp"
#include "reference_simulation.hpp"
#include "validation/reference_column.hpp"

namespace {

using namespace regoseis;

void set_threads(benchmark::State& state) { omp_set_num_threads(static_cast<int>(state.range(0))); }

/// The reference column after its warm-up, its kinematics packed as the pair
/// loop reads them (GrainKinematics).
struct PackedColumn {
  dem::Simulation sim;
  dem::ForceWorkspace ws;
  const dem::NeighborList& neighbors() const { return sim.neighbors(); }
  std::int32_t pairs() const { return static_cast<std::int32_t>(sim.neighbors().pairs()); }
};
PackedColumn packed_column() {
  PackedColumn c{bench::reference_after_warmup(), {}};
  dem::pack_kinematics(c.sim.particles(), c.sim.settings().time_step_s, c.ws);
  return c;
}

// ------------------------------------------------------------- the ceilings

/// STREAM's triad a = b + s c over three arrays of `range(1)` KiB in all:
/// 24 bytes an element moved (the store's read for ownership not counted, as
/// STREAM does). 4 MiB is the pair phase's working set on the reference
/// column (21 330 pairs, about 150 bytes each, and 3600 grains' kinematics).
void BM_Triad(benchmark::State& state) {
  set_threads(state);
  const auto n = static_cast<std::int64_t>(state.range(1)) * 1024 / 24;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  double* __restrict pa = a.data();
  const double* __restrict pb = b.data();
  const double* __restrict pc = c.data();
  const double s = 0.5;
  for (auto _ : state) {
#pragma omp parallel for simd schedule(static)
    for (std::int64_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
    benchmark::DoNotOptimize(pa);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * n * 24);
}
BENCHMARK(BM_Triad)
    ->ArgsProduct({{1, 2}, {4096, 512 * 1024}})
    ->ArgNames({"threads", "KiB"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

/// The same triad on each core's own arrays of `range(1)` KiB, passed over
/// many times inside one parallel region (no team to open, no data shared):
/// whether two threads get twice one core's cache bandwidth. 384 KiB stays in
/// a core's second-level cache on the host of docs/performance.md; 3 MiB a
/// thread goes to the shared third level.
void BM_CoreTriad(benchmark::State& state) {
  set_threads(state);
  const int threads = static_cast<int>(state.range(0));
  const auto n = static_cast<std::int64_t>(state.range(1)) * 1024 / 24;
  const std::int64_t rounds = std::max<std::int64_t>(1, (std::int64_t{64} << 20) / (n * 24));
  std::vector<std::vector<double>> arrays(3 * threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();  // each thread touches its own arrays first
    arrays[3 * t].assign(n, 0.0), arrays[3 * t + 1].assign(n, 1.0), arrays[3 * t + 2].assign(n, 2.0);
  }
  for (auto _ : state) {
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      double* __restrict pa = arrays[3 * t].data();
      const double* __restrict pb = arrays[3 * t + 1].data();
      const double* __restrict pc = arrays[3 * t + 2].data();
      for (std::int64_t r = 0; r < rounds; ++r) {
#pragma omp simd
        for (std::int64_t i = 0; i < n; ++i) pa[i] = pb[i] + 0.5 * pc[i];
        benchmark::DoNotOptimize(pa);
        benchmark::ClobberMemory();
      }
    }
  }
  state.SetBytesProcessed(state.iterations() * threads * rounds * n * 24);
}
BENCHMARK(BM_CoreTriad)
    ->ArgsProduct({{1, 2}, {384, 3072}})
    ->ArgNames({"threads", "KiB"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

/// Independent multiply-then-add chains (x = x m + a), 16 vectors of 8 doubles
/// a thread so that the adders' latency is hidden: the peak rate of the
/// arithmetic the pair loop does. Items are flops (two an update).
void BM_MulAddPeak(benchmark::State& state) {
  set_threads(state);
  constexpr int kLanes = 128, kRounds = 32768;
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
#pragma omp parallel num_threads(threads)
    {
      alignas(64) double x[kLanes];
      for (int l = 0; l < kLanes; ++l) x[l] = 1.0 + 1e-3 * l;
      const double m = 0.999999, add = 1e-6;
      for (int r = 0; r < kRounds; ++r) {
#pragma omp simd aligned(x : 64)
        for (int l = 0; l < kLanes; ++l) x[l] = x[l] * m + add;
      }
      benchmark::DoNotOptimize(x);
    }
  }
  state.SetItemsProcessed(state.iterations() * threads * kLanes * kRounds * 2);
}
BENCHMARK(BM_MulAddPeak)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

/// Independent chains of one square root and one division (x = 1 / (sqrt(x)
/// + 1), which stays near 0.57): the pair loop needs four of each a pair.
/// Items are square roots plus divisions.
void BM_SqrtDivPeak(benchmark::State& state) {
  set_threads(state);
  constexpr int kLanes = 128, kRounds = 4096;
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
#pragma omp parallel num_threads(threads)
    {
      alignas(64) double x[kLanes];
      for (int l = 0; l < kLanes; ++l) x[l] = 0.5 + 1e-3 * l;
      for (int r = 0; r < kRounds; ++r) {
#pragma omp simd aligned(x : 64)
        for (int l = 0; l < kLanes; ++l) x[l] = 1.0 / (std::sqrt(x[l]) + 1.0);
      }
      benchmark::DoNotOptimize(x);
    }
  }
  state.SetItemsProcessed(state.iterations() * threads * kLanes * kRounds * 2);
}
BENCHMARK(BM_SqrtDivPeak)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

/// Indexed loads one double at a time: for each of the reference column's
/// pairs in its order (grain i by row, its partner j), the ten doubles of
/// both grains' packed kinematics (GrainKinematics, 96 bytes a grain, 3600
/// grains: 345 KB, in the core's own cache), summed so that nothing is
/// dropped; the vectoriser makes gathers of them. Items are doubles loaded
/// through an index.
void BM_GatherPeak(benchmark::State& state) {
  set_threads(state);
  const PackedColumn c = packed_column();
  const dem::NeighborList& nl = c.neighbors();
  const std::int32_t np = c.pairs();
  const dem::GrainKinematics* __restrict kin = c.ws.kin.data();
  const std::int32_t* __restrict row = nl.row.data();
  const std::int32_t* __restrict partner = nl.partner.data();
  std::vector<double> out(static_cast<std::size_t>(np));
  double* __restrict o = out.data();
  for (auto _ : state) {
#pragma omp parallel for simd schedule(static)
    for (std::int32_t q = 0; q < np; ++q) {
      const dem::GrainKinematics& a = kin[row[q]];
      const dem::GrainKinematics& b = kin[partner[q]];
      o[q] = a.x + a.y + a.z + a.radius + a.ux + a.uy + a.uz + a.uwx + a.uwy + a.uwz + b.x + b.y + b.z +
             b.radius + b.ux + b.uy + b.uz + b.uwx + b.uwy + b.uwz;
    }
    benchmark::DoNotOptimize(o);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * np * 20);
}
BENCHMARK(BM_GatherPeak)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

/// The same records loaded whole: for each of the reference column's pairs,
/// both grains' GrainKinematics as three rows of four doubles (the way the
/// pair loop's first pass reads them, dem_core/pair_geometry.cpp), summed into
/// four accumulators a thread so that nothing is dropped and nothing stored.
/// Items are pairs.
void BM_RecordLoadPeak(benchmark::State& state) {
  typedef double Four __attribute__((vector_size(32)));
  set_threads(state);
  const PackedColumn c = packed_column();
  const dem::NeighborList& nl = c.neighbors();
  const std::int32_t np = c.pairs();
  const Four* __restrict rows = reinterpret_cast<const Four*>(c.ws.kin.data());
  const std::int32_t* __restrict row = nl.row.data();
  const std::int32_t* __restrict partner = nl.partner.data();
  for (auto _ : state) {
#pragma omp parallel
    {
      Four acc[4] = {};
#pragma omp for schedule(static)
      for (std::int32_t q = 0; q < np; ++q) {
        const Four* a = rows + 3 * row[q];
        const Four* b = rows + 3 * partner[q];
        acc[q & 3] += ((a[0] + a[1]) + (a[2] + b[0])) + (b[1] + b[2]);
      }
      benchmark::DoNotOptimize(acc);
    }
  }
  state.SetItemsProcessed(state.iterations() * np);
}
BENCHMARK(BM_RecordLoadPeak)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

/// The pair phase's own streams, with no arithmetic to speak of: for each of
/// the reference column's pairs, what the laws' pass reads (the two law
/// constants and the spring, 40 bytes; the pair's indices and image, 10) and
/// writes (the spring, the force, the overlap and both torques, 104 bytes), in
/// the force loop's staggered per-pair arrays. The memory ceiling of that
/// mix, stores outnumbering loads two to one, where the triad has one store
/// to two loads. Bytes are the 154 a pair (stores' reads for ownership not
/// counted, as the triad does).
void BM_PairStreamPeak(benchmark::State& state) {
  set_threads(state);
  const dem::Simulation sim = bench::reference_after_warmup();
  const dem::NeighborList& nl = sim.neighbors();
  const auto np = static_cast<std::int32_t>(nl.pairs());
  const auto n = static_cast<std::size_t>(np);
  std::vector<dem::PairArray> in(5, dem::PairArray(n, 1.0)), out(10, dem::PairArray(n, 0.0));
  const double* __restrict k = in[0].data();
  const double* __restrict c = in[1].data();
  double* __restrict sx = in[2].data();
  double* __restrict sy = in[3].data();
  double* __restrict sz = in[4].data();
  // One restrict name an array: through an array of pointers GCC cannot
  // prove them distinct, and would not vectorise the loop.
  double* __restrict o0 = out[0].data();
  double* __restrict o1 = out[1].data();
  double* __restrict o2 = out[2].data();
  double* __restrict o3 = out[3].data();
  double* __restrict o4 = out[4].data();
  double* __restrict o5 = out[5].data();
  double* __restrict o6 = out[6].data();
  double* __restrict o7 = out[7].data();
  double* __restrict o8 = out[8].data();
  double* __restrict o9 = out[9].data();
  const std::int32_t* __restrict row = nl.row.data();
  const std::int32_t* __restrict partner = nl.partner.data();
  const std::int8_t* __restrict shx = nl.shift_x.data();
  const std::int8_t* __restrict shy = nl.shift_y.data();
  for (auto _ : state) {
#pragma omp parallel for simd schedule(static)
    for (std::int32_t q = 0; q < np; ++q) {
      const double t = static_cast<double>(row[q] + partner[q] + shx[q] + shy[q]);
      const double a = k[q] + t, b = c[q];
      sx[q] *= 0.5, sy[q] *= 0.5, sz[q] *= 0.5;
      o0[q] = a, o1[q] = b, o2[q] = a + b, o3[q] = a - b, o4[q] = -a, o5[q] = -b, o6[q] = a * b;
      o7[q] = 2 * a, o8[q] = 2 * b, o9[q] = b - a;
    }
    benchmark::DoNotOptimize(o0);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * np * 154);
}
BENCHMARK(BM_PairStreamPeak)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

/// A sweep shaped like the drift's over the reference column's grains: one
/// loop updating 10 arrays of 3600 doubles from 10 others (20 streams), each
/// thread its static half, its slowest thread timed (manual time) after the
/// team has written 4 MiB of other data, as the pair phase does between two
/// drifts; range(1) = 0 leaves the 4 MiB out (docs/performance.md, "Threads").
void BM_SweepAfterOtherData(benchmark::State& state) {
  set_threads(state);
  const int threads = static_cast<int>(state.range(0));
  constexpr int kGrains = 3600, kArrays = 10;
  std::vector<std::vector<double>> a(kArrays, std::vector<double>(kGrains, 1.0)),
      b(kArrays, std::vector<double>(kGrains, 2.0));
  std::vector<double> other(state.range(1) != 0 ? (std::size_t{4} << 20) / sizeof(double) : 0, 1.0);
  const auto n_other = static_cast<std::int64_t>(other.size());
  double* pa[kArrays];
  const double* pb[kArrays];
  for (int k = 0; k < kArrays; ++k) pa[k] = a[k].data(), pb[k] = b[k].data();
  for (auto _ : state) {
#pragma omp parallel for simd num_threads(threads) schedule(static)
    for (std::int64_t i = 0; i < n_other; ++i) other[i] += 1e-9;
    double slowest = 0;  // the slowest thread's sweep, the team's opening left out
#pragma omp parallel num_threads(threads) reduction(max : slowest)
    {
      const double t0 = omp_get_wtime();
      const int t = omp_get_thread_num();
      const int lo = kGrains * t / threads, hi = kGrains * (t + 1) / threads;
      double* __restrict a0 = pa[0];
      double* __restrict a1 = pa[1];
      double* __restrict a2 = pa[2];
      double* __restrict a3 = pa[3];
      double* __restrict a4 = pa[4];
      double* __restrict a5 = pa[5];
      double* __restrict a6 = pa[6];
      double* __restrict a7 = pa[7];
      double* __restrict a8 = pa[8];
      double* __restrict a9 = pa[9];
      const double* __restrict b0 = pb[0];
      const double* __restrict b1 = pb[1];
      const double* __restrict b2 = pb[2];
      const double* __restrict b3 = pb[3];
      const double* __restrict b4 = pb[4];
      const double* __restrict b5 = pb[5];
      const double* __restrict b6 = pb[6];
      const double* __restrict b7 = pb[7];
      const double* __restrict b8 = pb[8];
      const double* __restrict b9 = pb[9];
#pragma omp simd
      for (int i = lo; i < hi; ++i) {
        a0[i] += 0.5 * b0[i], a1[i] += 0.5 * b1[i], a2[i] += 0.5 * b2[i], a3[i] += 0.5 * b3[i];
        a4[i] += 0.5 * b4[i], a5[i] += 0.5 * b5[i], a6[i] += 0.5 * b6[i], a7[i] += 0.5 * b7[i];
        a8[i] += 0.5 * b8[i], a9[i] += 0.5 * b9[i];
      }
      slowest = omp_get_wtime() - t0;
    }
    state.SetIterationTime(slowest);
  }
  benchmark::DoNotOptimize(a[0].data());
  state.SetBytesProcessed(state.iterations() * kArrays * kGrains * 24);
}
BENCHMARK(BM_SweepAfterOtherData)
    ->ArgsProduct({{1, 2}, {1, 0}})
    ->ArgNames({"threads", "other"})
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

/// What a team costs, the reason a step runs in one parallel region
/// (docs/performance.md, "Threads"): opening and closing an empty region, and
/// one barrier inside a region that stays open, each a thousand times an
/// iteration (the reported time is a thousand of them).
void BM_TeamOpenClose(benchmark::State& state) {
  set_threads(state);
  for (auto _ : state)
    for (int k = 0; k < 1000; ++k) {
#pragma omp parallel
      benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_TeamOpenClose)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

void BM_TeamBarrier(benchmark::State& state) {
  set_threads(state);
  for (auto _ : state) {
#pragma omp parallel
    for (int k = 0; k < 1000; ++k) {
#pragma omp barrier
      benchmark::ClobberMemory();
    }
  }
}
BENCHMARK(BM_TeamBarrier)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

// ------------------------------------------------------------- the phases

/// The pair phase alone (dem::pair_forces, the library's compiled kernel):
/// every listed pair's contact, per pair.
void BM_PairPhase(benchmark::State& state) {
  set_threads(state);
  dem::Simulation sim = bench::reference_after_warmup();
  dem::SimulationState st = sim.state();
  const dem::Domain d = sim.domain();
  const dem::AnyKernel kernel = dem::select_kernel(sim.settings().contact);
  dem::ForceWorkspace ws;
  const dem::ForceInputs in{sim.settings().time_step_s, {}, 0.0, 0.0};
  dem::pack_kinematics(st.particles, in.dt, ws);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        dem::compute_pair_forces(kernel, st.particles, st.neighbors, st.history, st.forces, d, in, ws));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(st.neighbors.pairs()));
  state.counters["contacts"] = static_cast<double>(st.neighbors.pairs());
}
BENCHMARK(BM_PairPhase)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

/// The pair phase's first pass alone: every block's loads through the grains'
/// indices into contiguous arrays (dem::gather_pair_geometry), as the pair
/// loop makes them. The pair phase less this is its laws' pass.
void BM_PairGeometry(benchmark::State& state) {
  set_threads(state);
  const PackedColumn c = packed_column();
  const dem::NeighborList& nl = c.neighbors();
  const std::int32_t np = c.pairs();
  const dem::PairIndices pairs{c.ws.kin.data(), nl.row.data(), nl.partner.data(), nl.shift_x.data(),
                               nl.shift_y.data()};
  const std::int32_t nblocks = (np + dem::kPairBlock - 1) / dem::kPairBlock;
  const double lx = c.sim.domain().lx, ly = c.sim.domain().ly;
  for (auto _ : state) {
#pragma omp parallel
    {
      dem::PairGeometry g;
#pragma omp for schedule(static)
      for (std::int32_t b = 0; b < nblocks; ++b) {
        const std::int32_t q0 = b * dem::kPairBlock;
        dem::gather_pair_geometry(pairs, lx, ly, q0, std::min(dem::kPairBlock, np - q0), g);
        benchmark::DoNotOptimize(g);
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * np);
}
BENCHMARK(BM_PairGeometry)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

/// One sample of the slice energies (the wave run's probe, every 25 steps in
/// `regoseis bench`), per grain.
void BM_SliceEnergyProbe(benchmark::State& state) {
  set_threads(state);
  const dem::Simulation sim = bench::reference_after_warmup();
  const dem::SliceEnergyProbe probe{validation::reference_column().slices};
  for (auto _ : state) benchmark::DoNotOptimize(probe.sample(sim.particles()));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.particles().size()));
}
BENCHMARK(BM_SliceEnergyProbe)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
