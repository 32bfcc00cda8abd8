#pragma once
/// The watchdog (watchdog.h) as an observer of the run loop. When: every cWatchdogEvery steps, at
/// every step at which another observer writes the state, and at the end of a completed run. What:
/// stops a run whose physics has gone wrong, as failed, before any file gets its state. Saved in a
/// checkpoint: its count of checks and their wall time; the energy budget is not saved, since it
/// comes from the start state, which the guard is made from before a checkpoint is read.

#include <cstdint>

#include "run/run_observer.h"
#include "run/watchdog.h"

namespace repose {

class WatchdogGuard final : public RunObserver {
 public:
  /// `scene`: the world's scene; the world must still be in its start state.
  WatchdogGuard(const RunContext& run, const dem::SceneDesc& scene);

  void Start(const RunLoopState* resumed) override;
  std::int64_t NextStep(std::int64_t done) const override;
  bool Act(std::int64_t done, bool stateWritten) override;
  void Save(RunLoopState& out) override;
  void Finish() override;

 private:
  /// Checks the state `done` steps in, timing the check; true when it failed the run.
  bool Stops(std::int64_t done);

  const RunContext& mRun;
  Watchdog mWatchdog;
};

}  // namespace repose
