// The /laws group of a calibration file (layout "regoseis-calibration", version 2;
// docs/file_formats.md, section "Calibration file: /laws"). Every figure is an
// attribute or a small dataset, so h5dump and h5py show the laws as they are.
// Reading validates every law: a law that could not have been fitted (a
// covariance that is not a covariance, a squared speed that goes negative
// inside its own range) is refused, naming the file, dataset and value.
#include "calibrate/laws/laws_group.hpp"

#include <cmath>
#include <cstdint>

#include "common/errors.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::laws {

namespace {

constexpr const char* kAttenuationForm = "ln a = c0 + c_v ln(v / 1 m/s) + c_p ln(P / 1 Pa)";
constexpr const char* kQualityForm = "ln Q = c0 + c_v ln(v / 1 m/s) + c_p ln(P / 1 Pa)";
constexpr const char* kWaveSpeedForm = "v_p^2 = A + B (P + r0 (v_kick / 1 m/s)^r1)^n";

std::vector<double> pair(const Interval& i) { return {i.min, i.max}; }
std::vector<double> pair(const Estimate& e) { return {e.value, e.uncertainty}; }

void write_quality(io::H5Group& g, const FitQuality& q) {
  g.attribute("fit_r2", q.r2);
  g.attribute("fit_reduced_chi2", q.reduced_chi2);
  g.attribute("fit_points", static_cast<std::int64_t>(q.points));
}

io::H5Group write_log_law(io::H5Group& parent, const std::string& name, const char* form, const LogLinearLaw& law) {
  io::H5Group g = parent.group(name);
  g.attribute("form", form);
  g.write("coefficients", std::vector<double>(law.coefficients.begin(), law.coefficients.end()));
  g.write_matrix("covariance", 3, 3, std::vector<double>(law.covariance.begin(), law.covariance.end()));
  g.write("kick_speed_m_s", pair(law.kick_speed_m_s));
  g.write("pressure_pa", pair(law.pressure_pa));
  write_quality(g, law.quality);
  return g;
}

void write_packing(io::H5Group& laws_group, const PackingLaws& p) {
  if (p.packing.empty() || p.packing.find('/') != std::string::npos || p.packing == ".")
    throw ConfigError("laws.packing", "a packing name without '/' (\"rcp\", \"hcp\")",
                      "\"" + p.packing + "\"");
  io::H5Group g = laws_group.group(p.packing);
  g.attribute("packing", p.packing);
  g.write("bulk_modulus_pa", pair(p.bulk_modulus_pa));
  g.write("vp_floor_m_s", pair(p.vp_floor_m_s));
  g.write("bulk_density_kg_m3", pair(p.bulk_density_kg_m3));
  std::string failed;
  for (const std::string& f : p.failed_laws) failed += f + "\n";
  g.write_text("failed_laws", failed);

  write_log_law(g, "attenuation", kAttenuationForm, p.attenuation);
  if (p.peak_attenuation) write_log_law(g, "peak_attenuation", kAttenuationForm, *p.peak_attenuation);
  if (p.quality_factor) {
    io::H5Group q = write_log_law(g, "quality_factor", kQualityForm, *p.quality_factor);
    q.write("column_pulse_length_m", pair(p.quality_factor->column_pulse_length_m));
  }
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
    write_quality(ws, p.wave_speed_quality);
  }
}

// Reading: every shape and value is checked, so a file from another writer
// (or a damaged one) fails with a message naming the dataset instead of
// giving garbage laws.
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

/// An interval [min, max] of a law's data: finite, positive, min <= max; or
/// both NaN (a law with no range: the round law).
Interval read_interval(const io::H5InGroup& g, const std::string& name) {
  const auto v = sized(g, name, 2);
  const bool none = std::isnan(v[0]) && std::isnan(v[1]);
  if (!none && !(std::isfinite(v[0]) && std::isfinite(v[1]) && v[0] > 0 && v[0] <= v[1]))
    bad(g, name, "is [" + format_value(v[0]) + ", " + format_value(v[1]) +
                     "], not a range 0 < min <= max (or NaN, NaN for none)");
  return Interval{v[0], v[1]};
}

