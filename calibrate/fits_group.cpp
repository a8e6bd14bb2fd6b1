// The /fits group (docs/file_formats.md, "Calibration file: /fits"): estimates
// as float64[2] (value, one-sigma uncertainty), intervals as float64[2] (min,
// max), each LinearFit as a group, counts and flags as int64 attributes.
#include "calibrate/fits_group.hpp"

#include <algorithm>
#include <cstdint>
#include <sstream>

#include "common/errors.hpp"
#include "io/hdf5_file.hpp"

namespace regoseis::calibrate {

namespace {

using laws::Estimate;
using laws::Interval;

std::vector<double> pair(const Estimate& e) { return {e.value, e.uncertainty}; }
std::vector<double> pair(const Interval& i) { return {i.min, i.max}; }

/// Text on one line: a newline inside would split a record in two.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\t', ' ');
  return s;
}

/// The non-empty lines of a text.
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

void check_name(const std::string& what, const std::string& name) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw ConfigError(what, "a name usable as an HDF5 group (not empty, not \".\", no '/')", "\"" + name + "\"");
}

void write_fit(io::H5Group& parent, const std::string& name, const LinearFit& f) {
  io::H5Group g = parent.group(name);
  const std::size_t k = f.coefficients.size();
  g.write("coefficients", f.coefficients);
  g.write_matrix("covariance", k, k, f.covariance.size() == k * k ? f.covariance : std::vector<double>(k * k, 0.0));
  g.attribute("chi2", f.chi2);
  g.attribute("r2", f.r2);
  g.attribute("points", static_cast<std::int64_t>(f.points));
  g.attribute("dof", static_cast<std::int64_t>(f.dof));
  g.attribute("solved", static_cast<std::int64_t>(f.solved ? 1 : 0));
}

void write_speed(io::H5Group& parent, const SpeedVsPressure& s) {
  io::H5Group g = parent.group("speed");
  g.attribute("kick_speed_m_s", s.kick_speed_m_s);
  g.attribute("power_law_min_pressure_pa", s.power_law_min_pressure_pa);
  g.attribute("plateau_onset_pa", s.plateau_onset_pa);
  g.attribute("plateau_crossing_pa", s.plateau_crossing_pa);
  g.attribute("cases", static_cast<std::int64_t>(s.cases));
  g.attribute("arrived", static_cast<std::int64_t>(s.arrived));
  g.attribute("used", static_cast<std::int64_t>(s.used));
  g.attribute("fallback_regime", static_cast<std::int64_t>(s.fallback_regime ? 1 : 0));
  g.write("exponent", pair(s.exponent));
  g.write("prefactor_m_s", pair(s.prefactor_m_s));
  g.write("plateau_speed_m_s", pair(s.plateau_speed_m_s));
  g.write("pressure_rise_pa", pair(s.pressure_rise_pa));
  g.write("mean_pressure_rise_pa", pair(s.mean_pressure_rise_pa));
  write_fit(g, "log_fit", s.log_fit);
}

