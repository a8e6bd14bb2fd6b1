// Hard cases for the core: lattices whose contacts touch exactly, whose grains
// sit on the neighbour grid's cell boundaries and on the periodic seam; strong
// cohesion under a hard kick in a cell only three neighbour cells wide; grains
// that leave the box. The contact history's hard cases are in
// history_hard_cases_test.cpp. Every test prints what it measured
// (RecordProperty, and std::cout for the log); docs/accuracy.md lists them.
//
// The elastic limit (e = 1, no friction, long run) is ElasticPacking in
// elastic_packing_test.cpp: 600 grains, 1e5 steps, energy drift < 1e-4.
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

using testing::kDiameter;
using testing::kRadius;
using testing::IdPair;
using testing::id_pair;
using test::record_measured;

/// Centre distance of listed pair q through its stored image.
double pair_distance(const Simulation& sim, std::size_t i, std::int32_t q) {
  const ParticleStore& p = sim.particles();
  const NeighborList& nl = sim.neighbors();
  const std::size_t j = nl.partner[q];
  const double dx = p.x[i] - (p.x[j] + nl.shift_x[q] * sim.domain().lx);
  const double dy = p.y[i] - (p.y[j] + nl.shift_y[q] * sim.domain().ly);
  return std::sqrt(dx * dx + dy * dy + (p.z[i] - p.z[j]) * (p.z[i] - p.z[j]));
}

/// Pairs closer than their radii sum plus `tolerance`, by minimum image
/// (brute force, every pair once).
std::set<IdPair> brute_force_contacts(const ParticleStore& p, const Domain& d, double tolerance) {
  std::set<IdPair> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      dx -= d.lx * std::round(dx / d.lx);
      dy -= d.ly * std::round(dy / d.ly);
      const double dz = p.z[i] - p.z[j];
      if (std::sqrt(dx * dx + dy * dy + dz * dz) < p.radius[i] + p.radius[j] + tolerance) out.insert(id_pair(p, i, j));
    }
  return out;
}

/// The listed pairs closer than R_i + R_j + tolerance (through their stored
/// image), and per grain id how many; fails on a pair listed twice.
std::set<IdPair> listed_contacts(const Simulation& sim, double tolerance, std::vector<int>* per_grain_by_id = nullptr) {
  const ParticleStore& p = sim.particles();
  const NeighborList& nl = sim.neighbors();
  std::set<IdPair> all, touching;
  if (per_grain_by_id) per_grain_by_id->assign(p.size(), 0);
  for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i)
    for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q) {
      const std::size_t j = nl.partner[q];
      EXPECT_TRUE(all.insert(id_pair(p, i, j)).second) << "pair " << p.id[i] << "-" << p.id[j] << " listed twice";
      if (pair_distance(sim, i, q) < p.radius[i] + p.radius[j] + tolerance) {
        touching.insert(id_pair(p, i, j));
        if (per_grain_by_id) {
          ++(*per_grain_by_id)[p.id[i]];
          ++(*per_grain_by_id)[p.id[j]];
        }
      }
    }
  return touching;
}

double max_abs_force(const ParticleStore& p) {
  double f = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    f = std::max({f, std::fabs(p.fx[i]), std::fabs(p.fy[i]), std::fabs(p.fz[i]), std::fabs(p.tx[i]),
                  std::fabs(p.ty[i]), std::fabs(p.tz[i])});
  return f;
}

double max_overlap(const Simulation& sim) {
  double xi = 0;
  for (double o : sim.forces().overlap) xi = std::max(xi, o);
  for (const auto& w : sim.forces().walls)
    for (double o : w.overlap) xi = std::max(xi, o);
  return xi;
}

/// Largest displacement and speed of any grain from positions `x0` (by id).
std::pair<double, double> motion_since(const Simulation& sim, const std::vector<Vec3>& x0) {
  const ParticleStore& p = sim.particles();
  double dmax = 0, vmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 u{p.x[i] + p.image_x[i] * sim.domain().lx, p.y[i] + p.image_y[i] * sim.domain().ly, p.z[i]};
    dmax = std::max(dmax, norm(u - x0[p.id[i]]));
    vmax = std::max({vmax, norm(p.velocity(i)), norm(p.spin(i)) * p.radius[i]});
  }
  return {dmax, vmax};
}

