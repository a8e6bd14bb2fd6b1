// The settled-packing cache: a packing is keyed by everything that determines
// it (the code, packing, material, contact, protocol up to the wait, numerics),
// so that the kicks at one pressure settle once and a rerun with the same
// inputs does not settle again.
#pragma once

#include <optional>
#include <string>

#include "column/protocol.hpp"

namespace regoseis::column {

inline constexpr const char* kPackingLayout = "regoseis-packing";
inline constexpr int kPackingLayoutVersion = 2;  // 2: the state's ledger keeps per-grain powers

/// Hex key of the settled packing a scene produces: a hash (FNV-1a 64) of the
/// canonical text of every input that shapes it (packing, material, contact,
/// protocol up to the wait, numerics) and of the code that settles it (a
/// digest of dem_core/, column/ and the compiler, made at build time).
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
  /// Whether a cache file for the scene exists (load still checks it).
  bool has(const ColumnScene& scene, const std::string& history = "") const;
  /// The cached packing for the scene, if there is one (an unreadable or
  /// mismatching cache file is ignored, never trusted).
  std::optional<SettledColumn> load(const ColumnScene& scene, const std::string& history = "") const;
  /// Stores atomically (creates the folder).
  void store(const ColumnScene& scene, const SettledColumn& settled, const std::string& history = "") const;

 private:
  std::string dir_;
};

}  // namespace regoseis::column