void write_packing(io::H5Group& fits_group, const PackingFits& p, std::size_t order) {
  check_name("fits.packing", p.packing);
  io::H5Group g = fits_group.group(p.packing);
  g.attribute("packing", p.packing);
  g.attribute("order", static_cast<std::int64_t>(order));
  g.attribute("best_power_index", static_cast<std::int64_t>(p.best_power_index));
  g.attribute("cases", static_cast<std::int64_t>(p.cases));
  g.attribute("arrived", static_cast<std::int64_t>(p.arrived));
  g.attribute("jammed", static_cast<std::int64_t>(p.jammed));
  g.attribute("used", static_cast<std::int64_t>(p.used));
  g.write("bulk_modulus_pa", pair(p.bulk_modulus_pa));
  g.write("vp_floor_m_s", pair(p.vp_floor_m_s));
  g.write("bulk_density_kg_m3", pair(p.bulk_density_kg_m3));
  g.write("wave_speed_pressure_pa", pair(p.wave_speed_pressure_pa));
  g.write("wave_speed_kick_speed_m_s", pair(p.wave_speed_kick_speed_m_s));
  g.write("attenuation_pressure_pa", pair(p.attenuation_pressure_pa));
  g.write("attenuation_kick_speed_m_s", pair(p.attenuation_kick_speed_m_s));
  g.write("peak_attenuation_pressure_pa", pair(p.peak_attenuation_pressure_pa));
  g.write("peak_attenuation_kick_speed_m_s", pair(p.peak_attenuation_kick_speed_m_s));
  g.write("quality_factor_pressure_pa", pair(p.quality_factor_pressure_pa));
  g.write("quality_factor_kick_speed_m_s", pair(p.quality_factor_kick_speed_m_s));

  io::H5Group sq = g.group("squared_speed");
  for (std::size_t j = 0; j < p.squared_speed.size(); ++j) {
    write_fit(sq, std::to_string(j), p.squared_speed[j].fit);
  }
  std::vector<double> powers;
  for (const auto& s : p.squared_speed) powers.push_back(s.power);
  sq.write("powers", powers);

  write_fit(g, "attenuation_law", p.attenuation_law);
  write_fit(g, "peak_attenuation_law", p.peak_attenuation_law);
  write_fit(g, "quality_factor_law", p.quality_factor_law);
  write_fit(g, "attenuation_vs_dissipation", p.attenuation_vs_dissipation);
  write_fit(g, "dissipated_vs_kick", p.dissipated_vs_kick);
  write_fit(g, "pressure_rise_law", p.pressure_rise_law);
  write_fit(g, "mean_pressure_rise_law", p.mean_pressure_rise_law);
  std::string failed;
  for (const auto& [law, why] : p.failed_laws) failed += law + "\t" + one_line(why) + "\n";
  g.write_text("failed_laws", failed);

  const std::size_t m = p.case_attenuation.size();
  const std::size_t sizes[] = {p.case_index.size(),          p.case_peak_attenuation.size(),
                               p.case_ln_e0.size(),          p.case_depth_m.size(),
                               p.case_quality_factor.size(), p.case_pulse_length_m.size(),
                               p.case_propagation_attenuation.size(), p.case_entry_fraction.size()};
  for (std::size_t n : sizes)
    if (n != m)
      throw ConfigError("fits." + p.packing + ".case_attenuation", "per-case fits of one length (" +
                                                                       std::to_string(m) + " cases)",
                        std::to_string(n));
  std::vector<std::int64_t> index(p.case_index.begin(), p.case_index.end());
  std::vector<double> a, peak, q, length, depth, prop, entry;
  for (std::size_t i = 0; i < m; ++i) {
    prop.insert(prop.end(), {p.case_propagation_attenuation[i].value, p.case_propagation_attenuation[i].uncertainty});
    entry.insert(entry.end(), {p.case_entry_fraction[i].value, p.case_entry_fraction[i].uncertainty});
    a.insert(a.end(), {p.case_attenuation[i].value, p.case_attenuation[i].uncertainty});
    peak.insert(peak.end(), {p.case_peak_attenuation[i].value, p.case_peak_attenuation[i].uncertainty});
    q.insert(q.end(), {p.case_quality_factor[i].value, p.case_quality_factor[i].uncertainty});
    length.insert(length.end(), {p.case_pulse_length_m[i].value, p.case_pulse_length_m[i].uncertainty});
    depth.insert(depth.end(), {p.case_depth_m[i].min, p.case_depth_m[i].max});
  }
  g.write("case_index", index);
  g.write_matrix("case_attenuation_a_per_m", m, 2, a);
  g.write_matrix("case_peak_attenuation_a_per_m", m, 2, peak);
  g.write("case_peak_attenuation_ln_e0", p.case_ln_e0);
  g.write_matrix("case_attenuation_depth_m", m, 2, depth);
  g.write_matrix("case_quality_factor", m, 2, q);
  g.write_matrix("case_pulse_length_m", m, 2, length);
  g.write_matrix("case_propagation_attenuation_a_per_m", m, 2, prop);
  g.write_matrix("case_entry_energy_fraction", m, 2, entry);
  // Rejected cases: their indices, and one line of reasons each (" | " between reasons).
  std::vector<std::int64_t> rejected;
  std::string reasons;
  for (const RejectedCase& r : p.rejected) {
    rejected.push_back(r.case_index);
    std::string line;
    for (std::size_t k = 0; k < r.reasons.size(); ++k) line += (k ? " | " : "") + one_line(r.reasons[k]);
    reasons += line + "\n";
  }
  g.write("rejected_case_index", rejected);
  g.write_text("rejected_reasons", reasons);

  // One group per kick label: the union of the three per-kick maps.
  std::vector<std::string> labels;
  for (const auto& [l, v] : p.kick_speed_m_s) labels.push_back(l);
  for (const auto* m2 : {&p.attenuation_by_kick, &p.dissipated_by_kick, &p.peak_attenuation_by_kick,
                         &p.quality_factor_by_kick, &p.pulse_length_by_kick, &p.propagation_attenuation_by_kick,
                         &p.entry_fraction_by_kick})
    for (const auto& [l, e] : *m2) labels.push_back(l);
  for (const auto& [l, s] : p.speed_by_kick) labels.push_back(l);
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  io::H5Group kicks = g.group("kicks");
  for (const std::string& label : labels) {
    check_name("fits." + p.packing + ".kick_label", label);
    io::H5Group k = kicks.group(label);
    k.attribute("label", label);
    if (auto it = p.kick_speed_m_s.find(label); it != p.kick_speed_m_s.end())
      k.attribute("kick_speed_m_s", it->second);
    if (auto it = p.attenuation_by_kick.find(label); it != p.attenuation_by_kick.end())
      k.write("attenuation_a_per_m", pair(it->second));
    if (auto it = p.dissipated_by_kick.find(label); it != p.dissipated_by_kick.end())
      k.write("dissipated_fraction", pair(it->second));
    if (auto it = p.peak_attenuation_by_kick.find(label); it != p.peak_attenuation_by_kick.end())
      k.write("peak_attenuation_a_per_m", pair(it->second));
    if (auto it = p.quality_factor_by_kick.find(label); it != p.quality_factor_by_kick.end())
      k.write("quality_factor", pair(it->second));
    if (auto it = p.pulse_length_by_kick.find(label); it != p.pulse_length_by_kick.end())
      k.write("pulse_length_m", pair(it->second));
    if (auto it = p.propagation_attenuation_by_kick.find(label); it != p.propagation_attenuation_by_kick.end())
      k.write("propagation_attenuation_a_per_m", pair(it->second));
    if (auto it = p.entry_fraction_by_kick.find(label); it != p.entry_fraction_by_kick.end())
      k.write("entry_energy_fraction", pair(it->second));
    if (auto it = p.speed_by_kick.find(label); it != p.speed_by_kick.end()) write_speed(k, it->second);
  }
}

