// The gate sweep: a fresh calibration of small columns (both packings, two
// pressures, two kicks) in which every case passes every physical gate and
// every law comes out physical. It runs the DEM core and the column protocol
// end to end, so a change to either that breaks the physics (energy booked
// twice, a wave that gains energy, columns not at rest) fails CI here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "calibrate/calibration_file.hpp"
#include "calibrate/fits.hpp"
#include "calibrate/gates.hpp"
#include "calibrate/laws/laws_group.hpp"

namespace regoseis::calibrate {
namespace {

namespace fs = std::filesystem;

TEST(GateSweep, AFreshCalibrationOfSmallColumnsPassesEveryPhysicalGate) {
  const fs::path dir = fs::temp_directory_path() / ("regoseis_gates_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string data = std::string(REGOSEIS_SOURCE_DIR) + "/tests/calibrate/data";
  const fs::path out = dir / "gates.h5";
  const std::string cmd = std::string(REGOSEIS_BINARY) + " calibrate " + data + "/gate_sweep.toml --out " +
                          out.string() + " --no-cache --threads 1 > " + (dir / "log").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << "see " << (dir / "log");

  const CalibrationContents c = read_calibration_file(out.string());
  ASSERT_EQ(c.fits.packings.size(), 2u);
  std::vector<CaseResult> cases;
  for (const auto& s : c.cases) cases.push_back(s.result);
  for (const PackingFits& p : c.fits.packings) {
    SCOPED_TRACE(p.packing);
    // Every case at rest, arrived, inside [0, 1], its budget closed: none rejected.
    for (const RejectedCase& r : p.rejected) {
      std::string why;
      for (const std::string& w : r.reasons) why += w + "; ";
      ADD_FAILURE() << "case " << r.case_index << " failed a gate: " << why;
    }
    EXPECT_EQ(p.used, p.cases);
    for (std::size_t k = 0; k < p.case_index.size(); ++k) {
      const CaseResult& cr = cases[static_cast<std::size_t>(p.case_index[k])];
      EXPECT_TRUE(gate_failures(cr, fit_study_attenuation(cr)).empty());
      EXPECT_GT(cr.dissipated_fraction, 0.0);
      EXPECT_LT(cr.dissipated_fraction, 1.0);
      EXPECT_LT(cr.energy_budget_error, kBudgetTolerance);
      EXPECT_GT(p.case_attenuation[k].value, 0.0);
      EXPECT_LT(p.case_attenuation[k].value, 1.0);
      EXPECT_GT(p.case_quality_factor[k].value, 0.0);
    }
    // Every law physical: none failed, the speed rises with pressure.
    EXPECT_TRUE(p.failed_laws.empty()) << p.failed_laws.begin()->first << ": " << p.failed_laws.begin()->second;
    const laws::PackingLaws& L = c.laws.packing(p.packing);
    ASSERT_TRUE(L.wave_speed.has_value());
    EXPECT_GT(L.wave_speed->slope.value, 0.0);
    ASSERT_TRUE(L.quality_factor.has_value());
    // Faster kicks raise the pressure more.
    EXPECT_GT(p.speed_by_kick.at("5").pressure_rise_pa.value, p.speed_by_kick.at("0.5").pressure_rise_pa.value);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regoseis::calibrate
