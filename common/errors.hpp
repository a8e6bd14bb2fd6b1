// The project's error taxonomy. Library code throws these and never prints or
// exits; only cli/ catches them, prints them and sets the exit status.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace regoseis {

/// Where a value came from in an input file (1-based line and column).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string to_string() const;  // "file:line:column"
};

/// Base of every regoseis error; `what()` is the complete, user-facing message.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: a parameter outside its range, a malformed file, an unknown key.
/// `key` is the dotted parameter path (`material.poisson_ratio`); `expected`
/// and `found` say what was wanted and what was given.
class ConfigError : public Error {
 public:
  ConfigError(std::string key, std::string expected, std::string found,
              std::optional<SourceLocation> where = std::nullopt);
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }
  const std::optional<SourceLocation>& where() const { return where_; }
  /// The same error, now pointing at a place in a file (the parser knows where
  /// a parameter was written; the validator that found it wrong does not).
  ConfigError located(const SourceLocation& where) const;

 private:
  std::string key_, expected_, found_;
  std::optional<SourceLocation> where_;
};

/// A simulation that went numerically wrong: NaN, excessive overlap, energy
/// created, a grain lost. Names the step, the grains involved and what to change.
class SimulationError : public Error {
 public:
  SimulationError(std::string problem, std::int64_t step, std::vector<std::int64_t> grain_ids,
                  std::string advice);
  std::int64_t step() const { return step_; }
  const std::vector<std::int64_t>& grain_ids() const { return grain_ids_; }

 private:
  std::int64_t step_;
  std::vector<std::int64_t> grain_ids_;
};

/// A file that cannot be read or written: names the file and what to do about it.
class IoError : public Error {
 public:
  IoError(std::string path, std::string problem, std::string remedy);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Raised when a run was asked to stop (SIGINT/SIGTERM) and has written a
/// checkpoint; carries the command that resumes it.
class Interrupted : public Error {
 public:
  explicit Interrupted(std::string how_to_resume);
};

/// Formats a double for messages with enough digits to tell values apart.
std::string format_value(double v);

}  // namespace regoseis
