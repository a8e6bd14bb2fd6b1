// The /laws group of a calibration file: written by write_laws, read back by
// read_calibration without loss; missing, truncated and foreign files give a
// clear IoError (no crash, no HDF5 error trace); a mission run on such a file.
#include "calibrate/laws/laws_group.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "io/hdf5_file.hpp"
#include "mission/mission.hpp"
#include "test_support.hpp"

namespace regoseis::laws {
namespace {

using test::quoted;
using test::ScratchDir;

Calibration sample_calibration() {
  Calibration c;
  c.source = "ignored on write";
  c.provenance = "regoseis 0.1.0 (commit abc), 2026-01-01, sweep sweep.toml";
  PackingLaws rcp;
  rcp.packing = "rcp";
  rcp.attenuation.coefficients = {std::log(0.12), 0.08, -0.03};
  rcp.attenuation.covariance = {0.01, 0.001, 0.0, 0.001, 0.0004, 0.0, 0.0, 0.0, 0.0001};
  rcp.attenuation.kick_speed_m_s = {0.01, 5.0};
  rcp.attenuation.pressure_pa = {0.1, 50000.0};
  WaveSpeedLaw w;
  w.power = 1.0 / 2.5;
  w.intercept_m2_s2 = {900.0, 40.0};
  w.slope = {3000.0, 100.0};
  w.rise_coefficient_pa = 12.0;
  w.rise_exponent = 1.5;
  w.pressure_pa = {0.1, 50000.0};
  w.kick_speed_m_s = {0.01, 5.0};
  rcp.wave_speed = w;
  rcp.bulk_modulus_pa = {1.5e6, 2e5};
  rcp.vp_floor_m_s = {30.0, 1.0};
  PackingLaws hcp;  // no wave speed, NaN ranges: both must survive the file
  hcp.packing = "hcp";
  hcp.attenuation.coefficients = {std::log(0.05), 0.0, 0.0};
  c.packings = {rcp, hcp};
  return c;
}

void write_calibration(const std::string& path, const Calibration& c,
                       const io::Layout& layout = {kCalibrationLayout, kCalibrationLayoutVersion}) {
  io::H5Output out(path, layout, false);
  io::H5Group root = out.root();
  write_laws(root, c);
  out.commit();
}

void expect_same(const Interval& a, const Interval& b) {
  if (std::isnan(b.min)) {
    EXPECT_TRUE(std::isnan(a.min));
    EXPECT_TRUE(std::isnan(a.max));
  } else {
    EXPECT_EQ(a.min, b.min);
    EXPECT_EQ(a.max, b.max);
  }
}

TEST(LawFile, WrittenLawsReadBackWithoutLoss) {
  ScratchDir dir;
  const std::string path = dir.file("cal.h5");
  const Calibration c = sample_calibration();
  write_calibration(path, c);
  const Calibration r = read_calibration(path);
  EXPECT_EQ(r.source, path);
  EXPECT_EQ(r.provenance, c.provenance);
  EXPECT_FALSE(r.round_law);
  ASSERT_EQ(r.packings.size(), 2u);
  for (const PackingLaws& want : c.packings) {
    const PackingLaws& got = r.packing(want.packing);
    EXPECT_EQ(got.attenuation.coefficients, want.attenuation.coefficients);
    EXPECT_EQ(got.attenuation.covariance, want.attenuation.covariance);
    expect_same(got.attenuation.kick_speed_m_s, want.attenuation.kick_speed_m_s);
    expect_same(got.attenuation.pressure_pa, want.attenuation.pressure_pa);
    ASSERT_EQ(got.wave_speed.has_value(), want.wave_speed.has_value());
    if (want.wave_speed) {
      EXPECT_EQ(got.wave_speed->power, want.wave_speed->power);
      EXPECT_EQ(got.wave_speed->intercept_m2_s2.value, want.wave_speed->intercept_m2_s2.value);
      EXPECT_EQ(got.wave_speed->intercept_m2_s2.uncertainty, want.wave_speed->intercept_m2_s2.uncertainty);
      EXPECT_EQ(got.wave_speed->slope.value, want.wave_speed->slope.value);
      EXPECT_EQ(got.wave_speed->rise_coefficient_pa, want.wave_speed->rise_coefficient_pa);
      EXPECT_EQ(got.wave_speed->rise_exponent, want.wave_speed->rise_exponent);
      expect_same(got.wave_speed->pressure_pa, want.wave_speed->pressure_pa);
      expect_same(got.wave_speed->kick_speed_m_s, want.wave_speed->kick_speed_m_s);
    }
    if (std::isnan(want.bulk_modulus_pa.value)) {
      EXPECT_TRUE(std::isnan(got.bulk_modulus_pa.value));
    } else {
      EXPECT_EQ(got.bulk_modulus_pa.value, want.bulk_modulus_pa.value);
      EXPECT_EQ(got.vp_floor_m_s.uncertainty, want.vp_floor_m_s.uncertainty);
    }
  }
}

TEST(LawFile, TheRoundLawRoundTripsAsTheRoundLaw) {
  ScratchDir dir;
  write_calibration(dir.file("round.h5"), study_round_law());
  const Calibration r = read_calibration(dir.file("round.h5"));
  EXPECT_TRUE(r.round_law);
  EXPECT_DOUBLE_EQ(r.packing("rcp").attenuation.a_per_m(1.0, 1.0), 0.1);
}

void expect_io_error(const std::string& path, const std::string& words) {
  try {
    (void)read_calibration(path);
    ADD_FAILURE() << "no IoError for " << path;
  } catch (const IoError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(m.find(words), std::string::npos) << m;
    EXPECT_EQ(m.find("HDF5-DIAG"), std::string::npos) << m;
  }
}

TEST(LawFile, MissingFileIsAClearIoError) {
  ScratchDir dir;
  expect_io_error(dir.file("absent.h5"), "no such file");
}

TEST(LawFile, TruncatedFileIsAClearIoError) {
  ScratchDir dir;
  const std::string whole = dir.file("whole.h5");
  write_calibration(whole, sample_calibration());
  const std::string bytes = test::read_file(whole);
  for (std::size_t keep : {std::size_t{0}, std::size_t{7}, std::size_t{200}, bytes.size() / 2, bytes.size() - 100}) {
    const std::string cut = dir.file("cut" + std::to_string(keep) + ".h5");
    test::write_file(cut, bytes.substr(0, keep));
    try {
      (void)read_calibration(cut);
      ADD_FAILURE() << "no IoError for a file cut to " << keep << " bytes";
    } catch (const IoError& e) {
      EXPECT_EQ(e.path(), cut);
      EXPECT_EQ(std::string(e.what()).find("HDF5-DIAG"), std::string::npos);
    }
  }
}

TEST(LawFile, WrongLayoutVersionIsAClearIoError) {
  ScratchDir dir;
  const int other = kCalibrationLayoutVersion + 1;
  write_calibration(dir.file("other.h5"), sample_calibration(), {kCalibrationLayout, other});
  expect_io_error(dir.file("other.h5"), "layout version " + std::to_string(other));
}

// A law that no fit can have produced is refused when read, naming the file,
// the dataset and the value (the writer does not check: these files are what
// a damaged or hand-edited calibration looks like).
TEST(LawFile, ALawNoFitCouldGiveIsRefusedNamingItsDataset) {
  struct Bad {
    const char* what;
    void (*edit)(Calibration&);
    const char* words;
  };
  const Bad bad[] = {
      {"negative variance", [](Calibration& c) { c.packings[0].attenuation.covariance[4] = -0.0004; },
       "attenuation/covariance has a negative variance"},
      {"asymmetric covariance", [](Calibration& c) { c.packings[0].attenuation.covariance[1] = 0.005; },
       "attenuation/covariance is not symmetric"},
      {"not positive semi-definite",
       [](Calibration& c) { c.packings[0].attenuation.covariance = {0.01, 0.1, 0.0, 0.1, 0.0004, 0.0, 0.0, 0.0, 0.0001}; },
       "not positive semi-definite"},
      {"infinite coefficient",
       [](Calibration& c) { c.packings[0].attenuation.coefficients[1] = std::numeric_limits<double>::infinity(); },
       "attenuation/coefficients holds inf"},
      {"negative squared speed in range",
       [](Calibration& c) { c.packings[0].wave_speed->intercept_m2_s2 = {-1e6, 10.0}; }, "wave_speed/intercept_m2_s2"},
      {"negative uncertainty", [](Calibration& c) { c.packings[0].vp_floor_m_s = {30.0, -1.0}; }, "vp_floor_m_s"},
      {"inverted range", [](Calibration& c) { c.packings[0].attenuation.pressure_pa = {5e4, 0.1}; },
       "attenuation/pressure_pa"},
  };
  for (const Bad& b : bad) {
    ScratchDir dir;
    Calibration c = sample_calibration();
    b.edit(c);
    write_calibration(dir.file("bad.h5"), c);
    SCOPED_TRACE(b.what);
    expect_io_error(dir.file("bad.h5"), b.words);
  }
}

TEST(LawFile, AnotherKindOfFileIsAClearIoError) {
  ScratchDir dir;
  write_calibration(dir.file("run.h5"), sample_calibration(), {"regoseis-run", 1});
  expect_io_error(dir.file("run.h5"), "is a regoseis-run file, expected a regoseis-calibration file");
  test::write_file(dir.file("text.h5"), "this is not HDF5\n");
  expect_io_error(dir.file("text.h5"), "not an HDF5 file");
}

TEST(LawFile, CalibrationWithoutLawsIsAClearIoError) {
  ScratchDir dir;
  {
    io::H5Output out(dir.file("empty.h5"), {kCalibrationLayout, kCalibrationLayoutVersion}, false);
    out.commit();
  }
  expect_io_error(dir.file("empty.h5"), "without a /laws group");
}

TEST(LawFile, BinaryReportsADamagedCalibrationWithoutAnHdf5Trace) {
  ScratchDir dir;
  write_calibration(dir.file("whole.h5"), sample_calibration());
  const std::string bytes = test::read_file(dir.file("whole.h5"));
  test::write_file(dir.file("cut.h5"), bytes.substr(0, bytes.size() / 2));
  const auto r = test::run_command(quoted(test::regoseis_binary()) +
                                       " table --speed-m-s 2 --distances-m 1,2 --pressure-pa 1 --calibration " +
                                       quoted(dir.file("cut.h5")),
                                   dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("cut.h5"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("HDF5-DIAG"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(LawFile, MissionOnACalibrationSaysWhichLawIsExtrapolated) {
  ScratchDir dir;
  write_calibration(dir.file("cal.h5"), sample_calibration());
  mission::TableInput in;
  in.speed_m_s = 2000.0;  // far above the calibrated 0.01-5 m/s
  in.pressure_pa = 0.05;  // below the calibrated 0.1 Pa
  in.distances_m = {1.0, 2.0, 5.0, 10.0, 20.0};
  const mission::LoadedCalibration cal =
      mission::load_calibration({mission::CalibrationChoice::Kind::File, dir.file("cal.h5"), "test"}, {});
  const mission::MissionResult r = mission::run_table(in, cal);
  EXPECT_FALSE(r.closed_form);
  EXPECT_TRUE(r.has_wave_speed);
  bool speed = false, pressure = false;
  for (const std::string& n : r.extrapolation) {
    speed = speed || n.find("attenuation law is extrapolated above its calibrated speeds") != std::string::npos;
    pressure = pressure || n.find("attenuation law is extrapolated in pressure") != std::string::npos;
  }
  EXPECT_TRUE(speed);
  EXPECT_TRUE(pressure);
  for (const auto& row : r.rows) {
    EXPECT_TRUE(std::isfinite(row.arrival_time_s));
    EXPECT_GT(row.arrival_time_s, 0.0);
    EXPECT_LT(row.ground_speed_m_s[0], row.ground_speed_m_s[2]);
  }
  // Without a pressure the calibration cannot be applied: a bad input, not a guess.
  in.pressure_pa.reset();
  EXPECT_THROW(mission::run_table(in, cal), ConfigError);
}

}  // namespace
}  // namespace regoseis::laws
