#pragma once
/// output.trace_interval as an observer of the run loop. When: at the start, at the first step at
/// or after each multiple of the interval, and at the end. What: every body's row in
/// DIR/trace.csv (report/trace_writer.h). Saved in a checkpoint: trace.csv's length and the step of
/// its last rows, so that a resumed run cuts the file back to the checkpoint and appends from there.

#include <cstdint>
#include <optional>

#include "report/trace_writer.h"
#include "run/run_observer.h"
#include "run/step_schedule.h"

namespace repose {

class TraceRows final : public RunObserver {
 public:
  /// `interval`: output.trace_interval (unit: s).
  TraceRows(const RunContext& run, double interval);

  void Start(const RunLoopState* resumed) override;
  std::int64_t NextStep(std::int64_t done) const override;
  bool WritesStateAt(std::int64_t done) const override;
  bool Act(std::int64_t done, bool stateWritten) override;
  void Save(RunLoopState& out) override;
  void Finish() override;

 private:
  void Write();

  const RunContext& mRun;
  IntervalSchedule mSchedule;
  std::optional<TraceWriter> mTrace;
  std::int64_t mLastTraced = -1;  ///< the world's step count at the last rows
};

}  // namespace repose
