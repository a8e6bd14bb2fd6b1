// The /laws group of a calibration file (layout "regoseis-calibration", version 1;
// docs/file_formats.md, section "Calibration file: /laws"). Every figure is an
// attribute or a small dataset, so h5dump and h5py show the laws as they are.
#include "calibrate/laws/law_file.hpp"

#include <cmath>
#include <cstdint>

#include "common/errors.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::laws {

namespace {

constexpr const char* kAttenuationForm = "ln a = c0 + c_v ln(v / 1 m/s) + c_p ln(P / 1 Pa)";
constexpr const char* kWaveSpeedForm = "v_p^2 = A + B (P + r0 (v_kick / 1 m/s)^r1)^n";

std::vector<double> pair(const Interval& i) { return {i.min, i.max}; }
std::vector<double> pair(const Estimate& e) { return {e.value, e.uncertainty}; }

void write_packing(io::H5Group& laws_group, const PackingLaws& p) {
  if (p.packing.empty() || p.packing.find('/') != std::string::npos || p.packing == ".")
    throw ConfigError("laws.packing", "a packing name without '/' (\"rcp\", \"hcp\")",
                      "\"" + p.packing + "\"");
  io::H5Group g = laws_group.group(p.packing);
  g.attribute("packing", p.packing);
  g.write("bulk_modulus_pa", pair(p.bulk_modulus_pa));
  g.write("vp_floor_m_s", pair(p.vp_floor_m_s));

  io::H5Group att = g.group("attenuation");
  att.attribute("form", kAttenuationForm);
  att.write("coefficients", std::vector<double>(p.attenuation.coefficients.begin(),
                                                p.attenuation.coefficients.end()));
  att.write_matrix("covariance", 3, 3,
                   std::vector<double>(p.attenuation.covariance.begin(), p.attenuation.covariance.end()));
  att.write("kick_speed_m_s", pair(p.attenuation.kick_speed_m_s));
  att.write("pressure_pa", pair(p.attenuation.pressure_pa));

  if (p.wave_speed) {
    const WaveSpeedLaw& w = *p.wave_speed;
    io::H5Group ws = g.group("wave_speed");
    ws.attribute("form", kWaveSpeedForm);
    ws.attribute("power", w.power);
    ws.attribute("rise_coefficient_pa", w.rise_coefficient_pa);
    ws.attribute("rise_exponent", w.rise_exponent);
    ws.write("intercept_m2_s2", pair(w.intercept_m2_s2));
    ws.write("slope", pair(w.slope));
    ws.write("pressure_pa", pair(w.pressure_pa));
    ws.write("kick_speed_m_s", pair(w.kick_speed_m_s));
  }
}

// Reading: every shape is checked, so a file from another writer fails with a
// message naming the dataset instead of giving garbage laws.
[[noreturn]] void bad(const io::H5InGroup& g, const std::string& name, const std::string& problem) {
  throw IoError(g.file(), "calibration dataset " + g.path() + "/" + name + " " + problem,
                "Regenerate the calibration with `regoseis calibrate` (layout in docs/file_formats.md)");
}

std::vector<double> sized(const io::H5InGroup& g, const std::string& name, std::size_t n) {
  if (!g.has(name)) bad(g, name, "is missing");
  std::vector<double> v = g.doubles(name);
  if (v.size() != n)
    bad(g, name, "has " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
  return v;
}

Interval read_interval(const io::H5InGroup& g, const std::string& name) {
  const auto v = sized(g, name, 2);
  return Interval{v[0], v[1]};
}

Estimate read_estimate(const io::H5InGroup& g, const std::string& name) {
  const auto v = sized(g, name, 2);
  return Estimate{v[0], v[1]};
}

double finite_attribute(const io::H5InGroup& g, const std::string& name) {
  if (!g.has_attribute(name))
    throw IoError(g.file(), "calibration attribute " + g.path() + "@" + name + " is missing",
                  "Regenerate the calibration with `regoseis calibrate`");
  const double v = g.attribute_double(name);
  if (!std::isfinite(v))
    throw IoError(g.file(), "calibration attribute " + g.path() + "@" + name + " is not finite",
                  "Regenerate the calibration with `regoseis calibrate`");
  return v;
}

PackingLaws read_packing(const io::H5InGroup& laws_group, const std::string& name) {
  const io::H5InGroup g = laws_group.group(name);
  PackingLaws p;
  p.packing = g.has_attribute("packing") ? g.attribute_string("packing") : name;
  p.bulk_modulus_pa = read_estimate(g, "bulk_modulus_pa");
  p.vp_floor_m_s = read_estimate(g, "vp_floor_m_s");

  if (!g.has("attenuation")) bad(g, "attenuation", "is missing (every packing needs its attenuation law)");
  const io::H5InGroup att = g.group("attenuation");
  const auto c = sized(att, "coefficients", 3);
  for (double x : c)
    if (!std::isfinite(x)) bad(att, "coefficients", "holds a value that is not finite");
  for (std::size_t k = 0; k < 3; ++k) p.attenuation.coefficients[k] = c[k];
  std::size_t rows = 0, cols = 0;
  if (!att.has("covariance")) bad(att, "covariance", "is missing");
  const auto cov = att.matrix("covariance", rows, cols);
  if (rows != 3 || cols != 3)
    bad(att, "covariance", "is " + std::to_string(rows) + " x " + std::to_string(cols) + ", expected 3 x 3");
  for (std::size_t k = 0; k < 9; ++k) p.attenuation.covariance[k] = cov[k];
  p.attenuation.kick_speed_m_s = read_interval(att, "kick_speed_m_s");
  p.attenuation.pressure_pa = read_interval(att, "pressure_pa");

  if (g.has("wave_speed")) {
    const io::H5InGroup ws = g.group("wave_speed");
    WaveSpeedLaw w;
    w.power = finite_attribute(ws, "power");
    w.rise_coefficient_pa = finite_attribute(ws, "rise_coefficient_pa");
    w.rise_exponent = finite_attribute(ws, "rise_exponent");
    w.intercept_m2_s2 = read_estimate(ws, "intercept_m2_s2");
    w.slope = read_estimate(ws, "slope");
    w.pressure_pa = read_interval(ws, "pressure_pa");
    w.kick_speed_m_s = read_interval(ws, "kick_speed_m_s");
    if (!std::isfinite(w.intercept_m2_s2.value) || !std::isfinite(w.slope.value))
      bad(ws, "intercept_m2_s2", "or slope is not finite");
    p.wave_speed = w;
  }
  return p;
}

}  // namespace

void write_laws(io::H5Group& root, const Calibration& c) {
  if (c.packings.empty())
    throw ConfigError("laws.packings", "at least one packing's laws", "none");
  io::H5Group g = root.group("laws");
  g.attribute("provenance", c.provenance);
  g.attribute("round_law", static_cast<std::int64_t>(c.round_law ? 1 : 0));
  for (const PackingLaws& p : c.packings) write_packing(g, p);
}

Calibration read_calibration(const std::string& path) {
  const io::H5Input in(path, io::Layout{kCalibrationLayout, kCalibrationLayoutVersion});
  const io::H5InGroup root = in.root();
  if (!root.has("laws"))
    throw IoError(path, "is a calibration file without a /laws group (the fits were never written)",
                  "Finish the calibration with `regoseis calibrate`, or pass another file");
  const io::H5InGroup g = root.group("laws");
  Calibration c;
  c.source = path;
  c.provenance = g.has_attribute("provenance") ? g.attribute_string("provenance") : "";
  c.round_law = g.has_attribute("round_law") && g.attribute_int("round_law") != 0;
  for (const std::string& name : g.children()) c.packings.push_back(read_packing(g, name));
  if (c.packings.empty())
    throw IoError(path, "has an empty /laws group (no packing)",
                  "Regenerate the calibration with `regoseis calibrate`");
  return c;
}

}  // namespace regoseis::laws
