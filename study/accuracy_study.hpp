// The accuracy-against-cost study (`regoseis study accuracy`): for reference
// column cases, vary one numerical knob at a time and measure what it does to
// the wave speed, to the energy budget and to the wall time.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "column/protocol.hpp"
#include "column/scene.hpp"
#include "io/toml_reader.hpp"

namespace regoseis::study {

/// The knobs, each one number. Wave knobs change only the record phase (the
/// settled packing is shared); packing knobs change the packing and settle anew.
enum class Knob {
  time_step_fraction,  // numerics.time_step_fraction: dt / t_c at the kick speed [-]
  skin,                // numerics.skin_m, the Verlet skin [m]
  sample_interval,     // protocol.sample_interval_s, the probe clock [s]
  cells_across,        // grains across the periodic cell (cell width / mean diameter) [-]
  settle_tolerance,    // factor on the three steady-state thresholds of the relaxation [-]
};

const char* knob_name(Knob k);   // the study file's key, e.g. "time_step_fraction"
const char* knob_unit(Knob k);   // "-", "m", "s"
bool is_packing_knob(Knob k);    // cells_across, settle_tolerance

struct KnobSweep {
  Knob knob;
  std::vector<double> values;  // ascending
  double reference = 0;        // the converged setting (the finest), one of values
};

struct AccuracyStudy {
  std::string name, source_file, source_text;
  std::vector<column::ColumnScene> scenes;  // the reference packings, as in their scene files
  std::vector<double> pressures_pa;         // e.g. one low and one high overburden
  std::vector<double> kicks_m_s;            // e.g. 0.01 and 5
  std::vector<KnobSweep> knobs;
};

/// Reads a study file (scenarios/study/*.toml; scene paths relative to it).
/// ConfigError with file:line:column.
AccuracyStudy read_accuracy_study(const std::string& path);
AccuracyStudy parse_accuracy_study(const io::TomlDocument& doc);

/// The scene's value of a knob (what the scene file sets: the default).
double default_value(const column::ColumnScene& scene, Knob k);
/// The scene with one knob set. For cells_across a crystal gets that many sites
/// along x (and the even row count nearest a square cell), a random packing the
/// grain count whose square cell is that many mean diameters wide at the same
/// height. Throws ConfigError when the result is not a valid scene.
column::ColumnScene with_knob(const column::ColumnScene& scene, Knob k, double value);

/// One run of the study.
struct AccuracyRow {
  std::string scene;        // the scene's name
  std::string packing;      // "hcp" or "rcp"
  double overburden_pa = 0, kick_m_s = 0;
  Knob knob = Knob::time_step_fraction;
  double value = 0;
  bool interpolated = true;   // peak located between samples (false: the largest sample)
  bool is_reference = false;  // the converged setting of this knob
  bool is_default = false;    // the scene file's setting
  int grains = 0;
  bool arrived = false, steady = false, jammed = false;
  double wave_speed_m_s = 0;
  double arrival_time_s = 0;
  double deviation = 0;             // wave speed / reference's - 1 [-]
  double energy_budget_error = 0;   // largest |residual| / kick energy [-]
  double time_step_s = 0;
  double wave_wall_s = 0;           // the record phase
  double settle_wall_s = 0;         // settling the packing this row used (as measured when it settled)
  double cost_s = 0;                // what the knob costs per run: wave wall, plus settling for packing knobs
};

struct StudyProgress {
  std::size_t done = 0, total = 0;
  std::string current;
};

struct StudyOptions {
  std::string cache_dir;   // settled packings (column::PackingCache); "" = the default
  bool use_cache = true;
  std::function<void(const StudyProgress&)> progress;
  column::ProgressCallback column_progress;
  column::RunControl control;
};

/// The number of wave runs the study makes (for progress and for planning).
std::size_t count_runs(const AccuracyStudy& s);

/// Runs every case and knob setting; rows grouped by case, then knob, values
/// ascending (the sample-interval knob twice: interpolated, then not).
std::vector<AccuracyRow> run_accuracy_study(const AccuracyStudy& s, const StudyOptions& o);

/// The accuracy the defaults buy, per case: the largest |deviation| over the
/// rows at the scene's default values, and their sum.
struct DefaultsSummary {
  std::string scene, packing;
  double overburden_pa = 0, kick_m_s = 0;
  double worst_deviation = 0;   // over every knob at its default [-]
  Knob worst_knob = Knob::time_step_fraction;
  double total_deviation = 0;   // sum over the knobs: a bound if their errors add [-]
  double wave_wall_s = 0;       // at the default settings
  double settle_wall_s = 0;
};
std::vector<DefaultsSummary> summarize_defaults(const std::vector<AccuracyRow>& rows);

}  // namespace regoseis::study
