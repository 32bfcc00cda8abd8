#include "run/rest_stop.h"

#include <algorithm>
#include <cmath>

#include "run/run_scene.h"

namespace repose {

RestStop::RestStop(const RunSettings& run, double dt, std::optional<int> liftedWall, const dem::World& world)
    : mSpeed(*run.restSpeed),
      mEvery(StepsForDuration(run.restWindow / 10.0, dt)),
      mWindowSteps(StepsForDuration(run.restWindow, dt)),
      mLiftedWall(liftedWall) {
  for (std::int64_t g = 0; g < world.BodyCount(); ++g) mTotalMass += world.Body(g).mass;
  mNextCheck = mEvery;
}

bool RestStop::TubeClear(const dem::World& world) const {
  if (!mLiftedWall) return true;
  // The tube stands on the floor y = 0, so its lower rim is at its offset; the grains are clear of
  // it once every sphere's top is below the rim.
  const double rim = world.WallOffset(*mLiftedWall).y;
  for (std::int64_t k = 0; k < world.SphereCount(); ++k) {
    const dem::SphereState s = world.Sphere(k);
    if (s.position.y + s.radius >= rim) return false;
  }
  return true;
}

bool RestStop::Check(const dem::World& world, std::int64_t done) {
  mNextCheck = done + mEvery;
  mLastRms = mTotalMass > 0.0 ? std::sqrt(2.0 * world.KineticEnergy() / mTotalMass) : 0.0;
  // A NaN speed is never at rest (the comparison is false).
  if (!(mLastRms < mSpeed) || !TubeClear(world)) {
    mQuietSince.reset();
    return false;
  }
  if (!mQuietSince) mQuietSince = done;
  return done - *mQuietSince >= mWindowSteps;
}

void RestStop::Save(RunLoopState& out) const {
  out.restNextCheck = mNextCheck;
  out.restQuietSince = mQuietSince ? *mQuietSince : -1;
  out.restLastRms = mLastRms;
}

void RestStop::Restore(const RunLoopState& in) {
  mNextCheck = in.restNextCheck;
  mQuietSince = in.restQuietSince >= 0 ? std::optional<std::int64_t>(in.restQuietSince) : std::nullopt;
  mLastRms = in.restLastRms;
}

}  // namespace repose
