// Runs a sweep's cases: groups that share a settled packing run in order (one
// settle, or one settle and a pressure path, per group), each finished case is
// stored at once, and a rank of an MPI job takes every size-th group.
#pragma once

#include <functional>
#include <string>

#include "calibrate/case_store.hpp"
#include "calibrate/sweep.hpp"
#include "column/observables.hpp"
#include "column/protocol.hpp"

namespace regoseis::calibrate {

struct SweepProgress {
  std::size_t done = 0, total = 0;   // cases of this rank
  std::string current;               // case id or phase
  double wall_s = 0, eta_s = -1;
};

struct SweepOptions {
  std::string cache_dir;   // settled packings (shared between runs and ranks)
  bool use_cache = true;
  int rank = 0, ranks = 1;
  std::function<void(const SweepProgress&)> progress;
  column::ProgressCallback column_progress;
  /// Stop requests interrupt the case in progress (Interrupted); the cases
  /// already stored are kept and --resume runs the rest. A settle in progress
  /// (the first of a case group, not found in the cache) is checkpointed as
  /// well, on the stop and every checkpoint_interval_s of wall time, beside
  /// the stored cases (settle_checkpoint_path); the next run of the sweep
  /// continues it bit for bit, and it is removed when the settle finishes.
  /// A pressure-path step and a wave are stop-only: they rerun from their start
  /// (the packing they start from is in the cache). `control.save_checkpoint`
  /// and `control.checkpoint_interval_s` are not used.
  column::RunControl control;
  double checkpoint_interval_s = 300;  // wall seconds; 0 or less: only on a stop
};

/// Where the checkpoint of a group's settle in progress is kept: in the case
/// store's folder, named after the group's first case
/// (settling_<case id>.checkpoint.h5). It is resumed only for the same group's
/// scene (column::read_checkpoint checks the scene, options and build); a
/// checkpoint of another scene or a damaged one is ignored and overwritten.
std::string settle_checkpoint_path(const CaseStore& store, const CaseGroup& group);

/// The column result as the fits see it.
CaseResult case_result(const Sweep& s, const Case& c, const column::SettledColumn& settled,
                       const column::WaveRecord& rec, const column::Observables& o);

/// Runs every case of this rank's groups that `store` does not hold yet.
/// Returns the number of cases run.
std::size_t run_sweep(const Sweep& s, const CaseStore& store, const SweepOptions& o);

}  // namespace regoseis::calibrate
