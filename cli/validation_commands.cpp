#include "cli/commands.hpp"

namespace regoseis::cli {
void add_validation_commands(CLI::App&) {}
}  // namespace regoseis::cli
