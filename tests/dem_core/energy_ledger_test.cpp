// The energy ledger against the energy the grains actually lose: in a binary
// collision the kinetic energy after separation (no elastic or spring energy
// left) must fall by exactly the booked work of the dashpots and of friction,
// to an error of second order in the time step (EnergyLedger's trapezoid of
// the contacts' power), and rebuilds in mid-contact must not change it.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_core/probes/energy.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

using testing::kRadius;

struct LedgerOutcome {
  double lost = 0;             // kinetic + rotational energy lost over the collision [J]
  double damping_work = 0;     // booked [J], <= 0
  double tangential_work = 0;  // booked [J]
  double relative_error = 0;   // |lost + booked| / lost
};

/// Two grains meeting at normal speed vn along x with a tangential (sliding)
/// speed vt along y, restitution e, at `fraction` of the collision time;
/// `rebuild_every_step` lists the pair anew at every step of the contact.
LedgerOutcome collide(double vn, double vt, double e, TangentialModel tangential, double fraction,
                      bool rebuild_every_step = false) {
  ParticleStore p;
  const double z = 0.1;
  p.add(0.1 - kRadius, 0.1, z, kRadius, basalt().density_kg_m3);
  p.add(0.1 + kRadius, 0.1, z, kRadius, basalt().density_kg_m3);
  const double dt = automatic_time_step(p, basalt(), vn, fraction).time_step_s;
  const double gap = 5.3 * vn * dt;  // a few steps apart: the first contact step is resolved
  p.x[0] -= 0.5 * gap;
  p.x[1] += 0.5 * gap;
  p.vx[0] = 0.5 * vn;
  p.vx[1] = -0.5 * vn;
  p.vy[0] = 0.5 * vt;
  p.vy[1] = -0.5 * vt;
  Simulation sim(testing::cell_settings(0.2, 0.2, testing::basalt_contacts(e, tangential), dt), p);
  const EnergyBudget b0 = EnergyProbe::sample(sim);
  bool touched = false;
  for (int k = 0; k < 2'000'000; ++k) {
    sim.step();
    const bool touching = sim.forces().overlap.size() == 1 && sim.forces().overlap[0] > 0;
    touched = touched || touching;
    if (touching && rebuild_every_step) sim.rebuild();
    if (touched && !touching) break;
  }
  sim.run(5);
  const EnergyBudget b = EnergyProbe::sample(sim);
  EXPECT_TRUE(touched);
  EXPECT_EQ(b.elastic, 0.0) << "apart: nothing stored";
  LedgerOutcome out;
  out.lost = (b0.kinetic + b0.rotational) - (b.kinetic + b.rotational);
  out.damping_work = b.damping_work;
  out.tangential_work = b.tangential_work;
  out.relative_error = std::fabs(out.lost + out.damping_work + out.tangential_work) / out.lost;
  return out;
}

TEST(EnergyLedger, DashpotWorkIsTheEnergyLostInAHeadOnCollisionAtSecondOrder) {
  for (double e : {0.1, 0.5}) {
    const LedgerOutcome coarse = collide(0.5, 0.0, e, TangentialModel::none, kDefaultCollisionFraction);
    const LedgerOutcome fine = collide(0.5, 0.0, e, TangentialModel::none, 0.5 * kDefaultCollisionFraction);
    // The loss itself is the restitution's: 1 - e^2 of the relative motion's energy.
    const double relative_ke = 0.5 * testing::pair_mass(kRadius) * 0.25;
    EXPECT_NEAR(coarse.lost / ((1 - e * e) * relative_ke), 1.0, 0.02) << "e = " << e;
    EXPECT_LT(coarse.damping_work, 0.0);
    EXPECT_EQ(coarse.tangential_work, 0.0) << "frictionless";
    // Measured 4.5e-3 (e = 0.1) and 1.5e-3 (e = 0.5); the trapezoid of forces on
    // half-step velocities that kept four forces a contact gave 4.9e-4 and 7.0e-4.
    EXPECT_LT(coarse.relative_error, 1e-2) << "e = " << e << ": ledger against the energy lost, at t_c/50";
    EXPECT_LT(fine.relative_error, coarse.relative_error / 3) << "e = " << e << ": second order in dt";
    RecordProperty("e_" + std::to_string(e) + "_error", std::to_string(coarse.relative_error));
    RecordProperty("e_" + std::to_string(e) + "_error_half_step", std::to_string(fine.relative_error));
  }
}

TEST(EnergyLedger, FrictionalObliqueCollisionBooksTheLossAtSecondOrder) {
  // vt / vn = 0.3: the contact sticks, then slides (mu = 0.5), and spins the
  // grains up: dashpots, the Mindlin spring and slip all do work.
  const LedgerOutcome coarse = collide(0.5, 0.15, 0.5, TangentialModel::mindlin, kDefaultCollisionFraction);
  const LedgerOutcome fine = collide(0.5, 0.15, 0.5, TangentialModel::mindlin, 0.5 * kDefaultCollisionFraction);
  EXPECT_LT(coarse.tangential_work, 0.0) << "friction dissipates";
  EXPECT_LT(coarse.relative_error, 1e-2) << "ledger against the energy lost, at t_c/50 (measured 1.5e-3)";
  EXPECT_LT(fine.relative_error, coarse.relative_error / 3) << "second order in dt";
  RecordProperty("error", std::to_string(coarse.relative_error));
  RecordProperty("error_half_step", std::to_string(fine.relative_error));
  RecordProperty("tangential_share", std::to_string(coarse.tangential_work / (coarse.damping_work + coarse.tangential_work)));
}

TEST(EnergyLedger, RebuildsInMidContactLeaveTheBookedWork) {
  // The ledger keeps each grain's last power; a rebuild re-sorts the grains and
  // may give the pair to the other row, which must not lose or double any work.
  const LedgerOutcome plain = collide(0.5, 0.15, 0.5, TangentialModel::mindlin, kDefaultCollisionFraction);
  const LedgerOutcome rebuilt = collide(0.5, 0.15, 0.5, TangentialModel::mindlin, kDefaultCollisionFraction, true);
  EXPECT_NEAR(rebuilt.damping_work / plain.damping_work, 1.0, 1e-12);
  EXPECT_NEAR(rebuilt.tangential_work / plain.tangential_work, 1.0, 1e-12);
  EXPECT_NEAR(rebuilt.lost / plain.lost, 1.0, 1e-12);
}

}  // namespace
}  // namespace regoseis::dem
