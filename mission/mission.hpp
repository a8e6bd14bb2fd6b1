// A mission event analysed end to end from typed inputs: body, propagation
// table, thresholds, far side, validity of the laws and the verdict. The TOML
// parser (scenario.hpp) and the CLI build these inputs; nothing here reads files.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mission/body.hpp"
#include "mission/calibration_source.hpp"
#include "mission/propagation.hpp"
#include "mission/thresholds.hpp"

namespace regoseis::mission {

/// The impact or touchdown.
struct Event {
  std::string description;        // "SCI copper head", "OSIRIS-REx TAGSAM head"
  double mass_kg = 0;             // [kg] > 0; the study compares rocks of this mass
  double speed_m_s = 0;           // v0 [m/s] > 0
  double source_radius_m = 1.0;   // R_s [m] > 0
  std::string source_radius_note; // why this radius ("crater radius, check")
  double kinetic_energy_j() const { return 0.5 * mass_kg * speed_m_s * speed_m_s; }
};

struct ThresholdSpec {
  bool escape_speed = true;                  // the body's escape speed
  std::optional<double> grain_diameter_m;    // one-grain hop sqrt(2 g d) [m]
  std::vector<double> user_speeds_m_s;       // [m/s] > 0
};

struct MissionInput {
  std::string name;           // "Hayabusa2 SCI on Ryugu"
  Event event;
  BodyInput body;
  PressureModel pressure;
  std::vector<double> distances_m;           // table rows [m] > 0
  ThresholdSpec thresholds;
  std::optional<double> far_side_distance_m; // [m] > 0
  std::string packing = "rcp";
  PropagationOptions options{};
};

/// A quick table without a body (`regoseis table`).
struct TableInput {
  double speed_m_s = 0;                   // v0 [m/s]
  double source_radius_m = 1.0;           // [m]
  std::optional<double> pressure_pa;      // constant pressure [Pa]; required unless the law ignores it
  std::vector<double> distances_m;
  std::string packing = "rcp";
};

struct MissionResult {
  bool is_table = false;           // from TableInput: no body, thresholds or verdict
  std::string name;
  std::string scenario_file;       // empty for a table
  Event event;
  std::optional<Body> body;
  PressureModel pressure_model;
  PathPressure pressure;
  bool pressure_given = true;      // false: a table whose law ignores pressure, none stated
  double reach_m = 0;              // farthest distance considered [m]
  std::string packing;
  LoadedCalibration calibration;
  std::string attenuation_law;     // described, with figures
  std::string wave_speed_law;      // described, or why there is none
  std::string validity;            // the laws' validity range, described
  double ln_a_source = 0, sigma_source = 0;
  bool closed_form = false;
  bool has_wave_speed = false;
  std::vector<PropagationRow> rows;
  std::vector<PropagationRow> curve;           // fine log-spaced sampling for plots
  std::vector<Threshold> thresholds;
  std::vector<ThresholdResult> threshold_results;
  std::optional<FarSideResult> far_side;
  std::vector<std::string> extrapolation;      // where the event lies outside the calibration
  std::string verdict;
  std::string summary;                         // one line, for `mission --all`
};

/// Checks every figure of `in` that needs no calibration (signs, the body's
/// consistency, distances within the body) and returns the derived body.
/// ConfigError keys are the scenario file's dotted keys (`body.mass_kg`).
Body validate_mission_input(const MissionInput& in);

/// Runs the analysis. ConfigError (keys as in the scenario file) for inputs
/// out of range; IoError never (the calibration is already loaded).
MissionResult run_mission(const MissionInput& in, const LoadedCalibration& calibration);
MissionResult run_table(const TableInput& in, const LoadedCalibration& calibration);

}  // namespace regoseis::mission
