// Bad parameters are refused before a run starts, naming the parameter; a run
// that goes numerically wrong stops with the step, the grains and advice.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/errors.hpp"
#include "scenes.hpp"

namespace regoseis::dem {
namespace {

template <class F>
std::string config_error_key(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.key();
  }
  return "<no error>";
}

TEST(MaterialValidation, RejectsEachBadParameterByName) {
  auto with = [](auto change) {
    Material m = basalt();
    change(m);
    return config_error_key([&] { m.validate(); });
  };
  EXPECT_EQ(with([](Material& m) { m.density_kg_m3 = 0; }), "material.density_kg_m3");
  EXPECT_EQ(with([](Material& m) { m.density_kg_m3 = -3200; }), "material.density_kg_m3");
  EXPECT_EQ(with([](Material& m) { m.youngs_modulus_pa = 0; }), "material.youngs_modulus_pa");
  EXPECT_EQ(with([](Material& m) { m.poisson_ratio = 0.5; }), "material.poisson_ratio");
  EXPECT_EQ(with([](Material& m) { m.poisson_ratio = -1.0; }), "material.poisson_ratio");
  EXPECT_EQ(with([](Material& m) { m.poisson_ratio = std::numeric_limits<double>::quiet_NaN(); }),
            "material.poisson_ratio");
  EXPECT_EQ(with([](Material& m) { m.friction_coefficient = -0.1; }), "material.friction_coefficient");
  EXPECT_EQ(with([](Material&) {}), "<no error>");
}

TEST(ContactValidation, RejectsRestitutionOutsideZeroOne) {
  for (double e : {0.0, -0.5, 1.01}) {
    ContactModel m = testing::basalt_contacts(e);
    EXPECT_EQ(config_error_key([&] { m.validate(); }), "contact.restitution") << e;
  }
  EXPECT_EQ(config_error_key([] { testing::basalt_contacts(1.0).validate(); }), "<no error>");
}

TEST(GrainValidation, RejectsNonPositiveRadius) {
  ParticleStore p;
  p.add(0.05, 0.05, 0.05, 0.0125, 3200);
  p.radius[0] = 0;
  EXPECT_EQ(config_error_key([&] { Simulation(testing::cell_settings(0.1, 0.1, testing::basalt_contacts(0.5), 1e-6), p); }),
            "grains.radius_m");
}

TEST(TimeStepValidation, RejectsStepAboveStabilityBound) {
  ParticleStore p;
  p.add(0.05, 0.05, 0.05, 0.0125, 3200);
  const TimeStepChoice c = automatic_time_step(p, basalt(), 5.0);
  EXPECT_LE(c.time_step_s, c.max_stable_s);
  EXPECT_EQ(config_error_key([&] { check_time_step(2 * c.max_stable_s, c); }), "time_step_s");
  EXPECT_EQ(config_error_key([&] { check_time_step(0.0, c); }), "time_step_s");
  EXPECT_EQ(config_error_key([&] { check_time_step(c.time_step_s, c); }), "<no error>");
  EXPECT_LE(c.time_step_s, c.rayleigh_time_s) << "never above the Rayleigh time";
}

TEST(NumericalFailure, ExcessiveOverlapStopsWithStepGrainsAndAdvice) {
  ParticleStore p;
  p.add(0.05 - 0.0126, 0.05, 0.05, 0.0125, 3200);
  p.add(0.05 + 0.0126, 0.05, 0.05, 0.0125, 3200);
  p.vx[0] = 50;
  p.vx[1] = -50;
  // A step fit for 0.01 m/s, used at 100 m/s: the grains ram deep into each other.
  Simulation sim(testing::cell_settings(0.1, 0.1, testing::basalt_contacts(0.5), 2e-6), p);
  try {
    sim.run(1000);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_GT(e.step(), 0);
    EXPECT_EQ(e.grain_ids().size(), 2u);
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("time step"), std::string::npos) << "advice names the knob";
  }
}

TEST(NumericalFailure, NanStateStopsWithTheGrain) {
  ParticleStore p;
  p.add(0.05, 0.05, 0.05, 0.0125, 3200);
  p.add(0.05, 0.05, 0.10, 0.0125, 3200);
  Simulation sim(testing::cell_settings(0.1, 0.1, testing::basalt_contacts(0.5), 1e-6), p);
  sim.run(10);
  const auto idx = sim.particles().index_of_ids();
  sim.particles_for_update().vz[idx[1]] = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.run(10);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& e) {
    ASSERT_EQ(e.grain_ids().size(), 1u);
    EXPECT_EQ(e.grain_ids()[0], 1);
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos);
  }
}

TEST(NumericalFailure, GrainAbovePistonIsAnError) {
  ParticleStore p;
  p.add(0.05, 0.05, 0.02, 0.0125, 3200);
  SimulationSettings s = testing::cell_settings(0.1, 0.1, testing::basalt_contacts(0.5), 1e-6);
  s.domain.top.mode = TopWallMode::fixed;
  s.domain.top.z = 0.1;
  Simulation sim(s, p);
  const auto idx = sim.particles().index_of_ids();
  sim.particles_for_update().z[idx[0]] = 0.2;  // teleported out of the box
  EXPECT_THROW(sim.run(2), SimulationError);
}

}  // namespace
}  // namespace regoseis::dem
