#pragma once
/// The exit codes of `repose` and of its batch commands, the one place that defines them: main()
/// and the batch engine return them, the batch engine reads its cases', and the tests check them.

#include <csignal>

namespace repose {

/// Success: the run completed; for a batch, every case is done.
constexpr int cExitOk = 0;
/// Bad input (the command line, the scene file), or a scene its setup checks refuse: one line on stderr.
constexpr int cExitBadInput = 2;
/// The run failed; for a batch, some cases failed or its files could not be written.
constexpr int cExitRunFailed = 3;
/// A child process that never became the program asked for (exec failed, or its parent died
/// first), as shells report a command that cannot run.
constexpr int cExitNotStarted = 127;

/// Stopped by a signal: cExitSignalBase + the signal, as shells report it.
constexpr int cExitSignalBase = 128;
constexpr int ExitCodeOfSignal(int signal) { return cExitSignalBase + signal; }
/// Stopped by Ctrl-C (SIGINT): 130.
constexpr int cExitInterrupted = ExitCodeOfSignal(SIGINT);

}  // namespace repose
