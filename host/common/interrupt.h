#pragma once
/// Ctrl-C (or SIGTERM) during a run: the first one asks the run loop to stop at the next chunk and
/// write what it has, a checkpoint included; a second one kills the program as usual.

namespace repose {

/// Installs the SIGINT and SIGTERM handler for its lifetime and restores the previous ones after.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// Whether SIGINT or SIGTERM arrived since the guard was made.
  bool Requested() const;
  /// The signal that arrived (SIGINT or SIGTERM), or 0.
  int Signal() const;
};

}  // namespace repose