std::vector<Vec3> unwrapped_positions(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  std::vector<Vec3> x(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    x[p.id[i]] = Vec3{p.x[i] + p.image_x[i] * sim.domain().lx, p.y[i] + p.image_y[i] * sim.domain().ly, p.z[i]};
  return x;
}

// ---------------------------------------------------------------------------
// Exactly touching lattices.

/// The study's crystal, 4 x 4 sites x 6 layers of 2.5 cm grains at spacing = d:
/// every neighbour touches with zero overlap, the bottom layer touches the
/// bottom wall and the top layer a fixed lid.
struct TouchingHcp {
  static constexpr int kNx = 4, kNy = 4, kLayers = 6;
  HcpLattice h = hcp_lattice(kNx, kNy, kLayers, kDiameter, kDiameter, 0.0, basalt().density_kg_m3);
  SimulationSettings settings(const ContactModel& m, double dt) const {
    SimulationSettings s = testing::cell_settings(h.lx, h.ly, m, dt);
    s.domain.top.mode = TopWallMode::fixed;
    s.domain.top.z = h.top_z;
    return s;
  }
  // Contacts: 6 in-plane (3 pairs per grain) and 3 up, 3 down between layers.
  static constexpr int analytic_pairs() { return 3 * kNx * kNy * kLayers + 3 * kNx * kNy * (kLayers - 1); }
};

/// A simple cubic lattice of touching 2.5 cm grains (8 x 8 x 8, spacing = d)
/// laid on the neighbour grid: with a skin of one diameter the cutoff is 2 d and
/// the 8 d cell holds exactly 4 x 4 neighbour cells of 2 d, so every second
/// plane of grains in x, y and z lies on cell faces (its cell is decided by
/// rounding). Grains of the x = 0 plane are written at x = lx (the seam) on
/// alternate rows, likewise in y; the bottom wall is a cell below the lowest
/// layer, so the z planes fall on faces too. No walls touch.
struct GridLattice {
  static constexpr int kN = 8;
  ParticleStore grains;
  double lx = kN * kDiameter, ly = kN * kDiameter, bottom = 0;
  GridLattice() {
    const double z_first = bottom + 2 * kDiameter;
    for (int k = 0; k < kN; ++k)
      for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i) {
          const double x = (i == 0 && (j + k) % 2 == 1) ? lx : i * kDiameter;
          const double y = (j == 0 && (i + k) % 2 == 1) ? ly : j * kDiameter;
          grains.add(x, y, z_first + k * kDiameter, kRadius, basalt().density_kg_m3);
        }
  }
  SimulationSettings settings(const ContactModel& m, double dt) const {
    SimulationSettings s = testing::cell_settings(lx, ly, m, dt);
    s.domain.bottom_z = bottom;
    s.neighbors.skin_m = kDiameter;  // cutoff 2 d: cells of exactly 2 d
    return s;
  }
  // Contacts: two in-plane directions per grain, one vertical per column link.
  static constexpr int analytic_pairs() { return 2 * kN * kN * kN + kN * kN * (kN - 1); }
};

