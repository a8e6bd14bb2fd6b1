#include "cli/commands.hpp"

namespace regoseis::cli {
void add_column_commands(CLI::App&) {}
}  // namespace regoseis::cli
