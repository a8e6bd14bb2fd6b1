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
#include "mission/source_model.hpp"
#include "mission/thresholds.hpp"

namespace regoseis::mission {

/// What a mission observed, to hold the prediction against (docs/validation.md).
struct Observation {
  enum class Compare { Threshold, CraterRadius, Regime, DecayExponent };
  enum class Bound { About, AtMost, AtLeast };
  std::string description;   // "boulders moved by centimetres out to about 30 m"
  std::string source;        // "Honda et al. 2021, Icarus 114530"
  Compare compare = Compare::Threshold;
  Threshold::Kind threshold = Threshold::Kind::Displacement;  // for Compare::Threshold
  double size_m = 0;         // the boulder size of a boulder threshold [m]
  Bound bound = Bound::About;
  double distance_m = 0;     // the observed extent or crater radius [m]
  std::string regime;        // for Compare::Regime: "seismic", "excavation" or "outside"
  // For Compare::DecayExponent: the observed n of v ~ R^n between two distances.
  double from_m = 0, to_m = 0;  // [m]
  double exponent = 0;          // [-]
};

/// A decay exponent agrees when the prediction lies within this of the
/// observed one, on one band at least (docs/validation.md, "Criteria") [-].
inline constexpr double kExponentTolerance = 0.5;

/// An observation against the prediction: the predicted figure on each band
/// and whether they agree by the criterion docs/validation.md states.
struct ObservationResult {
  Observation observation;
  bool comparable = true;                 // false: the model makes no such prediction here
  std::array<double, 3> predicted_m{};    // by Band: a distance [m] or, for a decay, the exponent [-]
  std::string predicted;                  // in words
  bool agrees = false;                    // the band agrees (docs/validation.md, "Criteria")
  bool central_agrees = false;            // the central estimate alone agrees, by the same rule
  std::string sentence;                   // for the verdict
};

struct MissionInput {
  std::string name;           // "Hayabusa2 SCI on Ryugu"
  Event event;
  SourceSpec source;
  BodyInput body;
  PressureModel pressure;
  std::vector<double> distances_m;           // table rows [m] > 0
  ThresholdSpec thresholds;
  std::optional<double> far_side_distance_m; // [m] > 0
  std::vector<Observation> observations;
  std::string packing = "rcp";
  PropagationOptions options{};
};

/// Where the seismic calculation holds (docs/method.md, section 5).
enum class Regime { Seismic, Excavation, Outside };
const char* regime_name(Regime r);  // "seismic", "excavation", "outside"
/// A source zone wider than this fraction of the body's radius is comparable
/// to the body: the half-space spreading and the point-source crater of the
/// model no longer hold.
inline constexpr double kOutsideSourceFraction = 0.2;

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
  SourceDescription source;        // the model, R_s, E_s, c, tau with their origins
  double effective_gravity_m_s2 = 0;  // at the impact site [m/s^2]
  Regime regime = Regime::Seismic;    // of the event as a whole
  std::vector<Regime> row_regimes;    // aligned with rows
  std::vector<std::string> regime_warnings;  // sentences
  std::vector<std::string> fit_warnings;     // poor fits of the laws applied (laws::FitQuality::poor)
  std::vector<ObservationResult> observations;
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
