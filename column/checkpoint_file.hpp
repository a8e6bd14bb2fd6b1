// Checkpoint files: a protocol cursor and the simulation's whole state in one
// HDF5 file (layout `regoseis-checkpoint`), written atomically, tied to the
// scene and the build that wrote them so that a resume is exact or refused.
#pragma once

#include <string>

#include "column/cursor.hpp"
#include "column/scene.hpp"

namespace regoseis::column {

inline constexpr const char* kCheckpointLayout = "regoseis-checkpoint";
inline constexpr int kCheckpointLayoutVersion = 2;  // 2: the ledger keeps per-grain powers

/// Writes (temporary file, fsync, rename; replaces an older checkpoint).
void write_checkpoint(const std::string& path, const ColumnScene& scene, const Checkpoint& ck);
/// Reads one back; IoError when it is damaged, of another layout version, or
/// was written for another scene or by another build (the resume would not be
/// exact), naming the file and what to do.
Checkpoint read_checkpoint(const std::string& path, const ColumnScene& scene);

}  // namespace regoseis::column
