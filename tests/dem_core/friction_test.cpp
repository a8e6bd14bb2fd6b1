// Coulomb friction and the persistence of tangential springs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "dem_core/laws/hertz_normal.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

using testing::kRadius;

/// A non-rotating grain (inverse inertia 0) resting on the bottom wall under
/// gravity g_n, pushed along x by a body force of m g_t.
struct PushedGrain {
  Simulation sim;
  double normal_force;  // m g_n [N]
  static PushedGrain make(double g_t) {
    const double g_n = 9.81, mass = sphere_mass(kRadius, basalt().density_kg_m3);
    ParticleStore p;
    // Start at the static overlap so that nothing bounces.
    const double kn = HertzNormal::stiffness(basalt().effective_modulus_pa(), kRadius);
    const double xi = std::cbrt(std::pow(mass * g_n / kn, 2.0));
    p.add(0.05, 0.05, kRadius - xi, kRadius, basalt().density_kg_m3);
    p.inv_inertia[0] = 0;
    SimulationSettings s = testing::cell_settings(0.1, 0.1, testing::basalt_contacts(0.5, TangentialModel::mindlin),
                                                  automatic_time_step(p, basalt(), 0.1).time_step_s);
    s.gravity = Vec3{g_t, 0, -g_n};
    return PushedGrain{Simulation(s, p), mass * g_n};
  }
};

TEST(CoulombFriction, BelowLimitTheGrainSticksWithBoundedStretch) {
  const double mu = basalt().friction_coefficient;
  PushedGrain g = PushedGrain::make(0.5 * mu * 9.81);
  const double x0 = g.sim.particles().x[0];
  double max_stretch = 0, max_force_ratio = 0;
  for (int k = 0; k < 20000; ++k) {
    g.sim.step();
    const ContactMemory& m = g.sim.history().walls[kBottom];
    max_stretch = std::max(max_stretch, std::hypot(m.sx[0], m.sy[0]));
    const WallForces& w = g.sim.forces().walls[kBottom];
    max_force_ratio = std::max(max_force_ratio, std::hypot(w.fx[0], w.fy[0]) / (mu * w.fz[0]));
  }
  // Undamped tangential oscillation about the stretch F/k_t: at most twice it.
  const double kn = HertzNormal::stiffness(basalt().effective_modulus_pa(), kRadius);
  const double xi = kRadius - g.sim.particles().z[0];
  const double kt = 6 * basalt().effective_shear_modulus_pa() / basalt().effective_modulus_pa() * kn * std::sqrt(xi);
  const double push = 0.5 * mu * g.normal_force;
  EXPECT_LE(max_stretch, 2 * push / kt * 1.05);
  EXPECT_LT(max_force_ratio, 1.0) << "never slides";
  EXPECT_LT(std::fabs(g.sim.particles().x[0] - x0), 3 * push / kt) << "the grain stays put";
}

TEST(CoulombFriction, AboveLimitTheGrainSlidesWithMuN) {
  const double mu = basalt().friction_coefficient, g_t = 2 * mu * 9.81;
  PushedGrain g = PushedGrain::make(g_t);
  g.sim.run(2000);  // let the spring reach the limit
  const double v0 = g.sim.particles().vx[0], t0 = g.sim.time();
  g.sim.run(5000);
  const WallForces& w = g.sim.forces().walls[kBottom];
  EXPECT_NEAR(-w.fx[0] / (mu * w.fz[0]), 1.0, 1e-9) << "|f_t| = mu N while sliding";
  // Sliding: a = g_t - mu g_n.
  const double a = (g.sim.particles().vx[0] - v0) / (g.sim.time() - t0);
  EXPECT_NEAR(a / (g_t - mu * 9.81), 1.0, 1e-3);
}

