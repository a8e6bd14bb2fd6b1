// Mission results written for people (text, markdown) and machines (CSV, JSON).
// Every format carries its provenance: regoseis version and commit, the scenario
// file, the calibration's source, provenance, law and validity.
#pragma once

#include <string>
#include <vector>

#include "common/json.hpp"
#include "mission/mission.hpp"

namespace regoseis::mission {

enum class Format { Text, Csv, Json, Markdown };

/// "text", "csv", "json", "markdown"; ConfigError on key "--format" otherwise.
Format parse_format(const std::string& name);

/// The whole report: table, thresholds, far side, verdict, calibration.
std::string render(const MissionResult& r, Format f);
json::Value to_json(const MissionResult& r);

/// One entry of `regoseis mission --all`: a scenario's summary, or its error.
struct SummaryEntry {
  std::string file;
  bool ok = true;
  std::string line;   // MissionResult::summary, or the error message
  std::string verdict;
};
std::string render_summary(const std::vector<SummaryEntry>& entries, Format f);

/// The CSV columns of a table, in order (docs/mission.md, "Output").
const std::vector<std::string>& csv_columns();

}  // namespace regoseis::mission
