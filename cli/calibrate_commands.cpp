#include "cli/commands.hpp"

namespace regoseis::cli {
void add_calibrate_commands(CLI::App&) {}
}  // namespace regoseis::cli