/// A stack that rolls and slips: grain A on the bottom wall, grain B on A, a
/// fixed lid on B, all overlapping; A rolls, B slides: every contact's spring is
/// loaded. Positions offset by x0 along x.
Simulation rolling_stack(double x0) {
  const double d = 2 * kRadius, xi = 2e-6;
  ParticleStore p;
  p.add(x0, 0.05, kRadius - xi, kRadius, basalt().density_kg_m3);
  p.add(x0 + 1e-4, 0.05, kRadius - xi + d - xi, kRadius, basalt().density_kg_m3);
  p.vx[0] = 0.05;
  p.wy[0] = 0.05 / kRadius;  // rolling on the wall
  p.vx[1] = 0.08;
  p.wy[1] = -2.0;
  SimulationSettings s = testing::cell_settings(0.1, 0.1, testing::basalt_contacts(0.5, TangentialModel::mindlin), 1e-6);
  s.domain.top.mode = TopWallMode::fixed;
  s.domain.top.z = p.z[1] + kRadius - xi;
  s.neighbors.skin_m = 0.008;  // no rebuild unless forced
  return Simulation(s, p);
}

/// Force and torque on each grain, by id: {fx, fy, fz, tx, ty, tz} x 2.
std::array<double, 12> loads(const Simulation& sim) {
  const auto idx = sim.particles().index_of_ids();
  const auto& p = sim.particles();
  std::array<double, 12> out{};
  for (std::size_t id = 0; id < 2; ++id) {
    const std::size_t i = idx[id];
    const double v[] = {p.fx[i], p.fy[i], p.fz[i], p.tx[i], p.ty[i], p.tz[i]};
    for (int c = 0; c < 6; ++c) out[6 * id + c] = v[c];
  }
  return out;
}

TEST(ContactHistory, SpringSurvivesRebuildAndPeriodicSeam) {
  // Interior: forced rebuilds (re-sorting, list rebuilt, springs carried over)
  // along a whole run give the run without them.
  Simulation reference = rolling_stack(0.05);
  Simulation rebuilt = rolling_stack(0.05);
  // On the seam: B starts across it, A crosses it after ~200 steps. At every
  // 25th step a copy is rebuilt (x wraps into the cell, the pair's image
  // changes) and stepped; it must give the forces of the copy stepped without.
  // (Over a whole run the two would part at the 1e-11 level: after the wrap
  // x ~ 1e-5 rounds differently from x ~ 0.1 in x += v dt, and the sliding
  // stack amplifies that. This isolates what the history transfer does.)
  Simulation seam = rolling_stack(0.1 - 1e-5);
  std::array<double, 12> scale{}, d_rebuild{}, d_wrap{};
  double spring = 0;
  bool crossed = false;
  for (int k = 0; k < 800; ++k) {
    reference.step();
    rebuilt.step();
    if (k % 50 == 0) rebuilt.rebuild();
    if (k % 25 == 0) {
      Simulation plain = seam, wrapped = seam;
      wrapped.rebuild();
      crossed = crossed || wrapped.particles().image_x[0] != 0 || wrapped.particles().image_x[1] != 0;
      plain.step();
      wrapped.step();
      const auto c = loads(plain), e = loads(wrapped);
      for (int m = 0; m < 12; ++m) d_wrap[m] = std::max(d_wrap[m], std::fabs(c[m] - e[m]));
    }
    seam.step();
    const auto a = loads(reference), b = loads(rebuilt);
    for (int m = 0; m < 12; ++m) {
      scale[m] = std::max(scale[m], std::fabs(a[m]));
      d_rebuild[m] = std::max(d_rebuild[m], std::fabs(a[m] - b[m]));
    }
    const auto& sx = reference.history().pairs.sx;
    if (!sx.empty()) spring = std::max(spring, std::fabs(sx[0]));
  }
  EXPECT_GT(spring, 1e-9) << "the pair spring must be loaded for the test to mean anything";
  // Each force and torque component against its largest value in the run.
  double worst_rebuild = 0, worst_wrap = 0;
  for (int m = 0; m < 12; ++m) {
    if (scale[m] == 0) continue;
    worst_rebuild = std::max(worst_rebuild, d_rebuild[m] / scale[m]);
    worst_wrap = std::max(worst_wrap, d_wrap[m] / scale[m]);
  }
  EXPECT_LT(worst_rebuild, 1e-12);
  EXPECT_LT(worst_wrap, 1e-12);
  EXPECT_TRUE(crossed) << "the stack must have crossed the seam";
  EXPECT_EQ(seam.neighbors().builds, 1) << "the seam run itself never rebuilt";
  RecordProperty("rebuild_difference", std::to_string(worst_rebuild));
  RecordProperty("wrap_difference", std::to_string(worst_wrap));
}

}  // namespace
}  // namespace regoseis::dem