TEST(HardCases, ExactlyTouchingHcpLatticeFindsTwelveNeighboursAndStaysExactlyAtRest) {
  const TouchingHcp lat;
  const double dt = automatic_time_step(lat.h.grains, basalt(), 0.1).time_step_s;
  Simulation sim(lat.settings(testing::basalt_contacts(0.5, TangentialModel::mindlin), dt), lat.h.grains);

  // The grid is three cells wide in x and y (4 d and 3.46 d over a 1.1 d cutoff).
  const double cutoff = neighbor_cutoff(sim.particles(), sim.settings().neighbors);
  EXPECT_EQ(static_cast<int>(lat.h.lx / cutoff), 3);
  EXPECT_EQ(static_cast<int>(lat.h.ly / cutoff), 3);

  std::vector<int> per_grain;
  const std::set<IdPair> touching = listed_contacts(sim, 1e-12 * kDiameter, &per_grain);
  EXPECT_EQ(static_cast<int>(sim.neighbors().pairs()), TouchingHcp::analytic_pairs())
      << "the skin (0.1 d) reaches only the first shell (the second is at sqrt(2) d)";
  EXPECT_EQ(static_cast<int>(touching.size()), TouchingHcp::analytic_pairs()) << "every listed pair touches";
  EXPECT_EQ(touching, brute_force_contacts(sim.particles(), sim.domain(), 1e-12 * kDiameter));
  const int per_layer = TouchingHcp::kNx * TouchingHcp::kNy;
  int interior_twelve = 0;
  for (int id = 0; id < static_cast<int>(per_grain.size()); ++id) {
    const int layer = id / per_layer;
    const bool face = layer == 0 || layer == TouchingHcp::kLayers - 1;
    EXPECT_EQ(per_grain[id], face ? 9 : 12) << "grain " << id << " in layer " << layer;
    interior_twelve += !face && per_grain[id] == 12;
  }
  EXPECT_EQ(interior_twelve, per_layer * (TouchingHcp::kLayers - 2));

  // Zero overlap: round-off in the lattice coordinates at most.
  const double xi0 = max_overlap(sim), f0 = max_abs_force(sim.particles());
  EXPECT_LE(xi0, 1e-15) << "overlap of an exactly touching lattice [m]";
  const std::vector<Vec3> x0 = unwrapped_positions(sim);
  sim.run(2000);
  const auto [moved, speed] = motion_since(sim, x0);
  const double f1 = max_abs_force(sim.particles());
  // At 1e-15 m of overlap Hertz gives 1e-13 N at most: nothing a wave would see.
  EXPECT_LE(f0, 1e-12) << "spurious force at the start [N]";
  EXPECT_LE(f1, 1e-12) << "spurious force after 2000 steps [N]";
  EXPECT_LE(moved, 1e-15) << "a static touching lattice stays at rest [m]";
  EXPECT_LE(speed, 1e-12) << "[m/s]";
  record_measured("pairs_listed", static_cast<double>(sim.neighbors().pairs()));
  record_measured("interior_coordination", 12);
  record_measured("max_initial_overlap_m", xi0);
  record_measured("max_force_n", std::max(f0, f1));
  record_measured("max_displacement_after_2000_steps_m", moved);
  record_measured("max_speed_m_s", speed);
}

TEST(HardCases, GrainsOnNeighbourCellFacesAndOnThePeriodicSeamFindEveryContactOnce) {
  const GridLattice lat;
  const double dt = automatic_time_step(lat.grains, basalt(), 0.1).time_step_s;
  Simulation sim(lat.settings(testing::basalt_contacts(0.5, TangentialModel::mindlin), dt), lat.grains);
  const double cutoff = neighbor_cutoff(sim.particles(), sim.settings().neighbors);
  EXPECT_EQ(cutoff, 2 * kDiameter);
  EXPECT_EQ(std::floor(lat.lx / cutoff), 4.0) << "4 x 4 cells of exactly 2 d";

  auto check = [&](const char* when) {
    std::vector<int> per_grain;
    const std::set<IdPair> touching = listed_contacts(sim, 1e-12 * kDiameter, &per_grain);
    EXPECT_EQ(static_cast<int>(touching.size()), GridLattice::analytic_pairs()) << when;
    EXPECT_EQ(touching, brute_force_contacts(sim.particles(), sim.domain(), 1e-12 * kDiameter)) << when;
    // Every pair within the list's reach (2 d here), found once: the shells at
    // sqrt(2) d and sqrt(3) d as well. Pairs at exactly 2 d sit on the reach
    // itself and may go either way; compare below it.
    const double skin = sim.settings().neighbors.skin_m;
    const std::set<IdPair> listed_near = listed_contacts(sim, skin - 1e-9);
    EXPECT_EQ(listed_near, brute_force_contacts(sim.particles(), sim.domain(), skin - 1e-9)) << when;
    for (int id = 0; id < static_cast<int>(per_grain.size()); ++id) {
      const int layer = id / (GridLattice::kN * GridLattice::kN);
      EXPECT_EQ(per_grain[id], layer == 0 || layer == GridLattice::kN - 1 ? 5 : 6) << when << ": grain " << id;
    }
    return listed_near.size();
  };
  const std::size_t near_pairs = check("at the start");
  const double xi0 = max_overlap(sim), f0 = max_abs_force(sim.particles());
  const std::vector<Vec3> x0 = unwrapped_positions(sim);
  sim.run(500);
  sim.rebuild();  // grains already wrapped off the seam: the list is rebuilt from x = 0
  check("after steps and a rebuild");
  const auto [moved, speed] = motion_since(sim, x0);
  EXPECT_LE(xi0, 1e-15) << "[m]";
  EXPECT_LE(std::max(f0, max_abs_force(sim.particles())), 1e-12) << "[N]";
  EXPECT_LE(moved, 1e-15) << "[m]";
  EXPECT_LE(speed, 1e-12) << "[m/s]";
  int on_seam = 0;
  for (double x : lat.grains.x) on_seam += x == lat.lx;
  for (double y : lat.grains.y) on_seam += y == lat.ly;
  record_measured("grains_written_on_seam_x_eq_lx_or_y_eq_ly", on_seam);
  record_measured("contacts_found", GridLattice::analytic_pairs());
  record_measured("pairs_within_reach", static_cast<double>(near_pairs));
  record_measured("max_initial_overlap_m", xi0);
  record_measured("max_force_n", std::max(f0, max_abs_force(sim.particles())));
  record_measured("max_displacement_m", moved);
}

