// The watchdog's guards and why their thresholds are where they are (docs/stability.md).
//
// Cost: a check reads every body once (World::Body), the neighbour pairs and wall candidates once
// (World::DeepestOverlap) and the kinetic energy: about 0.8 ms for the paper's 20,500 grains on
// one core, or the time of half a step of the settling pile and of two steps while nothing yet
// touches. Every 200 steps that is 0.25% of the settling run and 1% of its contact-free start
// (result.json's watchdog_s); a blow-up, which grows within tens of steps, is caught 4 ms of
// simulated time later at most, and before any output is written.
//
// - Overlap, 0.5 R: Hertz's law assumes delta << R. A grain of the fidelity ladder's softest
//   modulus (G = 1e6 Pa) hitting the floor at the fastest speed the paper's tube allows reaches
//   about 0.3 R; at 0.5 R the contact circle's radius sqrt(R delta) is 0.7 R, and beyond R a
//   centre has crossed the surface it touches (through a tube's shell the normal flips: tunnelling).
// - Speed, 4 x the fastest impact: a body gains at most twice a heavier one's speed in an elastic
//   hit and twice a wall's speed off a moving wall; 4 x allows a chain of two such hits beyond the
//   bound, while unstable runs (docs/stability.md) go 100 to 400 times too fast.
// - Energy, +50% of the budget: kinetic + gravity potential never rises in this model except by
//   the work of the moving walls, which the kernel sums as it steps (World::WallWork: F . v_wall
//   over their contacts, so a bed squeezed by a closing wall is paid for what the wall put in),
//   and by the spring energy of the contacts the scene starts with (World::ElasticEnergy), which
//   the first steps release. A step that makes energy makes it exponentially, so a wide margin
//   delays a catch by a few checks at most.

#include "run/watchdog.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/text_format.h"

namespace repose {

namespace {

double Length(const dem::Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
bool Finite(const dem::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string Where(const dem::World& world, std::int64_t done) {
  return " at step " + std::to_string(done) + ", t = " + FormatG(world.Time(), 6) + " s";
}

std::string ContactName(const dem::DeepestContact& c) {
  const std::string other = c.bodyB >= 0 ? "body " + std::to_string(c.bodyB) : "wall " + std::to_string(-1 - c.bodyB);
  return "body " + std::to_string(c.bodyA) + " and " + other;
}

}  // namespace

Watchdog::Watchdog(const dem::SceneDesc& scene, const dem::World& world)
    : mScene(scene), mSpeeds(EstimateSpeeds(scene)), mGravity(Length(scene.gravity)) {
  mSpeedCeiling = std::max(cSpeedCeilingFactor * mSpeeds.impact, cMinSpeedCeiling);
  double moment = 0.0;
  for (std::int64_t b = 0; b < world.BodyCount(); ++b) {
    const dem::BodyState s = world.Body(b);
    mTotalMass += s.mass;
    moment += s.mass * Length(s.position);
  }
  const double kinetic = world.KineticEnergy();
  mStartEnergy = kinetic + PotentialEnergy(world);
  // Contacts the scene starts with (allowed overlaps) hold spring energy that the first steps turn
  // into motion: not made by the step, so the bound lets it out.
  mStartElastic = world.ElasticEnergy();
  mBudget = kinetic + mStartElastic + mTotalMass * mGravity * mSpeeds.height;
  // The potential is a sum of m g.x over the bodies: its rounding grows with their distance from
  // the origin, whatever the motion.
  mRounding = 1.0e-9 * mGravity * moment;
}

double Watchdog::PotentialEnergy(const dem::World& world) const {
  double energy = 0.0;
  for (std::int64_t b = 0; b < world.BodyCount(); ++b) {
    const dem::BodyState s = world.Body(b);
    energy -= s.mass * (mScene.gravity.x * s.position.x + mScene.gravity.y * s.position.y + mScene.gravity.z * s.position.z);
  }
  return energy;
}

bool Watchdog::StateFinite(const dem::World& world) {
  for (std::int64_t b = 0; b < world.BodyCount(); ++b) {
    const dem::BodyState s = world.Body(b);
    if (!Finite(s.position) || !Finite(s.velocity) || !Finite(s.angularVelocity)) return false;
  }
  return true;
}

std::optional<WatchdogFailure> Watchdog::Check(const dem::World& world, std::int64_t done) {
  mNextCheck = (done / cWatchdogEvery + 1) * cWatchdogEvery;
  ++mChecks;
  // Non-finite values and the fastest body, in one pass over the bodies.
  double fastest = 0.0;
  std::int64_t fastestBody = -1;
  for (std::int64_t b = 0; b < world.BodyCount(); ++b) {
    const dem::BodyState s = world.Body(b);
    if (!Finite(s.position) || !Finite(s.velocity) || !Finite(s.angularVelocity)) {
      return WatchdogFailure{"non_finite", "watchdog: body " + std::to_string(b) +
                                               " has a non-finite position, velocity or angular velocity" + Where(world, done)};
    }
    const double speed = Length(s.velocity) + Length(s.angularVelocity) * s.radius;
    if (speed > fastest) {
      fastest = speed;
      fastestBody = b;
    }
  }
  const dem::DeepestContact deepest = world.DeepestOverlap();
  if (deepest.bodyA >= 0 && deepest.overlap > cMaxOverlapRatio * deepest.radius) {
    return WatchdogFailure{
        "overlap", "watchdog: overlap of " + ContactName(deepest) + " is " + FormatG(deepest.overlap, 4) + " m = " +
                       FormatG(deepest.overlap / deepest.radius, 3) + " x the smaller radius, above " +
                       FormatG(cMaxOverlapRatio, 3) + " x (Hertz no longer holds: the contact is too soft or the step too long for the load)" +
                       Where(world, done)};
  }
  if (fastest > mSpeedCeiling) {
    return WatchdogFailure{"speed", "watchdog: speed of body " + std::to_string(fastestBody) + " is " + FormatG(fastest, 4) +
                                        " m/s, above the ceiling " + FormatG(mSpeedCeiling, 4) + " m/s (" +
                                        FormatG(cSpeedCeilingFactor, 3) + " x the fastest impact the scene can reach, " +
                                        FormatG(mSpeeds.impact, 3) + " m/s)" + Where(world, done)};
  }
  return CheckEnergy(world, done);
}

std::optional<WatchdogFailure> Watchdog::CheckEnergy(const dem::World& world, std::int64_t done) const {
  const double energy = world.KineticEnergy() + PotentialEnergy(world);
  // The walls' work as the kernel sums it, signed (a wall that gives way takes energy out); the margin
  // grows with its size, as the integration error of what it moved does.
  const double walls = world.WallWork();
  const double allowed = mStartElastic + walls + cEnergyMargin * (mBudget + std::abs(walls)) + mRounding;
  if (!(energy - mStartEnergy <= allowed)) {
    return WatchdogFailure{"energy", "watchdog: total energy (kinetic + gravity) rose by " + FormatG(energy - mStartEnergy, 4) +
                                         " J since the start, above the " + FormatG(allowed, 4) +
                                         " J the start state and the moving walls put in (" + FormatG(walls, 4) +
                                         " J of wall work, " + FormatG(mStartElastic, 4) +
                                         " J in the contacts at the start and a margin of " + FormatG(cEnergyMargin, 3) +
                                         " x the budget)" + Where(world, done)};
  }
  return std::nullopt;
}

}  // namespace repose