/// An estimate {value, stderr}: a NaN stands for "not known"; a known
/// uncertainty is never negative.
Estimate read_estimate(const io::H5InGroup& g, const std::string& name) {
  const auto v = sized(g, name, 2);
  if (std::isinf(v[0]) || std::isinf(v[1]) || v[1] < 0)
    bad(g, name, "is {" + format_value(v[0]) + ", " + format_value(v[1]) +
                     "}: an estimate needs a finite value and a finite uncertainty >= 0 (or NaN)");
  return Estimate{v[0], v[1]};
}

double finite_attribute(const io::H5InGroup& g, const std::string& name) {
  if (!g.has_attribute(name))
    throw IoError(g.file(), "calibration attribute " + g.path() + "@" + name + " is missing",
                  "Regenerate the calibration with `regoseis calibrate`");
  const double v = g.attribute_double(name);
  if (!std::isfinite(v))
    throw IoError(g.file(), "calibration attribute " + g.path() + "@" + name + " is " + format_value(v) +
                                ", not a finite number",
                  "Regenerate the calibration with `regoseis calibrate`");
  return v;
}

FitQuality read_quality(const io::H5InGroup& g) {
  FitQuality q;
  if (g.has_attribute("fit_r2")) q.r2 = g.attribute_double("fit_r2");
  if (g.has_attribute("fit_reduced_chi2")) q.reduced_chi2 = g.attribute_double("fit_reduced_chi2");
  if (g.has_attribute("fit_points")) q.points = static_cast<int>(g.attribute_int("fit_points"));
  return q;
}

/// A 3 x 3 covariance: finite or NaN throughout (not known), symmetric to
/// round-off, with non-negative variances and every 2 x 2 and 3 x 3 principal
/// minor >= 0 (positive semi-definite, Sylvester's criterion for PSD).
std::array<double, 9> read_covariance(const io::H5InGroup& g) {
  if (!g.has("covariance")) bad(g, "covariance", "is missing");
  std::size_t rows = 0, cols = 0;
  const auto c = g.matrix("covariance", rows, cols);
  if (rows != 3 || cols != 3)
    bad(g, "covariance", "is " + std::to_string(rows) + " x " + std::to_string(cols) + ", expected 3 x 3");
  std::array<double, 9> m{};
  bool all_nan = true;
  for (std::size_t k = 0; k < 9; ++k) {
    m[k] = c[k];
    if (!std::isnan(c[k])) all_nan = false;
  }
  if (all_nan) return m;  // no scatter to judge by: the uncertainty is unknown
  double scale = 0;
  for (std::size_t k = 0; k < 9; ++k) {
    if (!std::isfinite(m[k])) bad(g, "covariance", "holds " + format_value(m[k]) + ", not a finite number");
    scale = std::max(scale, std::fabs(m[k]));
  }
  const double tol = 1e-9 * scale;
  for (std::size_t i = 0; i < 3; ++i) {
    if (m[4 * i] < 0) bad(g, "covariance", "has a negative variance " + format_value(m[4 * i]) + " on its diagonal");
    for (std::size_t j = i + 1; j < 3; ++j)
      if (std::fabs(m[3 * i + j] - m[3 * j + i]) > tol)
        bad(g, "covariance", "is not symmetric (" + format_value(m[3 * i + j]) + " against " +
                                 format_value(m[3 * j + i]) + ")");
  }
  const auto minor2 = [&](std::size_t i, std::size_t j) { return m[4 * i] * m[4 * j] - m[3 * i + j] * m[3 * j + i]; };
  const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                     m[2] * (m[3] * m[7] - m[4] * m[6]);
  const double tol2 = 1e-9 * scale * scale, tol3 = 1e-9 * scale * scale * scale;
  if (minor2(0, 1) < -tol2 || minor2(0, 2) < -tol2 || minor2(1, 2) < -tol2 || det < -tol3)
    bad(g, "covariance", "is not positive semi-definite (a principal minor is negative; determinant " +
                             format_value(det) + ")");
  return m;
}

