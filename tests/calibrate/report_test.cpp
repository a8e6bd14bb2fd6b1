// The report's JSON keeps the keys users' scripts read (checked by Debian's
// python json module), the text report shows the same figures with units, the
// /fits group reads back what was written, and tools/plot_calibration.py draws
// its figures from a calibration file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "calibrate/fits_group.hpp"
#include "calibrate/fits.hpp"
#include "calibrate/laws/laws_group.hpp"
#include "calibrate/report.hpp"
#include "common/errors.hpp"
#include "io/hdf5_file.hpp"
#include "synthetic.hpp"

namespace regoseis::calibrate {
namespace {

using test::ScratchDir;
using test::SweepModel;

/// Two packings, two kicks as the issue's example labels them, one case that
/// did not arrive (so the report has a warning).
struct Sweep {
  std::vector<CaseResult> cases;
  FitReport fits;
  laws::Calibration calibration;
  Sweep() {
    SweepModel rcp, hcp;
    rcp.kicks = hcp.kicks = {"0.01", "0.5"};
    hcp.packing = "hcp";
    hcp.a_m2_s2 = 6400.0;
    cases = test::synthetic_sweep(rcp, 1);
    for (const CaseResult& c : test::synthetic_sweep(hcp, 2)) cases.push_back(c);
    cases[3].arrived = false;
    fits = fit_cases(cases);
    calibration = calibration_from_fits(fits, cases, "cal.h5", "regoseis 0.1.0 (test) sweep of 44 cases");
  }
};

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

TEST(Report, JsonHasTheRequiredKeysAndEveryFigureIsValueAndStderr) {
  const Sweep s;
  ScratchDir dir;
  const std::string path = dir.file("report.json");
  test::write_file(path, report_json(s.fits, s.calibration, s.cases, s.calibration.provenance).dump());
  const std::string script = dir.file("check.py");
  test::write_file(script, R"PY(
import json, math, sys
doc = json.load(open(sys.argv[1]))
expect_vp = {"rcp": float(sys.argv[2]), "hcp": float(sys.argv[3])}
assert isinstance(doc["provenance"], str) and doc["provenance"].startswith("regoseis"), doc["provenance"]

def figure(x, where, known=True):
    assert isinstance(x, dict) and set(x) == {"value", "stderr"}, (where, x)
    for k in ("value", "stderr"):
        assert x[k] is None or isinstance(x[k], (int, float)), (where, k, x)
    if known:
        assert x["value"] is not None and x["stderr"] is not None and x["stderr"] >= 0, (where, x)

def walk(x, where):
    # Every object with a "value" key anywhere in the report is a figure.
    if isinstance(x, dict):
        if "value" in x:
            figure(x, where, known=False)
        for k, v in x.items():
            walk(v, where + "." + k)
    elif isinstance(x, list):
        for i, v in enumerate(x):
            walk(v, where + "[%d]" % i)

walk(doc, "")
for p in ("rcp", "hcp"):
    o = doc[p]
    figure(o["bulk_modulus_pa"], p + ".bulk_modulus_pa")
    figure(o["vp_floor_m_s"], p + ".vp_floor_m_s")
    figure(o["best_pressure_power"], p + ".best_pressure_power", known=False)
    assert o["best_pressure_power"]["value"] == 0.5, o["best_pressure_power"]
    assert abs(o["vp_floor_m_s"]["value"] - expect_vp[p]) <= 1e-12 * expect_vp[p]
    assert o["bulk_modulus_pa"]["value"] > 0
    assert sorted(o["kicks"]) == ["0.01", "0.5"], list(o["kicks"])
    for label, k in o["kicks"].items():
        for key in ("pressure_rise_pa", "attenuation_a_per_m", "dissipated_fraction"):
            figure(k[key], p + ".kicks." + label + "." + key)
        assert k["pressure_rise_pa"]["value"] > 0
        assert 0 < k["attenuation_a_per_m"]["value"] < 1
        assert len(k["pressures"]) == 11
    assert len(o["squared_speed_fits"]) == 3
    assert [f["label"] for f in o["squared_speed_fits"]] == ["1/2", "1/2.5", "1/3"]
    assert sum(1 for f in o["squared_speed_fits"] if f["best"]) == 1
    law = o["attenuation_law"]
    for c in ("c0", "c_v", "c_p"):
        figure(law[c], p + ".attenuation_law." + c)
    assert len(law["covariance"]) == 3 and all(len(r) == 3 for r in law["covariance"])
assert any("direct pulse" in w for w in doc["warnings"])
# The case that did not arrive is listed with its coordinates and reasons,
# per packing and for the whole report.
rej = doc["rejected_cases"]
assert len(rej) == 1, rej
assert set(rej[0]) >= {"case", "packing", "pressure_pa", "kick_m_s", "reasons"}, rej[0]
assert rej[0]["case"] == 3 and rej[0]["packing"] == "rcp" and rej[0]["kick_m_s"] == 0.01, rej[0]
assert any("direct pulse" in r for r in rej[0]["reasons"]), rej[0]
assert doc["rcp"]["rejected_cases"] == rej and doc["hcp"]["rejected_cases"] == []
for p in ("rcp", "hcp"):
    for label, k in doc[p]["kicks"].items():
        for key in ("peak_attenuation_a_per_m", "mean_pressure_rise_pa", "quality_factor"):
            figure(k[key], p + ".kicks." + label + "." + key)
        # The two attenuations are different quantities: the peak one is far stronger.
        assert k["peak_attenuation_a_per_m"]["value"] < 0.5 * k["attenuation_a_per_m"]["value"], k
        assert k["mean_pressure_rise_pa"]["value"] > 0
    assert doc[p]["mean_pressure_rise_law"]["stress"].startswith("mean stress")
    assert doc[p]["pressure_rise_law"]["stress"].startswith("vertical stress")
assert "vertical" in doc["stresses"]["pressure_rise_pa"]
print("report ok")
)PY");
  const std::string cmd = test::debian_python() + " " + script + " " + path + " " +
                          g17(s.fits.packings[0].vp_floor_m_s.value) + " " + g17(s.fits.packings[1].vp_floor_m_s.value);
  const test::RunResult r = test::run_command(cmd, dir);
  EXPECT_EQ(r.status, 0) << (r.out + r.err);
  EXPECT_NE((r.out + r.err).find("report ok"), std::string::npos) << (r.out + r.err);
}

TEST(Report, TextShowsTheFiguresWithUnits) {
  const Sweep s;
  const std::string t = report_text(s.fits, s.calibration, s.cases, s.calibration.provenance);
  for (const char* want :
       {"provenance: regoseis 0.1.0", "Packing rcp: 22 cases, 21 passed every gate (21 arrived", "Packing hcp",
        "bulk modulus K = rho_bulk A", "P-wave speed floor sqrt(A)", "best pressure power n:             1/2",
        "<- best", "kick 0.01 m/s", "kick 0.5 m/s", "per m", " Pa", " m/s", "no arrival", "Warnings:",
        "direct pulse", "REJECTED (case 3)", "rejected cases of rcp", "attenuation law (the study's a",
        "peak-motion attenuation law", "quality-factor law", "(mean stress)", "stresses:",
        "ln a = c0 + c_v ln v + c_p ln P", "valid for v_kick in [0.01, 0.5] m/s"})
    EXPECT_NE(t.find(want), std::string::npos) << "missing \"" << want << "\" in\n" << t;
  // The floor as the JSON gives it, to the text's four digits.
  char floor[32];
  std::snprintf(floor, sizeof floor, "%.4g +/- ", s.fits.packings[0].vp_floor_m_s.value);
  EXPECT_NE(t.find(floor), std::string::npos) << t;
}

// ---------------------------------------------------------------- /fits

void expect_same(double a, double b, const std::string& what) {
  if (std::isnan(a)) {
    EXPECT_TRUE(std::isnan(b)) << what;
  } else {
    EXPECT_EQ(a, b) << what;
  }
}
void expect_same(const laws::Estimate& a, const laws::Estimate& b, const std::string& what) {
  expect_same(a.value, b.value, what + ".value");
  expect_same(a.uncertainty, b.uncertainty, what + ".uncertainty");
}
void expect_same(const laws::Interval& a, const laws::Interval& b, const std::string& what) {
  expect_same(a.min, b.min, what + ".min");
  expect_same(a.max, b.max, what + ".max");
}
void expect_same(const LinearFit& a, const LinearFit& b, const std::string& what) {
  ASSERT_EQ(a.coefficients.size(), b.coefficients.size()) << what;
  ASSERT_EQ(a.covariance.size(), b.covariance.size()) << what;
  for (std::size_t k = 0; k < a.coefficients.size(); ++k) expect_same(a.coefficients[k], b.coefficients[k], what);
  for (std::size_t k = 0; k < a.covariance.size(); ++k) expect_same(a.covariance[k], b.covariance[k], what);
  expect_same(a.chi2, b.chi2, what + ".chi2");
  expect_same(a.r2, b.r2, what + ".r2");
  EXPECT_EQ(a.points, b.points) << what;
  EXPECT_EQ(a.dof, b.dof) << what;
  EXPECT_EQ(a.solved, b.solved) << what;
}

void expect_same(const PackingFits& a, const PackingFits& b) {
  const std::string w = a.packing;
  EXPECT_EQ(a.packing, b.packing);
  EXPECT_EQ(a.best_power_index, b.best_power_index);
  EXPECT_EQ(a.cases, b.cases);
  EXPECT_EQ(a.arrived, b.arrived);
  EXPECT_EQ(a.jammed, b.jammed);
  expect_same(a.bulk_modulus_pa, b.bulk_modulus_pa, w + ".bulk_modulus_pa");
  expect_same(a.vp_floor_m_s, b.vp_floor_m_s, w + ".vp_floor_m_s");
  expect_same(a.bulk_density_kg_m3, b.bulk_density_kg_m3, w + ".bulk_density");
  expect_same(a.attenuation_kick_speed_m_s, b.attenuation_kick_speed_m_s, w + ".att_kick");
  expect_same(a.attenuation_pressure_pa, b.attenuation_pressure_pa, w + ".att_p");
  expect_same(a.wave_speed_kick_speed_m_s, b.wave_speed_kick_speed_m_s, w + ".ws_kick");
  expect_same(a.wave_speed_pressure_pa, b.wave_speed_pressure_pa, w + ".ws_p");
  ASSERT_EQ(a.squared_speed.size(), b.squared_speed.size());
  for (std::size_t j = 0; j < a.squared_speed.size(); ++j) {
    EXPECT_EQ(a.squared_speed[j].power, b.squared_speed[j].power);
    expect_same(a.squared_speed[j].fit, b.squared_speed[j].fit, w + ".squared_speed");
  }
  expect_same(a.attenuation_law, b.attenuation_law, w + ".attenuation_law");
  expect_same(a.peak_attenuation_law, b.peak_attenuation_law, w + ".peak_attenuation_law");
  expect_same(a.quality_factor_law, b.quality_factor_law, w + ".quality_factor_law");
  expect_same(a.attenuation_vs_dissipation, b.attenuation_vs_dissipation, w + ".sign_check");
  expect_same(a.dissipated_vs_kick, b.dissipated_vs_kick, w + ".dissipated_vs_kick");
  expect_same(a.pressure_rise_law, b.pressure_rise_law, w + ".pressure_rise_law");
  expect_same(a.mean_pressure_rise_law, b.mean_pressure_rise_law, w + ".mean_pressure_rise_law");
  EXPECT_EQ(a.used, b.used);
  EXPECT_EQ(a.failed_laws, b.failed_laws);
  ASSERT_EQ(a.rejected.size(), b.rejected.size());
  for (std::size_t i = 0; i < a.rejected.size(); ++i) {
    EXPECT_EQ(a.rejected[i].case_index, b.rejected[i].case_index);
    EXPECT_EQ(a.rejected[i].reasons, b.rejected[i].reasons);
  }
  EXPECT_EQ(a.case_index, b.case_index);
  ASSERT_EQ(a.case_attenuation.size(), b.case_attenuation.size());
  for (std::size_t i = 0; i < a.case_attenuation.size(); ++i) {
    expect_same(a.case_attenuation[i], b.case_attenuation[i], w + ".case_attenuation");
    expect_same(a.case_peak_attenuation[i], b.case_peak_attenuation[i], w + ".case_peak_attenuation");
    expect_same(a.case_quality_factor[i], b.case_quality_factor[i], w + ".case_quality_factor");
    expect_same(a.case_propagation_attenuation[i], b.case_propagation_attenuation[i], w + ".case_prop");
    expect_same(a.case_entry_fraction[i], b.case_entry_fraction[i], w + ".case_entry");
    expect_same(a.case_pulse_length_m[i], b.case_pulse_length_m[i], w + ".case_pulse_length_m");
    expect_same(a.case_ln_e0[i], b.case_ln_e0[i], w + ".case_ln_e0");
    expect_same(a.case_depth_m[i], b.case_depth_m[i], w + ".case_depth_m");
  }
  ASSERT_EQ(a.peak_attenuation_by_kick.size(), b.peak_attenuation_by_kick.size());
  for (const auto& [k, e] : a.peak_attenuation_by_kick) expect_same(e, b.peak_attenuation_by_kick.at(k), w + ".peak." + k);
  ASSERT_EQ(a.quality_factor_by_kick.size(), b.quality_factor_by_kick.size());
  for (const auto& [k, e] : a.quality_factor_by_kick) expect_same(e, b.quality_factor_by_kick.at(k), w + ".q." + k);
  ASSERT_EQ(a.propagation_attenuation_by_kick.size(), b.propagation_attenuation_by_kick.size());
  for (const auto& [k, e] : a.propagation_attenuation_by_kick)
    expect_same(e, b.propagation_attenuation_by_kick.at(k), w + ".prop." + k);
  ASSERT_EQ(a.pulse_length_by_kick.size(), b.pulse_length_by_kick.size());
  for (const auto& [k, e] : a.pulse_length_by_kick) expect_same(e, b.pulse_length_by_kick.at(k), w + ".l." + k);
  EXPECT_EQ(a.kick_speed_m_s, b.kick_speed_m_s);
  ASSERT_EQ(a.attenuation_by_kick.size(), b.attenuation_by_kick.size());
  for (const auto& [k, e] : a.attenuation_by_kick) expect_same(e, b.attenuation_by_kick.at(k), w + ".att." + k);
  ASSERT_EQ(a.dissipated_by_kick.size(), b.dissipated_by_kick.size());
  for (const auto& [k, e] : a.dissipated_by_kick) expect_same(e, b.dissipated_by_kick.at(k), w + ".diss." + k);
  ASSERT_EQ(a.speed_by_kick.size(), b.speed_by_kick.size());
  for (const auto& [k, s] : a.speed_by_kick) {
    const SpeedVsPressure& t = b.speed_by_kick.at(k);
    const std::string ws = w + ".speed." + k;
    expect_same(s.log_fit, t.log_fit, ws + ".log_fit");
    expect_same(s.exponent, t.exponent, ws + ".exponent");
    expect_same(s.prefactor_m_s, t.prefactor_m_s, ws + ".prefactor");
    expect_same(s.power_law_min_pressure_pa, t.power_law_min_pressure_pa, ws + ".min_p");
    expect_same(s.plateau_speed_m_s, t.plateau_speed_m_s, ws + ".plateau_speed");
    expect_same(s.plateau_onset_pa, t.plateau_onset_pa, ws + ".onset");
    expect_same(s.plateau_crossing_pa, t.plateau_crossing_pa, ws + ".crossing");
    expect_same(s.pressure_rise_pa, t.pressure_rise_pa, ws + ".rise");
    expect_same(s.kick_speed_m_s, t.kick_speed_m_s, ws + ".kick");
    EXPECT_EQ(s.cases, t.cases);
    EXPECT_EQ(s.arrived, t.arrived);
    EXPECT_EQ(s.used, t.used);
    EXPECT_EQ(s.fallback_regime, t.fallback_regime);
  }
}

void write_calibration(const std::string& path, const Sweep& s) {
  io::H5Output out(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion}, true);
  io::H5Group root = out.root();
  laws::write_laws(root, s.calibration);
  write_fits(root, s.fits);
  out.commit();
}

TEST(FitFile, WriteAndReadRoundTrip) {
  Sweep s;
  // A kick with no arrived case leaves NaNs in its figures: they must survive too.
  ScratchDir dir;
  const std::string path = dir.file("cal.h5");
  write_calibration(path, s);
  const io::H5Input in(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion});
  const FitReport back = read_fits(in.root());
  EXPECT_EQ(back.warnings, s.fits.warnings);
  ASSERT_EQ(back.packings.size(), s.fits.packings.size());
  // hcp sorts before rcp in the file; the writer's order comes back.
  EXPECT_EQ(back.packings[0].packing, "rcp");
  for (std::size_t i = 0; i < back.packings.size(); ++i) expect_same(s.fits.packings[i], back.packings[i]);
  // The report from the file is the report from the fits, to the last digit.
  const laws::Calibration cal = laws::read_calibration(path);
  EXPECT_EQ(report_json(back, cal, s.cases, "p").dump(), report_json(s.fits, cal, s.cases, "p").dump());
}

