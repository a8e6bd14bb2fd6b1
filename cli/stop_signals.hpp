// SIGINT and SIGTERM as a polite request to stop: the handler only raises a
// flag, which long runs poll after every step (column::RunControl) so that they
// stop between steps, checkpoint and exit with kInterrupted. A second signal
// kills at once (the default action is restored after the first).
#pragma once

namespace regoseis::cli {

void install_stop_signals();
bool stop_requested();

}  // namespace regoseis::cli
