#include "run/rest_stop.h"

#include <cmath>

#include "dem/world.h"
#include "run/step_schedule.h"

namespace repose {

RestStop::RestStop(const RunContext& run, std::optional<int> liftedWall)
    : mRun(run),
      mSpeed(*run.file.run.restSpeed),
      mEvery(StepsForDuration(run.file.run.restWindow / 10.0, run.report.dt)),
      mWindowSteps(StepsForDuration(run.file.run.restWindow, run.report.dt)),
      mLiftedWall(liftedWall) {
  for (std::int64_t g = 0; g < run.world.BodyCount(); ++g) mTotalMass += run.world.Body(g).mass;
  mNextCheck = mEvery;
}

void RestStop::Start(const RunLoopState* resumed) {
  if (!resumed) return;
  mNextCheck = resumed->restNextCheck;
  mQuietSince = resumed->restQuietSince >= 0 ? std::optional<std::int64_t>(resumed->restQuietSince) : std::nullopt;
  mLastRms = resumed->restLastRms;
}

std::int64_t RestStop::NextStep(std::int64_t /*done*/) const { return mNextCheck; }

bool RestStop::TubeClear() const {
  if (!mLiftedWall) return true;
  // The tube stands on the floor y = 0, so its lower rim is at its offset; the grains are clear of
  // it once every sphere's top is below the rim.
  const dem::World& world = mRun.world;
  const double rim = world.WallOffset(*mLiftedWall).y;
  for (std::int64_t k = 0; k < world.SphereCount(); ++k) {
    const dem::SphereState s = world.Sphere(k);
    if (s.position.y + s.radius >= rim) return false;
  }
  return true;
}

bool RestStop::Act(std::int64_t done, bool /*stateWritten*/) {
  if (done != mNextCheck) return false;
  mNextCheck = done + mEvery;
  mLastRms = mTotalMass > 0.0 ? std::sqrt(2.0 * mRun.world.KineticEnergy() / mTotalMass) : 0.0;
  // A NaN speed is never at rest (the comparison is false).
  if (!(mLastRms < mSpeed) || !TubeClear()) {
    mQuietSince.reset();
    return false;
  }
  if (!mQuietSince) mQuietSince = done;
  if (done - *mQuietSince < mWindowSteps) return false;
  mRun.report.stoppedAtRest = true;
  return true;
}

void RestStop::Save(RunLoopState& out) {
  out.restNextCheck = mNextCheck;
  out.restQuietSince = mQuietSince ? *mQuietSince : -1;
  out.restLastRms = mLastRms;
}

void RestStop::Finish() { mRun.report.restRmsSpeed = mLastRms; }

}  // namespace repose
