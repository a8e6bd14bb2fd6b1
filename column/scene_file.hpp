// Scene files (scenarios/column/*.toml): TOML in, a validated ColumnScene out.
// Every error names file:line:column, the key, what was expected and what was
// found; unknown keys get a "did you mean" suggestion.
#pragma once

#include <string>

#include "column/scene.hpp"
#include "io/toml_reader.hpp"

namespace regoseis::column {

ColumnScene read_scene(const std::string& path);
ColumnScene parse_scene(const io::TomlDocument& doc);

}  // namespace regoseis::column
