// Hard cases for the contact history: a big and a small grain sliding past
// each other, and a 1:3 polydisperse packing, across neighbour rebuilds: a
// spring lives exactly as long as its contact. Every test prints what it
// measured (RecordProperty, and std::cout for the log); docs/accuracy.md lists them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/errors.hpp"
#include "dem_core/laws/cohesion.hpp"
#include "dem_core/laws/hertz_normal.hpp"
#include "dem_core/probes/energy.hpp"
#include "../support/measured.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

using testing::IdPair;
using testing::id_pair;
using testing::kDiameter;
using testing::kRadius;
using test::record_measured;

/// The listed pair of grains with ids a and b, or -1.
std::int32_t find_pair(const Simulation& sim, std::int64_t a, std::int64_t b) {
  const ParticleStore& p = sim.particles();
  const NeighborList& nl = sim.neighbors();
  for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i)
    for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q)
      if (id_pair(p, i, nl.partner[q]) == IdPair{std::min(a, b), std::max(a, b)}) return q;
  return -1;
}

double spring_length(const ContactMemory& m, std::int32_t q) {
  return std::sqrt(m.sx[q] * m.sx[q] + m.sy[q] * m.sy[q] + m.sz[q] * m.sz[q]);
}

struct GrazeResult {
  int contact_steps = 0, sliding_steps = 0;
  std::int64_t rebuilds_in_contact = 0;
  double max_spring = 0;
  double spring_after = 0;        // largest |s| of the pair's spring once apart [m]
  double power_after = 0;         // largest |f_t . v_t| the ledger books for the pair once apart [W]
  int listed_after = 0;           // steps apart with the pair still in the list and its power booked
  double force_after = 0;         // largest force on the small grain beyond gravity once apart [N]
  double first_spring_ratio = 0;  // re-contact: |s| / (dt |v_t|) at its first step
};