template <class Law>
Law read_log_law(const io::H5InGroup& parent, const std::string& name) {
  const io::H5InGroup g = parent.group(name);
  Law law;
  const auto c = sized(g, "coefficients", 3);
  for (double x : c)
    if (!std::isfinite(x)) bad(g, "coefficients", "holds " + format_value(x) + ", not a finite number");
  for (std::size_t k = 0; k < 3; ++k) law.coefficients[k] = c[k];
  law.covariance = read_covariance(g);
  law.kick_speed_m_s = read_interval(g, "kick_speed_m_s");
  law.pressure_pa = read_interval(g, "pressure_pa");
  law.quality = read_quality(g);
  return law;
}

/// v^2 = A + B (P + dP)^n must be positive at both ends of the law's pressure
/// and kick ranges (it is monotonic in P for B > 0): a law whose squared speed
/// goes negative inside its own data could not have come from those data.
void check_wave_speed(const io::H5InGroup& ws, const WaveSpeedLaw& w) {
  if (!std::isfinite(w.intercept_m2_s2.value) || !std::isfinite(w.slope.value))
    bad(ws, "intercept_m2_s2", "or slope is not finite");
  if (!(w.power > 0 && w.power <= 1)) bad(ws, "@power", "is " + format_value(w.power) + ", expected 0 < n <= 1");
  if (const std::string why = w.imaginary_speed_in_range(); !why.empty())
    bad(ws, "intercept_m2_s2", "and slope give " + why);
}

PackingLaws read_packing(const io::H5InGroup& laws_group, const std::string& name) {
  const io::H5InGroup g = laws_group.group(name);
  PackingLaws p;
  p.packing = g.has_attribute("packing") ? g.attribute_string("packing") : name;
  p.bulk_modulus_pa = read_estimate(g, "bulk_modulus_pa");
  p.vp_floor_m_s = read_estimate(g, "vp_floor_m_s");
  if (g.has("bulk_density_kg_m3")) p.bulk_density_kg_m3 = read_estimate(g, "bulk_density_kg_m3");
  if (g.has("failed_laws")) {
    const std::string text = g.text("failed_laws");
    std::size_t start = 0;
    for (std::size_t k; (k = text.find('\n', start)) != std::string::npos; start = k + 1)
      if (k > start) p.failed_laws.push_back(text.substr(start, k - start));
  }
  if (!g.has("attenuation")) bad(g, "attenuation", "is missing (every packing needs its attenuation law)");
  p.attenuation = read_log_law<AttenuationLaw>(g, "attenuation");
  if (g.has("peak_attenuation")) p.peak_attenuation = read_log_law<AttenuationLaw>(g, "peak_attenuation");
  if (g.has("quality_factor")) {
    p.quality_factor = read_log_law<QualityFactorLaw>(g, "quality_factor");
    const io::H5InGroup q = g.group("quality_factor");
    if (q.has("column_pulse_length_m")) p.quality_factor->column_pulse_length_m = read_estimate(q, "column_pulse_length_m");
  }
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
    check_wave_speed(ws, w);
    p.wave_speed = w;
    p.wave_speed_quality = read_quality(ws);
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
  std::string notes;
  for (const std::string& n : c.notes) notes += n + "\n";
  g.write_text("notes", notes);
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
  if (g.has("notes")) {
    const std::string text = g.text("notes");
    std::size_t start = 0;
    for (std::size_t k; (k = text.find('\n', start)) != std::string::npos; start = k + 1)
      if (k > start) c.notes.push_back(text.substr(start, k - start));
  }
  for (const std::string& name : g.children())
    if (name != "notes") c.packings.push_back(read_packing(g, name));
  if (c.packings.empty())
    throw IoError(path, "has an empty /laws group (no packing)",
                  "Regenerate the calibration with `regoseis calibrate`");
  return c;
}

}  // namespace regoseis::laws
