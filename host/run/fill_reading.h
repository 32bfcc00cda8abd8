#pragma once
/// The repose test's fill reading as an observer of the run loop. When: at the first step at or
/// after settle_time, the moment the tube starts to lift. What: the fill in the tube
/// (report.fill). Saved in a checkpoint: the reading, once made, so that a run resumed past
/// settle_time keeps it.

#include <cstdint>
#include <optional>

#include "run/run_observer.h"

namespace repose {

class FillReading final : public RunObserver {
 public:
  /// `run.file` must have a [repose] section.
  explicit FillReading(const RunContext& run);

  void Start(const RunLoopState* resumed) override;
  std::int64_t NextStep(std::int64_t done) const override;
  bool Act(std::int64_t done, bool stateWritten) override;
  void Save(RunLoopState& out) override;

 private:
  void ReadIfDue(std::int64_t done);

  const RunContext& mRun;
  std::optional<std::int64_t> mStep;  ///< empty once read
};

}  // namespace repose