// ---------------------------------------------------------------- reading
// Every shape is checked, so a damaged file fails naming the dataset.

[[noreturn]] void bad(const io::H5InGroup& g, const std::string& name, const std::string& problem) {
  throw IoError(g.file(), "calibration " + g.path() + "/" + name + " " + problem,
                "Refit with `regoseis calibrate` (layout in docs/file_formats.md, \"Calibration file: /fits\")");
}

io::H5InGroup child(const io::H5InGroup& g, const std::string& name) {
  if (!g.has(name)) bad(g, name, "is missing");
  return g.group(name);
}

std::vector<double> sized(const io::H5InGroup& g, const std::string& name, std::size_t n) {
  if (!g.has(name)) bad(g, name, "is missing");
  std::vector<double> v = g.doubles(name);
  if (v.size() != n) bad(g, name, "has " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
  return v;
}

Estimate read_estimate(const io::H5InGroup& g, const std::string& name) {
  const auto v = sized(g, name, 2);
  return {v[0], v[1]};
}

Interval read_interval(const io::H5InGroup& g, const std::string& name) {
  const auto v = sized(g, name, 2);
  return {v[0], v[1]};
}

double attr_double(const io::H5InGroup& g, const std::string& name) {
  if (!g.has_attribute(name)) bad(g, "@" + name, "is missing");
  return g.attribute_double(name);
}

std::int64_t attr_int(const io::H5InGroup& g, const std::string& name) {
  if (!g.has_attribute(name)) bad(g, "@" + name, "is missing");
  return g.attribute_int(name);
}

std::vector<double> matrix(const io::H5InGroup& g, const std::string& name, std::size_t rows, std::size_t cols) {
  if (!g.has(name)) bad(g, name, "is missing");
  std::size_t r = 0, c = 0;
  std::vector<double> v = g.matrix(name, r, c);
  // A zero-row matrix reads back with whatever column count; only its size matters.
  if (rows == 0 && v.empty()) return v;
  if (r != rows || c != cols)
    bad(g, name,
        "is " + std::to_string(r) + " x " + std::to_string(c) + ", expected " + std::to_string(rows) + " x " +
            std::to_string(cols));
  return v;
}

LinearFit read_fit(const io::H5InGroup& parent, const std::string& name) {
  const io::H5InGroup g = child(parent, name);
  LinearFit f;
  if (!g.has("coefficients")) bad(g, "coefficients", "is missing");
  f.coefficients = g.doubles("coefficients");
  const std::size_t k = f.coefficients.size();
  f.covariance = matrix(g, "covariance", k, k);
  f.chi2 = attr_double(g, "chi2");
  f.r2 = attr_double(g, "r2");
  f.points = static_cast<int>(attr_int(g, "points"));
  f.dof = static_cast<int>(attr_int(g, "dof"));
  f.solved = attr_int(g, "solved") != 0;
  return f;
}

SpeedVsPressure read_speed(const io::H5InGroup& kick) {
  const io::H5InGroup g = child(kick, "speed");
  SpeedVsPressure s;
  s.kick_speed_m_s = attr_double(g, "kick_speed_m_s");
  s.power_law_min_pressure_pa = attr_double(g, "power_law_min_pressure_pa");
  s.plateau_onset_pa = attr_double(g, "plateau_onset_pa");
  s.plateau_crossing_pa = attr_double(g, "plateau_crossing_pa");
  s.cases = static_cast<int>(attr_int(g, "cases"));
  s.arrived = static_cast<int>(attr_int(g, "arrived"));
  s.used = static_cast<int>(attr_int(g, "used"));
  s.fallback_regime = attr_int(g, "fallback_regime") != 0;
  s.exponent = read_estimate(g, "exponent");
  s.prefactor_m_s = read_estimate(g, "prefactor_m_s");
  s.plateau_speed_m_s = read_estimate(g, "plateau_speed_m_s");
  s.pressure_rise_pa = read_estimate(g, "pressure_rise_pa");
  s.mean_pressure_rise_pa = read_estimate(g, "mean_pressure_rise_pa");
  s.log_fit = read_fit(g, "log_fit");
  return s;
}

PackingFits read_packing(const io::H5InGroup& fits_group, const std::string& name) {
  const io::H5InGroup g = child(fits_group, name);
  PackingFits p;
  p.packing = g.has_attribute("packing") ? g.attribute_string("packing") : name;
  p.best_power_index = static_cast<int>(attr_int(g, "best_power_index"));
  p.cases = static_cast<int>(attr_int(g, "cases"));
  p.arrived = static_cast<int>(attr_int(g, "arrived"));
  p.jammed = static_cast<int>(attr_int(g, "jammed"));
  p.used = static_cast<int>(attr_int(g, "used"));
  p.bulk_modulus_pa = read_estimate(g, "bulk_modulus_pa");
  p.vp_floor_m_s = read_estimate(g, "vp_floor_m_s");
  p.bulk_density_kg_m3 = read_estimate(g, "bulk_density_kg_m3");
  p.wave_speed_pressure_pa = read_interval(g, "wave_speed_pressure_pa");
  p.wave_speed_kick_speed_m_s = read_interval(g, "wave_speed_kick_speed_m_s");
  p.attenuation_pressure_pa = read_interval(g, "attenuation_pressure_pa");
  p.attenuation_kick_speed_m_s = read_interval(g, "attenuation_kick_speed_m_s");
  p.peak_attenuation_pressure_pa = read_interval(g, "peak_attenuation_pressure_pa");
  p.peak_attenuation_kick_speed_m_s = read_interval(g, "peak_attenuation_kick_speed_m_s");
  p.quality_factor_pressure_pa = read_interval(g, "quality_factor_pressure_pa");
  p.quality_factor_kick_speed_m_s = read_interval(g, "quality_factor_kick_speed_m_s");

  const io::H5InGroup sq = child(g, "squared_speed");
  if (!sq.has("powers")) bad(sq, "powers", "is missing");
  const std::vector<double> powers = sq.doubles("powers");
  for (std::size_t j = 0; j < powers.size(); ++j) p.squared_speed.push_back({powers[j], read_fit(sq, std::to_string(j))});
  if (p.best_power_index < 0 || (!powers.empty() && static_cast<std::size_t>(p.best_power_index) >= powers.size()))
    bad(g, "@best_power_index", "is outside the squared-speed fits");

  p.attenuation_law = read_fit(g, "attenuation_law");
  p.peak_attenuation_law = read_fit(g, "peak_attenuation_law");
  p.quality_factor_law = read_fit(g, "quality_factor_law");
  p.attenuation_vs_dissipation = read_fit(g, "attenuation_vs_dissipation");
  p.dissipated_vs_kick = read_fit(g, "dissipated_vs_kick");
  p.pressure_rise_law = read_fit(g, "pressure_rise_law");
  p.mean_pressure_rise_law = read_fit(g, "mean_pressure_rise_law");
  if (!g.has("failed_laws")) bad(g, "failed_laws", "is missing");
  for (const std::string& line : lines(g.text("failed_laws"))) {
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos) bad(g, "failed_laws", "has a line without a tab: \"" + line + "\"");
    p.failed_laws[line.substr(0, tab)] = line.substr(tab + 1);
  }

  if (!g.has("case_index")) bad(g, "case_index", "is missing");
  const std::vector<std::int64_t> index = g.integers("case_index");
  const std::size_t m = index.size();
  const std::vector<double> a = matrix(g, "case_attenuation_a_per_m", m, 2);
  const std::vector<double> peak = matrix(g, "case_peak_attenuation_a_per_m", m, 2);
  const std::vector<double> e0 = sized(g, "case_peak_attenuation_ln_e0", m);
  const std::vector<double> depth = matrix(g, "case_attenuation_depth_m", m, 2);
  const std::vector<double> q = matrix(g, "case_quality_factor", m, 2);
  const std::vector<double> length = matrix(g, "case_pulse_length_m", m, 2);
  const std::vector<double> prop = matrix(g, "case_propagation_attenuation_a_per_m", m, 2);
  const std::vector<double> entry = matrix(g, "case_entry_energy_fraction", m, 2);
  for (std::size_t i = 0; i < m; ++i) {
    p.case_index.push_back(static_cast<int>(index[i]));
    p.case_attenuation.push_back({a[2 * i], a[2 * i + 1]});
    p.case_peak_attenuation.push_back({peak[2 * i], peak[2 * i + 1]});
    p.case_ln_e0.push_back(e0[i]);
    p.case_depth_m.push_back({depth[2 * i], depth[2 * i + 1]});
    p.case_quality_factor.push_back({q[2 * i], q[2 * i + 1]});
    p.case_pulse_length_m.push_back({length[2 * i], length[2 * i + 1]});
    p.case_propagation_attenuation.push_back({prop[2 * i], prop[2 * i + 1]});
    p.case_entry_fraction.push_back({entry[2 * i], entry[2 * i + 1]});
  }
  if (!g.has("rejected_case_index")) bad(g, "rejected_case_index", "is missing");
  const std::vector<std::int64_t> rejected = g.integers("rejected_case_index");
  const std::vector<std::string> reasons = lines(g.has("rejected_reasons") ? g.text("rejected_reasons") : "");
  if (reasons.size() != rejected.size())
    bad(g, "rejected_reasons", "has " + std::to_string(reasons.size()) + " lines for " +
                                   std::to_string(rejected.size()) + " rejected cases");
  for (std::size_t i = 0; i < rejected.size(); ++i) {
    RejectedCase r;
    r.case_index = static_cast<int>(rejected[i]);
    std::size_t start = 0;
    const std::string& line = reasons[i];
    for (std::size_t k; (k = line.find(" | ", start)) != std::string::npos; start = k + 3)
      r.reasons.push_back(line.substr(start, k - start));
    r.reasons.push_back(line.substr(start));
    p.rejected.push_back(std::move(r));
  }

  const io::H5InGroup kicks = child(g, "kicks");
  for (const std::string& group_name : kicks.children()) {
    const io::H5InGroup k = kicks.group(group_name);
    const std::string label = k.has_attribute("label") ? k.attribute_string("label") : group_name;
    if (k.has_attribute("kick_speed_m_s")) p.kick_speed_m_s[label] = k.attribute_double("kick_speed_m_s");
    if (k.has("attenuation_a_per_m")) p.attenuation_by_kick[label] = read_estimate(k, "attenuation_a_per_m");
    if (k.has("dissipated_fraction")) p.dissipated_by_kick[label] = read_estimate(k, "dissipated_fraction");
    if (k.has("peak_attenuation_a_per_m"))
      p.peak_attenuation_by_kick[label] = read_estimate(k, "peak_attenuation_a_per_m");
    if (k.has("quality_factor")) p.quality_factor_by_kick[label] = read_estimate(k, "quality_factor");
    if (k.has("pulse_length_m")) p.pulse_length_by_kick[label] = read_estimate(k, "pulse_length_m");
    if (k.has("propagation_attenuation_a_per_m"))
      p.propagation_attenuation_by_kick[label] = read_estimate(k, "propagation_attenuation_a_per_m");
    if (k.has("entry_energy_fraction")) p.entry_fraction_by_kick[label] = read_estimate(k, "entry_energy_fraction");
    if (k.has("speed")) p.speed_by_kick[label] = read_speed(k);
  }
  return p;
}

}  // namespace