/// A small grain (radius r_small, not rotating, so it must slide) on a fixed big
/// grain (radius r_big), pressed by gravity, starting 30 degrees from the top
/// (beyond the angle of friction, atan 0.5 = 26.6 degrees) and moving down the
/// slope at 0.1 m/s: it slides down the big grain, leaves it where the normal
/// force vanishes and falls free. Then, after a forced rebuild, it is thrown back
/// at the big grain: the new contact must start a new spring.
GrazeResult graze(double r_small, double r_big) {
  const double rho = basalt().density_kg_m3, g = 9.81, theta = std::numbers::pi / 6;
  ParticleStore p;
  const double cx = 0.10, cy = 0.10, cz = 0.06;
  const double r_eff = r_small * r_big / (r_small + r_big);
  const double kn = HertzNormal::stiffness(basalt().effective_modulus_pa(), r_eff);
  const double xi = std::cbrt(std::pow(sphere_mass(r_small, rho) * g * std::cos(theta) / kn, 2.0));
  const double reach = r_small + r_big - xi;
  p.add(cx, cy, cz, r_big, rho);                                                          // id 0: fixed
  p.add(cx + reach * std::sin(theta), cy, cz + reach * std::cos(theta), r_small, rho);  // id 1
  p.inv_mass[0] = 0;
  p.inv_inertia[0] = 0;
  p.inv_inertia[1] = 0;
  p.vx[1] = 0.1 * std::cos(theta);
  p.vz[1] = -0.1 * std::sin(theta);
  const double dt = automatic_time_step(p, basalt(), 1.0).time_step_s;
  SimulationSettings s = testing::cell_settings(0.2, 0.2, testing::basalt_contacts(0.5, TangentialModel::mindlin), dt);
  s.gravity = Vec3{0, 0, -g};
  s.neighbors.skin_m = 0.1 * r_small;  // many rebuilds while in contact
  Simulation sim(s, p);
  const double mu = basalt().friction_coefficient;
  GrazeResult out;
  bool was_touching = false, parted = false;
  const std::int64_t builds0 = sim.neighbors().builds;
  std::int64_t builds_at_part = builds0;
  for (int k = 0; k < 200000 && sim.particles().z[sim.particles().index_of_ids()[1]] > cz - r_big; ++k) {
    sim.step();
    const std::int32_t q = find_pair(sim, 0, 1);
    const auto idx = sim.particles().index_of_ids();
    const bool touching = q >= 0 && sim.forces().overlap[q] > 0;
    if (touching) {
      EXPECT_FALSE(parted) << "re-captured after separating (spurious sticking) at step " << sim.step_count();
      ++out.contact_steps;
      out.max_spring = std::max(out.max_spring, spring_length(sim.history().pairs, q));
      // The pair force on the small grain: normal part and tangential part.
      const ParticleStore& pp = sim.particles();
      const std::size_t i = idx[1], j = idx[0];
      Vec3 n = pp.position(i) - pp.position(j);
      n = (1.0 / norm(n)) * n;
      const double sign = static_cast<std::size_t>(sim.neighbors().partner[q]) == i ? 1.0 : -1.0;
      const Vec3 f = sign * Vec3{sim.forces().fx[q], sim.forces().fy[q], sim.forces().fz[q]};
      const double fn = dot(f, n), ft = norm(f - fn * n);
      if (ft > (1 - 1e-9) * mu * fn) ++out.sliding_steps;
      builds_at_part = sim.neighbors().builds;
    } else if (was_touching) {
      parted = true;
    }
    if (parted) {
      const ParticleStore& pp = sim.particles();
      out.force_after = std::max({out.force_after, std::fabs(pp.fx[idx[1]]), std::fabs(pp.fy[idx[1]]),
                                  std::fabs(pp.fz[idx[1]] + pp.mass[idx[1]] * g)});
      if (q >= 0) {
        const ContactMemory& m = sim.history().pairs;
        const auto& power = sim.forces().tangential_power;  // the ledger's: no force, no power
        out.spring_after = std::max(out.spring_after, spring_length(m, q));
        if (!power.empty()) {
          out.power_after = std::max(out.power_after, std::fabs(power[q]));
          ++out.listed_after;
        }
      }
    }
    was_touching = touching;
  }
  out.rebuilds_in_contact = builds_at_part - builds0;
  EXPECT_TRUE(parted) << "the small grain must leave the big one";
  EXPECT_GT(out.listed_after, 0) << "the pair stays listed for a while once apart, so the checks above ran";

  // Throw it back at the big grain, obliquely, after a rebuild.
  sim.rebuild();
  {
    const auto idx = sim.particles().index_of_ids();
    ParticleStore& pp = sim.particles_for_update();
    const std::size_t i = idx[1];
    // Place it just apart from the big grain's side, moving in and along y.
    pp.x[i] = cx + (r_small + r_big + 0.5 * s.neighbors.skin_m) * std::cos(0.3);
    pp.y[i] = cy;
    pp.z[i] = cz + (r_small + r_big + 0.5 * s.neighbors.skin_m) * std::sin(0.3);
    pp.set_velocity(i, Vec3{-0.3 * std::cos(0.3), 0.2, -0.3 * std::sin(0.3)});
  }
  sim.rebuild();
  sim.set_gravity(Vec3{0, 0, 0});
  for (int k = 0; k < 20000; ++k) {
    // No force acts before the contact, so the velocity the step's spring sees
    // (predicted to the evaluation) is the one before the step.
    const Vec3 v_before = sim.particles().velocity(sim.particles().index_of_ids()[1]);
    sim.step();
    const std::int32_t q = find_pair(sim, 0, 1);
    if (q >= 0 && sim.forces().overlap[q] > 0) {
      const auto idx = sim.particles().index_of_ids();
      const ParticleStore& pp = sim.particles();
      Vec3 n = pp.position(idx[1]) - pp.position(idx[0]);
      n = (1.0 / norm(n)) * n;
      const Vec3 vt = v_before - dot(v_before, n) * n;
      out.first_spring_ratio = spring_length(sim.history().pairs, q) / (sim.settings().time_step_s * norm(vt));
      break;
    }
  }
  return out;
}

