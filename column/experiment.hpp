// One column experiment as every caller runs it (docs/method.md §2): the
// settled packing, from the packing cache or settled here and stored; the
// same packing moved along a pressure path; the wave and what it measures.
// cli/, calibrate/ and study/ call this and never string the phases, the
// cache and the observables together themselves.
#pragma once

#include <cstdint>
#include <string>

#include "column/observables.hpp"
#include "column/protocol.hpp"
#include "column/packing_cache.hpp"

namespace regoseis::column {

struct ExperimentOptions {
  std::string cache_dir;      // settled packings; "" = default_cache_dir()
  bool use_cache = true;      // false: settle anew and store nothing
  ProgressCallback progress;  // the column's phases, for a progress line
  /// Stop requests for every phase; a checkpoint sink for the settling and, at
  /// the kick, for the wave (run_wave). A pressure-path step is stop-only.
  RunControl control;
};

/// A settled packing and where it came from.
struct Packing {
  SettledColumn column;
  bool from_cache = false;
  std::string key;            // packing_key(scene, history)
  // What this run spent reaching it (0 when it came from the cache).
  std::int64_t steps = 0;
  double wall_s = 0;
};

/// The recorded wave and its observables (peaks located between samples).
struct WaveRun {
  WaveRecord record;
  Observables observables;
};

class Experiment {
 public:
  explicit Experiment(ExperimentOptions options);

  /// The scene's settled packing: from the cache (unless `resume` is given),
  /// else settled (continuing `resume` bit for bit) and stored. A given packing
  /// (kind file) is not settled and never cached.
  Packing settle(const ColumnScene& scene, const Checkpoint* resume = nullptr) const;
  /// As settle, with its own steering (a sweep's per-group checkpoint file).
  Packing settle(const ColumnScene& scene, const RunControl& control, const Checkpoint* resume) const;

  /// The packing `from` moved to the scene's pressure quasi-statically (the
  /// sweep's pressure path, `history` naming the pressures it went through):
  /// from the cache, else repressurized and stored.
  Packing repressurize(const ColumnScene& scene, const Packing& from, const std::string& history) const;

  /// Kicks and records from a settled packing, and measures.
  WaveRun wave(const ColumnScene& scene, const SettledColumn& settled, const SnapshotCallback& snapshot = {}) const;

  /// Whether the cache holds the scene's packing (reached by `history`).
  bool has_cached(const ColumnScene& scene, const std::string& history = "") const;

  const ExperimentOptions& options() const { return o_; }

 private:
  bool caches(const ColumnScene& scene) const;
  ExperimentOptions o_;
  PackingCache cache_;
};

}  // namespace regoseis::column
