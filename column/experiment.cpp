#include "column/experiment.hpp"

#include <optional>
#include <utility>

namespace regoseis::column {

Experiment::Experiment(ExperimentOptions options)
    : o_(std::move(options)), cache_(o_.cache_dir.empty() ? default_cache_dir() : o_.cache_dir) {}

bool Experiment::caches(const ColumnScene& scene) const {
  // A given packing is not settled: there is nothing worth caching.
  return o_.use_cache && scene.packing.kind != PackingKind::file;
}

bool Experiment::has_cached(const ColumnScene& scene, const std::string& history) const {
  return caches(scene) && cache_.has(scene, history);
}

Packing Experiment::settle(const ColumnScene& scene, const Checkpoint* resume) const {
  return settle(scene, o_.control, resume);
}

Packing Experiment::settle(const ColumnScene& scene, const RunControl& control, const Checkpoint* resume) const {
  Packing p;
  p.key = packing_key(scene);
  if (caches(scene) && !resume) {
    if (std::optional<SettledColumn> c = cache_.load(scene)) {
      p.column = std::move(*c);
      p.from_cache = true;
      return p;
    }
  }
  p.column = settle_column(scene, o_.progress, control, resume);
  p.steps = p.column.settle_steps;
  p.wall_s = p.column.settle_wall_time_s;
  if (caches(scene)) cache_.store(scene, p.column);
  return p;
}

Packing Experiment::repressurize(const ColumnScene& scene, const Packing& from, const std::string& history) const {
  Packing p;
  p.key = packing_key(scene, history);
  if (caches(scene)) {
    if (std::optional<SettledColumn> c = cache_.load(scene, history)) {
      p.column = std::move(*c);
      p.from_cache = true;
      return p;
    }
  }
  p.column = column::repressurize(scene, from.column, o_.progress, o_.control);
  p.steps = p.column.settle_steps;
  p.wall_s = p.column.settle_wall_time_s;
  if (caches(scene)) cache_.store(scene, p.column, history);
  return p;
}

WaveRun Experiment::wave(const ColumnScene& scene, const SettledColumn& settled, const SnapshotCallback& snapshot) const {
  WaveRun w;
  w.record = run_wave(scene, settled, o_.progress, snapshot, o_.control);
  w.observables = compute_observables(w.record);
  return w;
}

}  // namespace regoseis::column
