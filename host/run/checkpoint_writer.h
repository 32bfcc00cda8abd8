#pragma once
/// Checkpoints (checkpoint.h) as an observer of the run loop. When: at the first step at or after
/// each multiple of output.checkpoint_interval, once output.checkpoint_wall_interval of wall time
/// has passed since the last one (never at the run's last step), and when SIGINT or SIGTERM stops
/// the run. What: DIR/checkpoint.bin with the world's state and the run loop's (every observer's
/// Save); at the end it keeps the file only for a stopped run, the one kind that can be continued.
/// Its own schedule is not saved: a resumed run finds its next checkpoint from the step.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>

#include "run/checkpoint.h"
#include "run/run_observer.h"
#include "run/step_schedule.h"

namespace repose {

class CheckpointWriter final : public RunObserver {
 public:
  /// `checkpoint`: the run's, which a resumed run has read; `loopState`: the run loop's state at the
  /// moment of a checkpoint.
  CheckpointWriter(const RunContext& run, Checkpoint& checkpoint, std::function<RunLoopState()> loopState);

  void Start(const RunLoopState* resumed) override;
  std::int64_t NextStep(std::int64_t done) const override;
  bool Act(std::int64_t done, bool stateWritten) override;
  void Interrupted() override;
  void Finish() override;

 private:
  void Write();

  const RunContext& mRun;
  std::function<RunLoopState()> mLoopState;
  Checkpoint& mCheckpoint;
  std::optional<IntervalSchedule> mSchedule;
  std::chrono::steady_clock::time_point mLastWrite;
};

}  // namespace repose