TEST(FitFile, RoundTripKeepsUnsolvedFitsAndEmptyPackings) {
  SweepModel m;
  m.kicks = {"0.1"};
  m.pressures_pa = {100.0};
  std::mt19937_64 rng(3);
  std::vector<CaseResult> cases{test::synthetic_case(m, 100.0, "0.1", rng)};
  cases[0].arrived = false;
  FitReport fits = fit_cases(cases);
  ASSERT_FALSE(fits.packings[0].squared_speed[0].fit.solved);
  PackingFits empty;
  empty.packing = "hcp";
  fits.packings.push_back(empty);
  ScratchDir dir;
  const std::string path = dir.file("cal.h5");
  {
    io::H5Output out(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion}, true);
    io::H5Group root = out.root();
    write_fits(root, fits);
    out.commit();
  }
  const io::H5Input in(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion});
  const FitReport back = read_fits(in.root());
  ASSERT_EQ(back.packings.size(), 2u);
  expect_same(fits.packings[0], back.packings[0]);
  expect_same(fits.packings[1], back.packings[1]);
}

TEST(FitFile, MissingFitsGroupIsAnIoError) {
  ScratchDir dir;
  const std::string path = dir.file("cal.h5");
  {
    io::H5Output out(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion}, true);
    io::H5Group root = out.root();
    laws::write_laws(root, laws::study_round_law());
    out.commit();
  }
  const io::H5Input in(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion});
  try {
    read_fits(in.root());
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/fits"), std::string::npos) << e.what();
  }
}