void write_fits(io::H5Group& root, const FitReport& fits) {
  io::H5Group g = root.group("fits");
  std::string text;
  for (const std::string& w : fits.warnings) {
    // One warning per line: a newline inside one would split it in two.
    std::string line = w;
    std::replace(line.begin(), line.end(), '\n', ' ');
    text += line + "\n";
  }
  g.write_text("warnings", text);
  for (std::size_t i = 0; i < fits.packings.size(); ++i) write_packing(g, fits.packings[i], i);
}

FitReport read_fits(const io::H5InGroup& root) {
  if (!root.has("fits"))
    throw IoError(root.file(), "is a calibration file without a /fits group",
                  "Refit with `regoseis calibrate` (it rewrites /fits from the stored cases)");
  const io::H5InGroup g = root.group("fits");
  FitReport r;
  if (g.has("warnings")) {
    std::istringstream in(g.text("warnings"));
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) r.warnings.push_back(line);
  }
  std::vector<std::pair<std::int64_t, PackingFits>> packings;
  for (const std::string& name : g.children()) {
    if (name == "warnings") continue;
    const io::H5InGroup pg = g.group(name);
    packings.emplace_back(attr_int(pg, "order"), read_packing(g, name));
  }
  // HDF5 lists groups by name; the writer's order is kept in @order.
  std::stable_sort(packings.begin(), packings.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, p] : packings) r.packings.push_back(std::move(p));
  return r;
}

}  // namespace regoseis::calibrate
