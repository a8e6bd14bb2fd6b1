#include "cli/commands.hpp"

namespace regoseis::cli {
void add_mission_commands(CLI::App&) {}
}  // namespace regoseis::cli
