// What a column run leaves on disk: one HDF5 run file (layout regoseis-run:
// scene, settled packing, time series, observables, provenance;
// docs/file_formats.md).
#pragma once

#include <string>

#include "column/observables.hpp"
#include "column/protocol.hpp"

namespace regoseis::column {

inline constexpr const char* kRunLayout = "regoseis-run";
inline constexpr int kRunLayoutVersion = 2;      // 2: the state's ledger keeps per-grain powers

struct RunProvenance {
  std::string version, git_commit, date;
  int threads = 0;
  bool packing_from_cache = false;
  std::string packing_key;
};

void write_run_file(const std::string& path, const ColumnScene& scene, const SettledColumn& settled,
                    const WaveRecord& record, const Observables& obs, const RunProvenance& prov, bool overwrite);

}  // namespace regoseis::column