/// Kicks the grains whose ids are in `kicked` down at `speed` and runs `steps`;
/// returns the largest |E_mech - E_mech(0) - work| over the run relative to the
/// kick energy, and the largest kinetic energy seen in grains `far` (the wave's
/// arrival there) relative to the kick energy.
std::pair<double, double> budget_error_of_wave(Simulation& sim, const std::vector<std::int64_t>& kicked,
                                               const std::vector<std::int64_t>& far, double speed, int steps) {
  std::vector<std::int32_t> idx;
  const auto index = sim.particles().index_of_ids();
  for (std::int64_t id : kicked) idx.push_back(index[id]);
  const EnergyBudget b0 = EnergyProbe::sample(sim);
  sim.add_velocity(idx, Vec3{0, 0, -speed});
  const double kick = EnergyProbe::sample(sim).external_work - b0.external_work;
  double worst = 0, far_energy = 0;
  std::set<std::int64_t> far_set(far.begin(), far.end());
  for (int k = 0; k < steps; k += 10) {
    sim.run(10);
    const EnergyBudget b = EnergyProbe::sample(sim);
    worst = std::max(worst, std::fabs((b.mechanical() - b0.mechanical()) - (b.work() - b0.work())) / kick);
    const ParticleStore& p = sim.particles();
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (far_set.count(p.id[i])) e += 0.5 * p.mass[i] * norm2(p.velocity(i));
    far_energy = std::max(far_energy, e / kick);
  }
  return {worst, far_energy};
}

TEST(HardCases, SmallWaveThroughExactlyTouchingLatticesConservesEnergy) {
  // e = 1, no friction: a 0.1 m/s kick of the top layer runs down as a
  // solitary wave (no precompression), reflects and comes back (10 ms); the
  // budget E_mech - E_mech(0) = kick must hold throughout, to the integrator's
  // error: O(dt^2), so a quarter of it at half the step. (Spurious forces from
  // exact contacts or from the seam would not shrink with the step.)
  const double v = 0.1, duration = 0.01;
  for (const char* lattice : {"hcp", "grid"}) {
    double err[2] = {0, 0}, arrived = 0;
    for (int half = 0; half < 2; ++half) {
      const double fraction = half ? 0.5 * kDefaultCollisionFraction : kDefaultCollisionFraction;
      const TouchingHcp hcp;
      const GridLattice grid;
      const bool is_hcp = std::string(lattice) == "hcp";
      const ParticleStore& grains = is_hcp ? hcp.h.grains : grid.grains;
      const double dt = automatic_time_step(grains, basalt(), v, fraction).time_step_s;
      const ContactModel m = testing::basalt_contacts(1.0);
      Simulation sim(is_hcp ? hcp.settings(m, dt) : grid.settings(m, dt), grains);
      const int per_layer = is_hcp ? TouchingHcp::kNx * TouchingHcp::kNy : GridLattice::kN * GridLattice::kN;
      const int n = static_cast<int>(grains.size());
      std::vector<std::int64_t> top, bottom;
      // The whole top layer of the crystal; half the top layer of the cubic
      // lattice (its columns do not couple without friction: the others stay still).
      for (int id = n - per_layer; id < n; id += is_hcp ? 1 : 2) top.push_back(id);
      for (int id = 0; id < per_layer; ++id) bottom.push_back(id);
      const auto [e, far] = budget_error_of_wave(sim, top, bottom, v, static_cast<int>(duration / dt));
      err[half] = e;
      if (!half) {
        arrived = far;
        record_measured(std::string(lattice) + "_time_step_s", dt);
      }
    }
    EXPECT_LT(err[0], 2e-3) << lattice << ": energy budget relative to the kick at t_c/50";
    EXPECT_LT(err[1], err[0] / 3) << lattice << ": the error is the integrator's, O(dt^2)";
    EXPECT_GT(arrived, 0.01) << lattice << ": the wave must reach the bottom layer for the test to mean anything";
    record_measured(std::string(lattice) + "_budget_error", err[0]);
    record_measured(std::string(lattice) + "_budget_error_half_step", err[1]);
    record_measured(std::string(lattice) + "_bottom_layer_peak_energy_fraction", arrived);
  }
}