TEST(FitFile, LabelThatCannotBeAGroupNameIsRefused) {
  FitReport fits;
  PackingFits p;
  p.packing = "rc/p";
  fits.packings.push_back(p);
  ScratchDir dir;
  io::H5Output out(dir.file("cal.h5"), io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion}, true);
  io::H5Group root = out.root();
  EXPECT_THROW(write_fits(root, fits), ConfigError);
}

// ---------------------------------------------------------------- the plot script

/// /cases as the sweep stores them: one group per case with the CaseResult
/// fields as attributes and datasets, and the two series of Figure 3 (left out
/// of every third case: the script must cope).
void write_cases(const std::string& path, const Sweep& s) {
  io::H5Output out(path, io::Layout{laws::kCalibrationLayout, laws::kCalibrationLayoutVersion}, true);
  io::H5Group root = out.root();
  laws::write_laws(root, s.calibration);
  write_fits(root, s.fits);
  io::H5Group cases = root.group("cases");
  for (std::size_t i = 0; i < s.cases.size(); ++i) {
    const CaseResult& c = s.cases[i];
    io::H5Group g = cases.group("case_" + std::to_string(i));
    g.attribute("packing", c.packing);
    g.attribute("kick_label", c.kick_label);
    g.attribute("overburden_pa", c.overburden_pa);
    g.attribute("kick_speed_m_s", c.kick_speed_m_s);
    g.attribute("seed", static_cast<std::int64_t>(c.seed));
    g.attribute("arrived", static_cast<std::int64_t>(c.arrived));
    g.attribute("jammed", static_cast<std::int64_t>(c.jammed));
    g.attribute("wave_speed_m_s", c.wave_speed_m_s);
    g.attribute("arrival_time_s", c.arrival_time_s);
    g.attribute("pressure_rise_pa", c.pressure_rise_pa);
    g.attribute("pressure_before_pa", c.pressure_before_pa);
    g.attribute("dissipated_fraction", c.dissipated_fraction);
    g.attribute("bulk_density_kg_m3", c.bulk_density_kg_m3);
    g.write("slice_depth_m", c.slice_depth_m);
    g.write("slice_peak_energy_j", c.slice_peak_energy_j);
    g.write("slice_dissipated_fraction", c.slice_dissipated_fraction);
    if (i % 3 == 2) continue;
    std::vector<double> t, szz;
    for (int k = 0; k <= 300; ++k) {
      const double time = 5e-5 * k;
      t.push_back(time);
      // A smooth step of height dP at the arrival.
      szz.push_back(c.overburden_pa + c.pressure_rise_pa * 0.5 * (1 + std::tanh((time - c.arrival_time_s) / 5e-4)));
    }
    g.write("time_s", t);
    g.write("container_vertical_stress_pa", szz);
  }
  out.commit();
}

