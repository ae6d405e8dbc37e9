#pragma once
// SIGTERM and SIGUSR1 (batch systems send them before a time limit) only set a flag; the run
// loop polls it collectively, writes a checkpoint and exits with kExitSignalled.
namespace tfsph {
void install_stop_signal_handlers();
// The signal number received, or 0.
int stop_signal_received();
}  // namespace tfsph
