#pragma once
/// simulation.rest_speed: ends a run once its grains are at rest instead of at a fixed duration, so
/// that a run costs what its pile needs. Checked at fixed step numbers (every rest_window / 10), so
/// where a run stops depends on the scene alone, never on how the loop chunks its steps.

#include <cstdint>
#include <optional>

#include "dem/world.h"
#include "run/checkpoint.h"
#include "scene/scene_file.h"

namespace repose {

class RestStop {
 public:
  /// `liftedWall`: the repose test's tube, which must have cleared every grain before the pile
  /// counts as at rest; empty for other scenes (at rest from the start).
  RestStop(const RunSettings& run, double dt, std::optional<int> liftedWall, const dem::World& world);

  /// Steps from the start of the run to the next check.
  std::int64_t NextCheck() const { return mNextCheck; }

  /// The check at step `done` (== NextCheck()); true when the run may end here.
  bool Check(const dem::World& world, std::int64_t done);

  /// sqrt(2 E_kin / M) at the last check (unit: m/s).
  double LastRmsSpeed() const { return mLastRms; }

  /// Its state, for a checkpoint (RunLoopState), and back.
  void Save(RunLoopState& out) const;
  void Restore(const RunLoopState& in);

 private:
  bool TubeClear(const dem::World& world) const;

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
