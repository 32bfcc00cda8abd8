#pragma once
/// How a batch's cases get run: the interface every launcher implements (today's local one runs
/// child processes on this machine; a cluster launcher submits them to a scheduler). A launcher
/// only runs cases and says how each ended; resuming, collecting and reporting are the batch
/// runner's, the same for every launcher.

#include <cstddef>
#include <string>
#include <vector>

#include "batch/batch_case.h"
#include "batch/child_process.h"

namespace repose {

/// What a launcher tells the batch as cases end.
class LaunchEvents {
 public:
  virtual ~LaunchEvents() = default;
  /// plan[index] ended after `seconds` of wall time; `stopping`: a stop signal had arrived.
  virtual void OnCaseEnded(std::size_t index, const ChildExit& exit, double seconds, bool stopping) = 0;
  /// plan[index] could not be started at all.
  virtual void OnCaseNotStarted(std::size_t index, const std::string& why) = 0;
};

class Launcher {
 public:
  virtual ~Launcher() = default;
  /// Cases that run at once.
  virtual std::size_t Slots() const = 0;
  /// Runs plan[i] for every i of `queue`, in that order, and reports each end to `events` as it
  /// happens. On SIGINT, SIGTERM or SIGHUP it starts nothing new, passes the signal on to the
  /// running cases and waits for them. Returns the first stop signal received, or 0.
  virtual int Run(const std::vector<BatchCase>& plan, const std::vector<std::size_t>& queue, LaunchEvents& events) = 0;
};

}  // namespace repose
