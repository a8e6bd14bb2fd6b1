// The rendering of one column run's result, for people (text) and for
// machines (JSON): what `regoseis simulate` prints. A new format is a function
// over RunSummary beside these two.
#pragma once

#include <string>

#include "column/experiment.hpp"
#include "column/run_writer.hpp"
#include "common/json.hpp"

namespace regoseis::column {

/// One finished run and what it wrote.
struct RunSummary {
  std::string scene_path;
  const ColumnScene& scene;
  const Packing& packing;
  const WaveRun& wave;
  RunProvenance provenance{};
  double wall_time_s = 0;           // the whole run, settling included
  std::string output{};              // the run file ("" when none)
  std::string exported_packing{};    // the LAMMPS data file ("" when none)
  std::string snapshots_path{};      // "" when no snapshots
  std::size_t snapshot_frames = 0;
};

json::Value run_summary_json(const RunSummary& run);
std::string run_summary_text(const RunSummary& run);

}  // namespace regoseis::column
