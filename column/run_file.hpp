// What a column run leaves on disk: one HDF5 run file (scene, settled packing,
// time series, observables, provenance), and the settled-packing cache keyed by
// everything that determines a packing, so that the kicks at one pressure
// settle once and a rerun with the same inputs does not settle again.
#pragma once

#include <optional>
#include <string>

#include "column/observables.hpp"
#include "column/protocol.hpp"

namespace regoseis::column {

inline constexpr const char* kRunLayout = "regoseis-run";
inline constexpr int kRunLayoutVersion = 2;      // 2: the state's ledger keeps per-grain powers
inline constexpr const char* kPackingLayout = "regoseis-packing";
inline constexpr int kPackingLayoutVersion = 2;  // 2: likewise

/// Hex key of the settled packing a scene produces: a hash (FNV-1a 64) of the
/// canonical text of every input that shapes it (packing, material, contact,
/// protocol up to the wait, numerics) and of the code (version and commit).
/// The kick, the record and the probes do not enter it.
/// `history` names how the packing was reached when not settled from scratch
/// (a sweep's pressure path: "path 50000 20000 ..."); it enters the key.
std::string packing_key(const ColumnScene& scene, const std::string& history = "");
/// The canonical text hashed by packing_key (stored in the cache file).
std::string packing_key_text(const ColumnScene& scene, const std::string& history = "");

/// Default cache folder: $REGOSEIS_CACHE_DIR, else $XDG_CACHE_HOME/regoseis/packings,
/// else ~/.cache/regoseis/packings.
std::string default_cache_dir();

class PackingCache {
 public:
  explicit PackingCache(std::string dir) : dir_(std::move(dir)) {}
  std::string path_for(const std::string& key) const;
  /// The cached packing for the scene, if there is one (an unreadable or
  /// mismatching cache file is ignored, never trusted).
  std::optional<SettledColumn> load(const ColumnScene& scene, const std::string& history = "") const;
  /// Stores atomically (creates the folder).
  void store(const ColumnScene& scene, const SettledColumn& settled, const std::string& history = "") const;

 private:
  std::string dir_;
};

struct RunProvenance {
  std::string version, git_commit, date;
  int threads = 0;
  bool packing_from_cache = false;
  std::string packing_key;
};

void write_run_file(const std::string& path, const ColumnScene& scene, const SettledColumn& settled,
                    const WaveRecord& record, const Observables& obs, const RunProvenance& prov, bool overwrite);

}  // namespace regoseis::column
