// Scene files (scenarios/column/*.toml): TOML in, a validated ColumnScene out.
// Every error names file:line:column, the key, what was expected and what was
// found; unknown keys get a "did you mean" suggestion.
#pragma once

#include <string>
#include <vector>

#include "column/scene.hpp"
#include "io/toml_reader.hpp"

namespace regoseis::column {

ColumnScene read_scene(const std::string& path);
ColumnScene parse_scene(const io::TomlDocument& doc);

/// The protocol's lengths that a file running many scenes (a sweep, a study)
/// may set for all of them, from its [protocol] table: wait_s, record_s,
/// relax_max_s, relax_max_rearrangement_times, settle_time_s. Rejects any other
/// key of the table.
void read_protocol_lengths(io::TomlTable& table, std::vector<ColumnScene>& scenes);

}  // namespace regoseis::column