TEST(HardCases, BigAndSmallGrainSlidingPastEachOtherSeparateCleanlyAndDropTheirSpring) {
  // The random packing's range (2 and 3 cm) and the polydisperse extreme (1:3).
  for (const auto& [d_small, d_big] : {std::pair{0.02, 0.03}, std::pair{0.01, 0.03}}) {
    SCOPED_TRACE(std::to_string(d_small) + " on " + std::to_string(d_big) + " m");
    const GrazeResult r = graze(0.5 * d_small, 0.5 * d_big);
    EXPECT_GT(r.contact_steps, 100) << "a sustained sliding contact";
    EXPECT_GT(r.sliding_steps, r.contact_steps / 2) << "the grain slides (|f_t| = mu f_n)";
    EXPECT_GT(r.max_spring, 0);
    EXPECT_GT(r.rebuilds_in_contact, 3) << "the spring is carried over rebuilds while touching";
    EXPECT_EQ(r.spring_after, 0.0) << "no spring remembered once apart";
    EXPECT_EQ(r.power_after, 0.0) << "no tangential force, hence no power, once apart";
    EXPECT_EQ(r.force_after, 0.0) << "once apart, gravity alone acts (no spurious sticking)";
    EXPECT_NEAR(r.first_spring_ratio, 1.0, 1e-9) << "a new contact starts from zero: |s| = dt |v_t| at its first step";
    const std::string tag = "ratio_" + format_value(d_big / d_small) + "_";
    record_measured(tag + "contact_steps", r.contact_steps);
    record_measured(tag + "sliding_steps", r.sliding_steps);
    record_measured(tag + "rebuilds_in_contact", static_cast<double>(r.rebuilds_in_contact));
    record_measured(tag + "max_spring_m", r.max_spring);
    record_measured(tag + "spring_after_separation_m", r.spring_after);
    record_measured(tag + "tangential_power_after_separation_w", r.power_after);
    record_measured(tag + "steps_listed_after_separation", r.listed_after);
    record_measured(tag + "first_step_spring_over_dt_vt", r.first_spring_ratio);
  }
}