TEST(PlotScript, DrawsTheFiguresFromACalibrationFile) {
  const Sweep s;
  ScratchDir dir;
  const std::string path = dir.file("cal.h5");
  write_cases(path, s);
  const std::string outdir = dir.file("figures");
  const std::string cmd = "MPLCONFIGDIR=" + dir.file("mpl") + " " + test::debian_python() + " " + test::source_dir() +
                          "/tools/plot_calibration.py " + path + " --out-dir " + outdir;
  const test::RunResult r = test::run_command(cmd, dir);
  ASSERT_EQ(r.status, 0) << (r.out + r.err);
  for (const char* f : {"wave_speed_vs_overburden.png", "vertical_pressure_vs_time.png",
                        "squared_speed_vs_pressure_powers.png", "carried_energy_vs_depth.png",
                        "slice_energy_vs_depth.png"}) {
    const std::filesystem::path p = std::filesystem::path(outdir) / f;
    EXPECT_TRUE(std::filesystem::exists(p)) << f << "\n" << (r.out + r.err);
    if (std::filesystem::exists(p)) {
      EXPECT_GT(std::filesystem::file_size(p), 10000u) << f;
    }
  }
}

TEST(PlotScript, CopesWithACalibrationWithoutCases) {
  const Sweep s;
  ScratchDir dir;
  const std::string path = dir.file("cal.h5");
  write_calibration(path, s);  // /laws and /fits, no /cases
  const std::string outdir = dir.file("figures");
  const std::string cmd = "MPLCONFIGDIR=" + dir.file("mpl") + " " + test::debian_python() + " " + test::source_dir() +
                          "/tools/plot_calibration.py " + path + " --out-dir " + outdir;
  const test::RunResult r = test::run_command(cmd, dir);
  EXPECT_EQ(r.status, 0) << (r.out + r.err);
  EXPECT_NE((r.out + r.err).find("no /cases"), std::string::npos) << (r.out + r.err);
}

}  // namespace
}  // namespace regoseis::calibrate
