#include "mission/calibration_source.hpp"

#include <cmath>
#include <filesystem>

#include "calibrate/laws/laws_group.hpp"
#include "common/errors.hpp"
#include "common/format.hpp"

// Set by mission/CMakeLists.txt; the fallbacks keep the library usable elsewhere.
#ifndef REGOSEIS_SOURCE_DEFAULT_CALIBRATION
#define REGOSEIS_SOURCE_DEFAULT_CALIBRATION "scenarios/calibration/default_calibration.h5"
#endif
#ifndef REGOSEIS_INSTALLED_DEFAULT_CALIBRATION
#define REGOSEIS_INSTALLED_DEFAULT_CALIBRATION "/usr/local/share/regoseis/calibration/default_calibration.h5"
#endif

namespace regoseis::mission {

std::vector<std::string> default_calibration_candidates() {
  return {REGOSEIS_SOURCE_DEFAULT_CALIBRATION, REGOSEIS_INSTALLED_DEFAULT_CALIBRATION};
}

LoadedCalibration load_calibration(const CalibrationChoice& choice,
                                   const std::vector<std::string>& default_candidates) {
  LoadedCalibration out;
  out.origin = choice.origin;
  switch (choice.kind) {
    case CalibrationChoice::Kind::Study:
      out.requested = "study";
      out.laws = laws::study_round_law();
      return out;
    case CalibrationChoice::Kind::File:
      out.requested = choice.path;
      out.laws = laws::read_calibration(choice.path);
      return out;
    case CalibrationChoice::Kind::Default:
      break;
  }
  out.requested = "default";
  for (const std::string& p : default_candidates) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) {
      out.laws = laws::read_calibration(p);
      return out;
    }
  }
  out.laws = laws::study_round_law();
  out.fell_back_to_round_law = true;
  out.note = "no shipped calibration yet (looked for " +
             (default_candidates.empty() ? std::string("nothing") : default_candidates.front()) +
             (default_candidates.size() > 1 ? " and the installed copy" : "") +
             "): the default is the study's round law until `regoseis calibrate` ships one";
  return out;
}

namespace {
std::string law_number(double x) { return text::general(x, 4); }
std::string signed_term(double c, const std::string& what) {
  return (c < 0 ? " - " : " + ") + law_number(std::abs(c)) + " " + what;
}
std::string range(const laws::Interval& i, const std::string& unit) {
  return law_number(i.min) + "-" + law_number(i.max) + " " + unit;
}
}  // namespace

std::string describe_attenuation(const laws::AttenuationLaw& law) {
  const auto& c = law.coefficients;
  std::string s = "ln a = " + law_number(c[0]);
  if (c[1] != 0.0) s += signed_term(c[1], "ln(v / 1 m/s)");
  if (c[2] != 0.0) s += signed_term(c[2], "ln(P / 1 Pa)");
  if (law.is_constant()) s += " (a = " + law_number(std::exp(c[0])) + " per metre)";
  const double sd = std::sqrt(std::max(law.covariance[0], 0.0));
  if (sd > 0) s += ", sigma(c0) = " + law_number(sd);
  return s;
}

std::string describe_wave_speed(const laws::WaveSpeedLaw& law) {
  std::string s = "v_p^2 = " + law_number(law.intercept_m2_s2.value) + " m^2/s^2 + " + law_number(law.slope.value) +
                  " (P + dP)^" + law_number(law.power);
  if (law.rise_coefficient_pa != 0.0)
    s += ", dP = " + law_number(law.rise_coefficient_pa) + " Pa (v / 1 m/s)^" + law_number(law.rise_exponent);
  return s;
}

std::string describe_validity(const laws::Interval& speed_m_s, const laws::Interval& pressure_pa) {
  const bool has_v = std::isfinite(speed_m_s.min) && std::isfinite(speed_m_s.max);
  const bool has_p = std::isfinite(pressure_pa.min) && std::isfinite(pressure_pa.max);
  if (!has_v && !has_p) return "no validity range recorded";
  std::string s;
  if (has_v) s += "kick speed " + range(speed_m_s, "m/s");
  if (has_p) s += (s.empty() ? "" : ", ") + std::string("pressure ") + range(pressure_pa, "Pa");
  return s;
}

}  // namespace regoseis::mission