TEST(HardCases, PolydisperseOneToThreePackingKeepsSpringsOnlyOnTouchingPairsAcrossRebuilds) {
  // 240 grains of 1 to 3 cm packed at random (overlap removal) to a packing
  // fraction of 0.5 in a 12 cm periodic cell and stirred (random velocities up
  // to 0.3 m/s per component) under gravity, with Mindlin friction (e = 0.5):
  // contacts open and close all the time. Every 40 steps: a listed pair
  // that does not touch holds no memory (spring, last damping and tangential
  // force), a touching pair obeys Coulomb (|f_t| <= mu f_n, f_n >= 0), and so
  // do the walls; a forced rebuild carries every spring over by grain
  // identity, exactly, also where re-sorting swaps the roles of i and j.
  Rng rng(31);
  const double lx = 0.12, ly = 0.12;
  const double volume = 240 * std::numbers::pi / 6 * 1e-5;  // <d^3> = 1e-5 m^3 for d uniform in [1, 3] cm
  const double height = volume / (lx * ly * 0.5);
  ParticleStore p =
      relaxed_random_packing(240, 0.01, 0.03, lx, ly, 0.0, height, basalt().density_kg_m3, 1e-3, rng);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = rng.uniform(-0.3, 0.3);
    p.vy[i] = rng.uniform(-0.3, 0.3);
    p.vz[i] = rng.uniform(-0.3, 0.3);
  }
  const double dt = automatic_time_step(p, basalt(), 1.0).time_step_s;
  SimulationSettings s = testing::cell_settings(lx, ly, testing::basalt_contacts(0.5, TangentialModel::mindlin), dt);
  s.gravity = Vec3{0, 0, -9.81};
  s.neighbors.skin_m = 0.001;
  s.domain.top.mode = TopWallMode::fixed;
  s.domain.top.z = height + 0.01;
  Simulation sim(s, p);
  const double mu = basalt().friction_coefficient;
  long stale = 0, coulomb_violations = 0, touching_seen = 0, apart_seen = 0, carried = 0, flipped = 0,
       transfer_mismatch = 0;
  double worst_ratio = 0;
  long opened = 0, closed = 0;
  std::set<IdPair> touching_before;
  const std::int64_t builds0 = sim.neighbors().builds;
  const int steps = static_cast<int>(0.04 / dt);
  for (int k = 0; k < steps; ++k) {
    sim.step();
    if (k % 40 != 0) continue;
    const ParticleStore& pp = sim.particles();
    const NeighborList& nl = sim.neighbors();
    const ContactMemory& m = sim.history().pairs;
    const ContactForces& f = sim.forces();
    std::map<IdPair, std::pair<Vec3, std::int64_t>> springs;  // by ids: spring of the lower id rel. to the higher
    for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i)
      for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
        const Vec3 sq{m.sx[q], m.sy[q], m.sz[q]};
        if (!(f.overlap[q] > 0)) {
          ++apart_seen;
          stale += m.active(q);
          continue;
        }
        ++touching_seen;
        const std::size_t j = nl.partner[q];
        const Vec3 fj{f.fx[q], f.fy[q], f.fz[q]};  // on j
        Vec3 n = pp.position(j) - pp.position(i);
        n = n + Vec3{nl.shift_x[q] * lx, nl.shift_y[q] * ly, 0};
        n = (1.0 / norm(n)) * n;
        const double fn = dot(fj, n), ft = norm(fj - fn * n);
        worst_ratio = std::max(worst_ratio, ft / std::max(mu * fn, 1e-300));
        coulomb_violations += fn < 0 || ft > mu * fn * (1 + 1e-9) + 1e-15;
        const bool i_low = pp.id[i] < pp.id[j];
        springs[id_pair(pp, i, j)] = {i_low ? sq : -1.0 * sq, 0};
      }
    {
      std::set<IdPair> touching_now;
      for (const auto& [key, value] : springs) touching_now.insert(key);
      for (const IdPair& c : touching_before) opened += !touching_now.count(c);
      if (k > 0)
        for (const IdPair& c : touching_now) closed += !touching_before.count(c);
      touching_before = std::move(touching_now);
    }
    for (int w = 0; w < 2; ++w) {
      const auto& cand = w == kBottom ? nl.bottom_candidates : nl.top_candidates;
      const ContactMemory& wm = sim.history().walls[w];
      for (std::size_t c = 0; c < cand.size() && c < f.walls[w].overlap.size(); ++c)
        if (!(f.walls[w].overlap[c] > 0)) stale += wm.active(cand[c]);
    }
    if (k % 800 == 0) {
      // Forced rebuild on a copy translated by a third of a cell along x and y
      // (the physics is the same; grains change cells, so re-sorting swaps the
      // roles i, j of many pairs): the springs, looked up by ids, must be the
      // same, their sign following the pair's orientation.
      Simulation copy = sim;
      for (double& x : copy.particles_for_update().x) x += 0.011;
      for (double& y : copy.particles_for_update().y) y += 0.013;
      copy.rebuild();
      const ParticleStore& cp = copy.particles();
      const NeighborList& cl = copy.neighbors();
      const ContactMemory& cm = copy.history().pairs;
      for (std::size_t i = 0; i + 1 < cl.offsets.size(); ++i)
        for (std::int32_t q = cl.offsets[i]; q < cl.offsets[i + 1]; ++q) {
          const std::size_t j = cl.partner[q];
          const auto it = springs.find(id_pair(cp, i, j));
          const Vec3 sq{cm.sx[q], cm.sy[q], cm.sz[q]};
          if (it == springs.end()) {
            transfer_mismatch += cm.active(q);
            continue;
          }
          const bool i_low = cp.id[i] < cp.id[j];
          const Vec3 expect = it->second.first;
          const Vec3 got = i_low ? sq : -1.0 * sq;
          transfer_mismatch += !(got.x == expect.x && got.y == expect.y && got.z == expect.z);
          ++carried;
          // Orientation in the old list: did i and j swap roles?
          const std::int32_t oq = find_pair(sim, cp.id[i], cp.id[j]);
          if (oq >= 0) {
            const auto old_index = sim.particles().index_of_ids();
            flipped += sim.neighbors().row[oq] != old_index[cp.id[i]];
          }
        }
    }
  }
  EXPECT_EQ(stale, 0) << "memory left on pairs or wall contacts that do not touch";
  EXPECT_EQ(coulomb_violations, 0) << "largest |f_t| / (mu f_n): " << worst_ratio;
  EXPECT_EQ(transfer_mismatch, 0) << "springs changed by a rebuild";
  EXPECT_GT(touching_seen, 1000);
  EXPECT_GT(carried, 100);
  EXPECT_GT(sim.neighbors().builds - builds0, 20) << "the run must rebuild often";
  EXPECT_GT(opened, 100) << "contacts must open during the run for the test to mean anything";
  record_measured("pair_checks_touching", static_cast<double>(touching_seen));
  record_measured("pair_checks_apart", static_cast<double>(apart_seen));
  record_measured("contacts_opened", static_cast<double>(opened));
  record_measured("contacts_formed", static_cast<double>(closed));
  record_measured("stale_memories", static_cast<double>(stale));
  record_measured("max_ft_over_mu_fn", worst_ratio);
  record_measured("springs_carried_by_forced_rebuilds", static_cast<double>(carried));
  record_measured("of_which_orientation_swapped", static_cast<double>(flipped));
  record_measured("rebuilds", static_cast<double>(sim.neighbors().builds - builds0));
}

// ---------------------------------------------------------------------------
// Grains leaving the box.

/// A small column: 4 x 4 sites x 2 layers of touching grains between the
/// bottom and a lid (fixed, or a light piston at 100 Pa) two diameters above.

}  // namespace
}  // namespace regoseis::dem
