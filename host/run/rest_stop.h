#pragma once
/// simulation.rest_speed as an observer of the run loop: ends a run once its grains are at rest
/// instead of at a fixed duration, so that a run costs what its pile needs. When: at fixed step
/// numbers (every rest_window / 10), so where a run stops depends on the scene alone, never on how
/// the loop chunks its steps. What: reads the grains' RMS speed and ends the run when it has stayed
/// below rest_speed for rest_window. Saved in a checkpoint: its next check, the start of the quiet
/// spell under way and the last RMS speed.

#include <cstdint>
#include <optional>

#include "run/run_observer.h"

namespace repose {

class RestStop final : public RunObserver {
 public:
  /// `liftedWall`: the repose test's tube, which must have cleared every grain before the pile
  /// counts as at rest; empty for other scenes (at rest from the start).
  RestStop(const RunContext& run, std::optional<int> liftedWall);

  void Start(const RunLoopState* resumed) override;
  std::int64_t NextStep(std::int64_t done) const override;
  /// The check at its step; true when the run may end here (report.stoppedAtRest).
  bool Act(std::int64_t done, bool stateWritten) override;
  void Save(RunLoopState& out) override;
  /// report.restRmsSpeed: sqrt(2 E_kin / M) at the last check (unit: m/s).
  void Finish() override;

 private:
  bool TubeClear() const;

  const RunContext& mRun;
  double mSpeed;
  std::int64_t mEvery;        ///< steps between checks
  std::int64_t mWindowSteps;  ///< steps the grains must stay below mSpeed
  std::optional<int> mLiftedWall;
  double mTotalMass = 0.0;
  std::int64_t mNextCheck = 0;
  std::optional<std::int64_t> mQuietSince;  ///< step of the first check of the current quiet run
  double mLastRms = 0.0;
};

}  // namespace repose
