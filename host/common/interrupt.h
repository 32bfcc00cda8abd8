#pragma once
/// Ctrl-C during a run: the first SIGINT asks the run loop to stop at the next chunk and write what
/// it has; a second one kills the program as usual.

namespace repose {

/// Installs the SIGINT handler for its lifetime and restores the previous one after.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// Whether SIGINT arrived since the guard was made.
  bool Requested() const;
};

/// The exit code of a run stopped by SIGINT (128 + SIGINT, as shells report it).
constexpr int cInterruptedExitCode = 130;

}  // namespace repose
