// An experiment for the SIMD decision (docs/performance.md, "Explicit
// vectors"): the pair phase of the reference column's kernel (Hertz, Tsuji,
// Mindlin; no cohesion, no ledger) written with xsimd's explicit batches, the
// same operations in the same order as dem::detail::pair_contact, timed
// against the library's auto-vectorised loop on the same state. It checks
// first that it gives the library's forces bit for bit.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <variant>
#include <vector>
#include <xsimd/xsimd.hpp>

#include "dem_core/force_loop.hpp"
#include "dem_core/simulation.hpp"
#include "reference_simulation.hpp"

namespace {

using namespace regoseis;
using B = xsimd::batch<double>;
using I = xsimd::batch<std::int64_t>;
constexpr std::size_t kW = B::size;
using Mindlin = dem::ContactKernel<dem::HertzNormal, dem::MindlinTangentialSpring, dem::NoCohesion, dem::NoLedger>;

struct V3 {
  B x, y, z;
};
inline B dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// The pair phase in explicit batches; the tail (fewer than kW pairs) by the
/// library's scalar body.
void xsimd_pairs(const Mindlin& k, const dem::detail::PairStreams& s, double lx, double ly, double dt, std::int32_t np) {
  const double* kin = reinterpret_cast<const double*>(s.kin);
  constexpr std::int64_t kStride = sizeof(dem::GrainKinematics) / sizeof(double);
  const double alpha = k.normal.damping.alpha, ratio = k.tangential.ratio, mu = k.tangential.mu,
               damping_ratio = k.tangential.damping_ratio;
  const std::int32_t full = np - np % static_cast<std::int32_t>(kW);
#pragma omp parallel for schedule(static)
  for (std::int32_t q = 0; q < full; q += static_cast<std::int32_t>(kW)) {
    alignas(64) std::int64_t ri[kW], rj[kW];
    alignas(64) double shx[kW], shy[kW];
    for (std::size_t l = 0; l < kW; ++l) {
      ri[l] = s.row[q + l] * kStride;
      rj[l] = s.partner[q + l] * kStride;
      shx[l] = s.shx[q + l];
      shy[l] = s.shy[q + l];
    }
    const I ii = I::load_aligned(ri), jj = I::load_aligned(rj);
    auto gi = [&](int f) { return B::gather(kin + f, ii); };
    auto gj = [&](int f) { return B::gather(kin + f, jj); };
    const B dx = gi(0) - (gj(0) + B::load_aligned(shx) * lx);
    const B dy = gi(1) - (gj(1) + B::load_aligned(shy) * ly);
    const B dz = gi(2) - gj(2);
    const B r2 = dx * dx + dy * dy + dz * dz;
    const B rad_i = gi(3), rad_j = gj(3);
    const B rsum = rad_i + rad_j;
    const auto touching = r2 < rsum * rsum;
    const B r = xsimd::sqrt(r2);
    const B inv_r = B(1.0) / r;
    const V3 n{dx * inv_r, dy * inv_r, dz * inv_r};
    const B xi = xsimd::select(touching, rsum - r, B(0.0));
    const V3 du{gi(4) - gj(4), gi(5) - gj(5), gi(6) - gj(6)};
    const B kn = B::load_unaligned(s.k_n + q), damp_base = B::load_unaligned(s.damp_base + q);
    // Hertz with the Tsuji dashpot (laws/hertz_normal.hpp).
    const B un = dot(du, n);
    const B sq = xsimd::sqrt(xi);
    const B fe = kn * xi * sq;
    const B gamma = alpha * damp_base * xsimd::sqrt(sq);
    const B fn = xsimd::max(B(0.0), fe - gamma * un);
    V3 f{fn * n.x, fn * n.y, fn * n.z};
    // Mindlin's spring (laws/tangential_spring.hpp, coulomb_spring_step).
    const B ai = rad_i - 0.5 * xi, aj = rad_j - 0.5 * xi;
    const V3 arm{ai * gi(8) + aj * gj(8), ai * gi(9) + aj * gj(9), ai * gi(10) + aj * gj(10)};
    const V3 c1 = cross(arm, n);
    const V3 vc{du.x - c1.x, du.y - c1.y, du.z - c1.z};
    const B vn = dot(vc, n);
    const V3 vt{vc.x - vn * n.x, vc.y - vn * n.y, vc.z - vn * n.z};
    const B k_t = ratio * kn * sq, gamma_t = damping_ratio * gamma, limit = mu * fn;
    V3 sp{B::load_unaligned(s.sx + q), B::load_unaligned(s.sy + q), B::load_unaligned(s.sz + q)};
    const B sn = dot(sp, n), s2 = dot(sp, sp);
    const B turn = 1.0 + 0.5 * sn * sn / xsimd::max(s2, B(1e-300));
    sp = V3{turn * (sp.x - sn * n.x) + dt * vt.x, turn * (sp.y - sn * n.y) + dt * vt.y,
            turn * (sp.z - sn * n.z) + dt * vt.z};
    V3 ft{-(k_t * sp.x) - gamma_t * vt.x, -(k_t * sp.y) - gamma_t * vt.y, -(k_t * sp.z) - gamma_t * vt.z};
    const B f2 = dot(ft, ft);
    const auto slide = f2 > limit * limit;
    const B scale = xsimd::select(slide, limit / xsimd::sqrt(xsimd::max(f2, B(1e-300))), B(1.0));
    ft = V3{ft.x * scale, ft.y * scale, ft.z * scale};
    const B inv_kt = xsimd::select(k_t > 0.0, B(1.0) / k_t, B(0.0));
    sp.x = xsimd::select(slide, -(ft.x + gamma_t * vt.x) * inv_kt, sp.x);
    sp.y = xsimd::select(slide, -(ft.y + gamma_t * vt.y) * inv_kt, sp.y);
    sp.z = xsimd::select(slide, -(ft.z + gamma_t * vt.z) * inv_kt, sp.z);
    ft = V3{xsimd::select(touching, ft.x, B(0.0)), xsimd::select(touching, ft.y, B(0.0)),
            xsimd::select(touching, ft.z, B(0.0))};
    sp = V3{xsimd::select(touching, sp.x, B(0.0)), xsimd::select(touching, sp.y, B(0.0)),
            xsimd::select(touching, sp.z, B(0.0))};
    sp.x.store_unaligned(s.sx + q);
    sp.y.store_unaligned(s.sy + q);
    sp.z.store_unaligned(s.sz + q);
    f = V3{f.x + ft.x, f.y + ft.y, f.z + ft.z};
    const V3 c = cross(n, ft);
    (-ai * c.x).store_unaligned(s.tix + q);
    (-ai * c.y).store_unaligned(s.tiy + q);
    (-ai * c.z).store_unaligned(s.tiz + q);
    (-aj * c.x).store_unaligned(s.tjx + q);
    (-aj * c.y).store_unaligned(s.tjy + q);
    (-aj * c.z).store_unaligned(s.tjz + q);
    (-f.x).store_unaligned(s.fx + q);
    (-f.y).store_unaligned(s.fy + q);
    (-f.z).store_unaligned(s.fz + q);
    xi.store_unaligned(s.overlap + q);
  }
  if (full == np) return;
  dem::PairGeometry tail;
  dem::gather_pair_geometry(dem::detail::pair_indices(s), lx, ly, full, np - full, tail);
  for (std::int32_t q = full; q < np; ++q) dem::detail::pair_contact(k, s, &tail, dt, q, q - full);
}

dem::detail::PairStreams streams_of(const dem::ForceWorkspace& ws, const dem::NeighborList& nl, dem::ContactHistory& h,
                                    dem::ContactForces& out) {
  dem::size_outputs<Mindlin>(nl, out);
  return dem::detail::pair_streams(nl, h, out, ws.kin.data());
}

struct Case {
  dem::Simulation sim;
  dem::SimulationState st;
  dem::ForceWorkspace ws;
  Mindlin kernel;
};

Case reference_case() {
  const dem::Simulation sim = bench::reference_after_warmup();
  Case k{sim, sim.state(), {}, std::get<Mindlin>(dem::select_kernel(sim.settings().contact))};
  dem::pack_kinematics(k.st.particles, sim.settings().time_step_s, k.ws);
  return k;
}

/// The explicit batches give the library's contacts bit for bit (forces,
/// torques, overlaps and springs after one evaluation from the same state).
bool same_as_library() {
  Case a = reference_case(), b = reference_case();
  const double dt = a.sim.settings().time_step_s;
  const dem::ForceInputs in{dt, {}, 0.0, 0.0};
  dem::compute_pair_forces(a.kernel, a.st.particles, a.st.neighbors, a.st.history, a.st.forces, a.sim.domain(), in,
                           a.ws);
  const auto np = static_cast<std::int32_t>(b.st.neighbors.pairs());
  xsimd_pairs(b.kernel, streams_of(b.ws, b.st.neighbors, b.st.history, b.st.forces), b.sim.domain().lx,
              b.sim.domain().ly, dt, np);
  const auto& fa = a.st.forces;
  const auto& fb = b.st.forces;
  return fa.fx == fb.fx && fa.fy == fb.fy && fa.fz == fb.fz && fa.overlap == fb.overlap && fa.tix == fb.tix &&
         fa.tjz == fb.tjz && a.st.history.pairs.sx == b.st.history.pairs.sx &&
         a.st.history.pairs.sz == b.st.history.pairs.sz;
}

void BM_PairPhaseXsimd(benchmark::State& state) {
  static const bool same = same_as_library();
  if (!same) {
    state.SkipWithError("the explicit batches differ from the library's contacts");
    return;
  }
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Case k = reference_case();
  const auto np = static_cast<std::int32_t>(k.st.neighbors.pairs());
  const dem::detail::PairStreams s = streams_of(k.ws, k.st.neighbors, k.st.history, k.st.forces);
  for (auto _ : state) {
    xsimd_pairs(k.kernel, s, k.sim.domain().lx, k.sim.domain().ly, k.sim.settings().time_step_s, np);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * np);
  state.counters["lanes"] = static_cast<double>(kW);
}
BENCHMARK(BM_PairPhaseXsimd)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