// ---------------------------------------------------------------------------
// Strong cohesion, a hard kick, a narrow periodic cell.

TEST(HardCases, ThousandPascalCohesionUnderAFiveMetrePerSecondKickCreatesNoEnergyAndCountsSeamContactsOnce) {
  // The study's crystal squeezed by 1e-5 d (every contact touches and is held by
  // cohesion, on its plateau), in a cell 3 neighbour cells wide so that grains
  // near one seam see partners through the other: each physical contact must
  // appear once. Then the top layer is kicked down at 5 m/s; e = 0.5 with
  // Mindlin friction (the wave's contacts) and e = 1 without friction. The
  // budget (cohesive energy included) must close within 1% of the kick, and
  // its residual is the integrator's: a quarter of it at half the step (energy
  // made by the cohesive law would not shrink). The same run without cohesion,
  // for comparison, has the same residual.
  const double d = kDiameter, squeeze = 1e-5 * d, v = 5.0;
  const int nx = 4, ny = 4, layers = 8, per_layer = nx * ny, n = per_layer * layers;
  const HcpLattice h = hcp_lattice(nx, ny, layers, d, d - squeeze, 0.0, basalt().density_kg_m3);
  struct Run {
    std::vector<double> residual_j;
    double worst = 0, kick = 0, cohesive_rest = 0, cohesive_min = 0, xi_max = 0;
    int seam_pairs = 0;
  };
  for (const auto& [e, friction] : {std::pair{0.5, TangentialModel::mindlin}, std::pair{1.0, TangentialModel::none}}) {
    auto run = [&, e = e, friction = friction](double tensile_pa, double fraction) {
      Run out;
      ContactModel m = testing::basalt_contacts(e, friction);
      m.tensile_strength_pa = tensile_pa;
      const double kn = HertzNormal::stiffness(basalt().effective_modulus_pa(), 0.5 * kRadius);
      const double v_static = speed_for_overlap(testing::pair_mass(kRadius), kn, squeeze);
      const double dt = automatic_time_step(h.grains, basalt(), v + v_static, fraction).time_step_s;
      SimulationSettings s = testing::cell_settings(h.lx, h.ly, m, dt);
      s.domain.bottom_z = -squeeze;
      s.domain.top.mode = TopWallMode::fixed;
      s.domain.top.z = h.top_z + squeeze;
      Simulation sim(s, h.grains);
      const double cutoff = neighbor_cutoff(sim.particles(), sim.settings().neighbors);
      EXPECT_EQ(static_cast<int>(h.lx / cutoff), 3) << "three cells across";
      EXPECT_EQ(static_cast<int>(h.ly / cutoff), 3);

      // Touching pairs in the list (xi > 0) against brute force, and the analytic count.
      auto touching_pairs = [&] {
        std::set<IdPair> t;
        const ParticleStore& p = sim.particles();
        const NeighborList& nl = sim.neighbors();
        for (std::size_t i = 0; i + 1 < nl.offsets.size(); ++i)
          for (std::int32_t q = nl.offsets[i]; q < nl.offsets[i + 1]; ++q)
            if (sim.forces().overlap[q] > 0) {
              EXPECT_TRUE(t.insert(id_pair(p, i, nl.partner[q])).second) << "a contact counted twice";
            }
        return t;
      };
      const std::set<IdPair> t0 = touching_pairs();
      EXPECT_EQ(static_cast<int>(t0.size()), 3 * n + 3 * per_layer * (layers - 1));
      EXPECT_EQ(t0, brute_force_contacts(sim.particles(), sim.domain(), 0.0));
      for (std::size_t q = 0; q < sim.neighbors().pairs(); ++q)
        out.seam_pairs += sim.forces().overlap[q] > 0 &&
                          (sim.neighbors().shift_x[q] != 0 || sim.neighbors().shift_y[q] != 0);
      out.cohesive_rest = EnergyProbe::sample(sim).cohesive;

      std::vector<std::int32_t> idx;
      const auto index = sim.particles().index_of_ids();
      for (int id = n - per_layer; id < n; ++id) idx.push_back(index[id]);
      // The wave crosses 8 layers (16 cm) in about 0.4 ms; 2 ms goes down and
      // back. Sampled at the same times whatever the step.
      const int every = static_cast<int>(std::lround(0.2 / fraction));
      const int steps = static_cast<int>(2e-3 / dt) / every * every;
      const EnergyBudget b0 = EnergyProbe::sample(sim);
      sim.add_velocity(idx, Vec3{0, 0, -v});
      out.kick = EnergyProbe::sample(sim).external_work - b0.external_work;
      for (int k = 0; k < steps; k += every) {
        sim.run(every);
        const EnergyBudget b = EnergyProbe::sample(sim);
        out.residual_j.push_back((b.mechanical() - b0.mechanical()) - (b.work() - b0.work()));
        out.worst = std::max(out.worst, std::fabs(out.residual_j.back()) / out.kick);
        out.cohesive_min = std::min(out.cohesive_min, b.cohesive);
        out.xi_max = std::max(out.xi_max, max_overlap(sim));
        if (k % (50 * every) == 0) {
          EXPECT_EQ(touching_pairs(), brute_force_contacts(sim.particles(), sim.domain(), 0.0))
              << "step " << sim.step_count();
        }
      }
      return out;
    };
    const Run coh = run(1000.0, kDefaultCollisionFraction), fine = run(1000.0, 0.5 * kDefaultCollisionFraction);
    const Run plain = run(0.0, kDefaultCollisionFraction);
    const std::string tag = e < 1 ? "e0.5_mindlin_" : "e1_frictionless_";
    EXPECT_LT(coh.cohesive_rest, 0) << "cohesion must hold the squeezed lattice for the test to mean anything";
    EXPECT_GT(coh.seam_pairs, 0);
    EXPECT_LT(coh.worst, 0.01) << tag << ": the budget (cohesive energy included) closes";
    EXPECT_LT(fine.worst, coh.worst / 3) << tag << ": the residual is the integrator's, O(dt^2)";
    EXPECT_LT(coh.xi_max / kRadius, 0.05);
    record_measured(tag + "budget_error", coh.worst);
    record_measured(tag + "budget_error_half_step", fine.worst);
    record_measured(tag + "budget_error_without_cohesion", plain.worst);
    record_measured(tag + "cohesive_energy_at_rest_j", coh.cohesive_rest);
    record_measured(tag + "cohesive_energy_min_j", coh.cohesive_min);
    record_measured(tag + "kick_energy_j", coh.kick);
    record_measured(tag + "max_overlap_ratio", coh.xi_max / kRadius);
    record_measured(tag + "seam_contacts_at_start", coh.seam_pairs);
  }
}

