// How subcommands plug into the one executable: each module's commands are
// registered by one add_*_commands function; callbacks throw regoseis errors,
// which main() alone turns into messages and exit statuses.
#pragma once

#include <CLI/CLI.hpp>

namespace regoseis::cli {

/// Exit statuses, documented in README ("Exit status").
enum ExitStatus : int {
  kOk = 0,
  kSimulationFailed = 1,  // SimulationError: the run went numerically wrong
  kBadInput = 2,          // ConfigError or a command-line error
  kFileProblem = 3,       // IoError
  kInterrupted = 75,      // stopped by a signal after writing a checkpoint
};

void add_validation_commands(CLI::App& app);  // collide, chain, bench (cli/validation_commands.cpp)
void add_column_commands(CLI::App& app);      // simulate (cli/column_commands.cpp)
void add_calibrate_commands(CLI::App& app);   // calibrate (cli/calibrate_commands.cpp)
void add_mission_commands(CLI::App& app);     // mission, table (cli/mission_commands.cpp)
void add_study_commands(CLI::App& app);       // study accuracy (cli/study_commands.cpp)

}  // namespace regoseis::cli
