// Which laws a mission run uses: the shipped default calibration (or the study's
// round law while none is shipped), the round law by name, or a calibration file.
// Also the one-line descriptions of a law and its validity that every report prints.
#pragma once

#include <string>
#include <vector>

#include "calibrate/laws/laws.hpp"

namespace regoseis::mission {

/// What the user asked for (`calibration = ...` in a scenario, `--law` or
/// `--calibration` on the command line).
struct CalibrationChoice {
  enum class Kind { Default, Study, File };
  Kind kind = Kind::Default;
  std::string path;    // File: already resolved (scenario-relative paths made absolute or cwd-relative)
  std::string origin;  // where the choice was made: "scenario", "--law", "--calibration", "default"
};

/// The laws in use and how they were chosen.
struct LoadedCalibration {
  laws::Calibration laws;
  std::string requested;  // "default", "study" or the file path, as chosen
  std::string origin;     // CalibrationChoice::origin
  /// Non-empty when the choice could not be honoured as written, e.g. "the
  /// shipped default calibration does not exist yet: the study round law is used".
  std::string note;
  bool fell_back_to_round_law = false;
};

/// Where the shipped default calibration is looked for, first found wins: the
/// source tree's scenarios/calibration/default_calibration.h5, then the
/// installed data folder (<prefix>/share/regoseis/calibration/).
std::vector<std::string> default_calibration_candidates();

/// Loads the laws. A missing default falls back to the round law (and says so
/// in `note`); a named file that is missing or damaged is an IoError.
LoadedCalibration load_calibration(const CalibrationChoice& choice,
                                   const std::vector<std::string>& default_candidates);

/// "ln a = -2.303 + 0.1 ln(v / 1 m/s) - 0.05 ln(P / 1 Pa)" and the like: the law
/// with its figures, for reports.
std::string describe_attenuation(const laws::AttenuationLaw& law);
std::string describe_wave_speed(const laws::WaveSpeedLaw& law);
/// "kick speed 0.01-5 m/s, pressure 0.1-5e+04 Pa" or "no validity range recorded".
std::string describe_validity(const laws::Interval& speed_m_s, const laws::Interval& pressure_pa);

}  // namespace regoseis::mission