// ---------------------------------------------------------------------------
// Unequal grains: contact history.

Simulation boxed_column(TopWallMode mode) {
  HcpLattice h = hcp_lattice(4, 4, 2, kDiameter, kDiameter, 0.0, basalt().density_kg_m3);
  SimulationSettings s = testing::cell_settings(h.lx, h.ly, testing::basalt_contacts(0.5, TangentialModel::mindlin),
                                                automatic_time_step(h.grains, basalt(), 5.0).time_step_s);
  s.domain.top.mode = mode;
  s.domain.top.z = h.top_z + 2 * kDiameter;
  if (mode == TopWallMode::piston) s.domain.top.piston = Piston{100.0, 0.05, 0.0, false};
  return Simulation(s, h.grains);
}

TEST(HardCases, GrainLeavingThroughTheLidOrOutsideTheBoxIsAnErrorNamingGrainStepAndAdvice) {
  // Launched up through the lid: at 100 m/s a grain rams into it (overlap
  // beyond the limit, step 444); at 1e5 m/s it crosses it within the first
  // step (11 cm at the step of 1.1e-6 s). Either way the run stops naming the
  // grain, the step and what to change; nothing is lost silently.
  int cases = 0;
  for (TopWallMode mode : {TopWallMode::fixed, TopWallMode::piston})
    for (double speed : {100.0, 1e5}) {
      Simulation sim = boxed_column(mode);
      const std::int64_t launched = 21;
      const auto idx = sim.particles().index_of_ids();
      sim.add_velocity({idx[launched]}, Vec3{0, 0, speed});
      try {
        sim.run(2000);
        ADD_FAILURE() << "expected a SimulationError at " << speed << " m/s";
      } catch (const SimulationError& e) {
        const std::string what = e.what();
        std::cout << "[measured] " << speed << " m/s, " << (mode == TopWallMode::fixed ? "fixed lid" : "piston")
                  << ": " << what << "\n";
        EXPECT_GT(e.step(), 0);
        EXPECT_NE(std::find(e.grain_ids().begin(), e.grain_ids().end(), launched), e.grain_ids().end()) << what;
        EXPECT_NE(what.find("step " + std::to_string(e.step())), std::string::npos) << what;
        EXPECT_NE(what.find("id"), std::string::npos) << what;
        if (speed > 1e3) {
          EXPECT_NE(what.find("left the column upward"), std::string::npos) << what;
          EXPECT_EQ(e.grain_ids().size(), 1u) << what;
          EXPECT_NE(what.find("check the piston mass"), std::string::npos) << "advice: " << what;
          EXPECT_EQ(e.step(), 1) << "caught in the first step (its rebuild)";
        } else {
          EXPECT_NE(what.find("overlap"), std::string::npos) << what;
          EXPECT_NE(what.find("Reduce the time step"), std::string::npos) << "advice: " << what;
        }
        ++cases;
      }
    }
  EXPECT_EQ(cases, 4);

  // Placed outside: below the bottom wall or above the lid (caught when the
  // run is built, step 0), or driven down through the bottom in the first step.
  for (int where = 0; where < 3; ++where) {
    HcpLattice h = hcp_lattice(4, 4, 2, kDiameter, kDiameter, 0.0, basalt().density_kg_m3);
    SimulationSettings s = testing::cell_settings(h.lx, h.ly, testing::basalt_contacts(0.5), 1e-6);
    s.domain.top.mode = TopWallMode::fixed;
    s.domain.top.z = h.top_z + kDiameter;
    const std::int64_t id = 5;
    if (where == 0) h.grains.z[id] = -2 * kDiameter;
    if (where == 1) h.grains.z[id] = h.top_z + 3 * kDiameter;
    if (where == 2) h.grains.vz[id] = -3e4;
    try {
      Simulation sim(s, h.grains);
      sim.run(10);
      ADD_FAILURE() << "expected a SimulationError, case " << where;
    } catch (const SimulationError& e) {
      const std::string what = e.what();
      std::cout << "[measured] placed outside, case " << where << ": " << what << "\n";
      ASSERT_EQ(e.grain_ids().size(), 1u) << what;
      EXPECT_EQ(e.grain_ids()[0], id);
      EXPECT_EQ(e.step(), where == 2 ? 1 : 0);
      EXPECT_NE(what.find(where == 1 ? "upward past the top wall" : "through the bottom wall"), std::string::npos)
          << what;
    }
  }
}

}  // namespace
}  // namespace regoseis::dem
