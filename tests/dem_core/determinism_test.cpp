// Same inputs, same numbers: run to run, and across thread counts (forces are
// summed per contact then per grain in a fixed order, never reduced across
// threads, so 1 and 2 threads agree bit for bit -- the stated tolerance is 0).
// A step is one team of threads: each owns a block of grains, the bottom wall
// is the first thread's and the top wall the last's.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>

#include "scenes.hpp"

namespace regoseis::dem {
namespace {

/// 2000 grains (enough to run the loops in parallel), stirred and settling under
/// gravity with friction and e = 0.5: rebuilds, re-sorting, sliding, wall
/// contacts; with `piston`, under a top wall at 100 Pa that the stirred grains
/// strike, which also moves it past its skin (rebuilds for the wall).
/// `top_force_seen` is the largest grain force on the top wall [N].
Simulation settling_run(int threads, bool piston = false, double* top_force_seen = nullptr) {
  omp_set_num_threads(threads);
  Rng rng(99);
  ParticleStore p = relaxed_random_packing(2000, 0.02, 0.03, 0.2, 0.2, 0.0, 0.9, basalt().density_kg_m3, 1e-3, rng);
  for (std::size_t i = 0; i < p.size(); ++i) {  // stirred, so that grains travel past the skin
    p.vx[i] = rng.uniform(-0.5, 0.5);
    p.vy[i] = rng.uniform(-0.5, 0.5);
    p.vz[i] = rng.uniform(-0.5, 0.5);
  }
  SimulationSettings s = testing::cell_settings(
      0.2, 0.2, testing::basalt_contacts(0.5, TangentialModel::mindlin),
      automatic_time_step(p, basalt(), 2.0).time_step_s);
  s.gravity = Vec3{0, 0, -9.81};
  if (piston) {
    double top = 0, mass = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      top = std::max(top, p.z[i] + p.radius[i]);
      mass += p.mass[i];
    }
    s.domain.top.mode = TopWallMode::piston;
    s.domain.top.z = top + 1e-3;
    s.domain.top.piston = Piston{100.0, mass, 0.0};
  }
  Simulation sim(s, p);
  double seen = 0;
  for (int k = 0; k < 5000; ++k) {
    sim.step();
    seen = std::max(seen, sim.top_wall().grain_force_n);
  }
  if (top_force_seen) *top_force_seen = seen;
  return sim;
}

void expect_identical(const Simulation& a, const Simulation& b) {
  int arrays = 0;
  std::vector<const void*> pa, pb;
  a.particles().for_each_array([&](const auto& v) { pa.push_back(&v); });
  b.particles().for_each_array([&](const auto& v) { pb.push_back(&v); });
  a.particles().for_each_array([&](const auto& v) {
    using V = std::decay_t<decltype(v)>;
    const V& w = *static_cast<const V*>(pb[arrays]);
    EXPECT_EQ(v, w) << "particle array " << arrays << " differs";
    ++arrays;
  });
  EXPECT_EQ(a.history().pairs.sx, b.history().pairs.sx);
  EXPECT_EQ(a.forces().fz, b.forces().fz);
  EXPECT_EQ(a.top_wall().grain_force_n, b.top_wall().grain_force_n);
  EXPECT_EQ(a.top_wall().z, b.top_wall().z);
}

TEST(Determinism, SameInputsGiveIdenticalStates) {
  const int threads = omp_get_max_threads();
  expect_identical(settling_run(threads), settling_run(threads));
}

TEST(Determinism, OneAndTwoThreadsAgreeBitForBit) {
  const int threads = omp_get_max_threads();
  Simulation one = settling_run(1);
  Simulation two = settling_run(2);
  omp_set_num_threads(threads);
  EXPECT_GT(one.neighbors().builds, 2) << "the run must rebuild (and re-sort) to mean anything";
  expect_identical(one, two);
}

TEST(Determinism, OneAndTwoThreadsAgreeUnderAPistonBitForBit) {
  const int threads = omp_get_max_threads();
  double force_one = 0, force_two = 0;
  Simulation one = settling_run(1, true, &force_one);
  Simulation two = settling_run(2, true, &force_two);
  omp_set_num_threads(threads);
  EXPECT_GT(force_one, 0.0) << "the grains must strike the top wall to mean anything";
  EXPECT_EQ(force_one, force_two);
  expect_identical(one, two);
}

}  // namespace
}  // namespace regoseis::dem
