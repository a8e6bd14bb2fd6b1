// The fuzz harness of the input parsers: one text is fed, as a file's content,
// to the scene, the sweep and the mission scenario parser. The only acceptable
// outcomes are a parsed input or a ConfigError (bad input, file:line:column);
// anything else that comes out is a finding.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace regoseis::fuzz {

/// How many inputs each parser (scene, sweep, scenario) accepted: a campaign
/// whose mutants are all rejected at the first byte explores nothing.
struct Tally {
  long long accepted[3] = {0, 0, 0};
};

/// Parses `text` with each of the three parsers. Returns nothing when every
/// parser accepted it or threw ConfigError; otherwise which parser let what
/// escape ("sweep: std::bad_alloc: ..."). Crashes, sanitizer reports and hangs
/// are not caught here: the driver watches for them.
std::optional<std::string> check_parsers(std::string_view text, Tally* tally = nullptr);

}  // namespace regoseis::fuzz
