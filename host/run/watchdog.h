#pragma once
/// The run's watchdog (docs/stability.md): every cWatchdogEvery steps, at every step that writes an
/// output, and at the end, it reads the world (never writes it, so the bits of a run do not change)
/// and stops a run whose physics has gone wrong: a contact deeper than cMaxOverlapRatio of its
/// radius, a body faster than a ceiling derived from the scene, a non-finite value, or a total
/// energy that rose above what the start state and the moving walls' work (World::WallWork) put in. Checks fall on
/// fixed step numbers, so where a run stops depends on the scene alone. It allocates nothing.

#include <cstdint>
#include <optional>
#include <string>

#include "dem/scene_desc.h"
#include "dem/world.h"
#include "run/setup_checks.h"

namespace repose {

/// Steps between two regular checks (why: watchdog.cpp).
inline constexpr std::int64_t cWatchdogEvery = 200;
/// The speed ceiling, as a multiple of the fastest impact the scene can reach (SceneSpeeds::impact).
inline constexpr double cSpeedCeilingFactor = 4.0;
/// Least speed ceiling, for scenes that start at rest without gravity (unit: m/s).
inline constexpr double cMinSpeedCeiling = 1.0;
/// Energy rise allowed beyond the walls' work, as a fraction of the scene's energy budget and that work.
inline constexpr double cEnergyMargin = 0.5;

/// What stopped a run, for result.json and the summary.
struct WatchdogFailure {
  std::string quantity;  ///< "overlap", "speed", "non_finite" or "energy"
  std::string text;      ///< one line naming the quantity, the body or contact, the step and the time
};

class Watchdog {
 public:
  /// Reads the start state of `world` (built from `scene`) for the energy budget.
  Watchdog(const dem::SceneDesc& scene, const dem::World& world);

  /// Steps from the start of the run to the next regular check.
  std::int64_t NextCheck() const { return mNextCheck; }

  /// Checks the state `done` steps into the run; the first guard that trips, if any.
  std::optional<WatchdogFailure> Check(const dem::World& world, std::int64_t done);

  /// The energy guard alone, which Check applies last (the guards' fuzz target applies it at every
  /// step to see whether the cadence misses a rise).
  std::optional<WatchdogFailure> CheckEnergy(const dem::World& world, std::int64_t done) const;

  /// Whether every body's position, velocity and angular velocity is finite (before writing a state).
  static bool StateFinite(const dem::World& world);

  /// Continues a run resumed `done` steps in, after `checks` checks (the budget stays the one of
  /// the run's start, which the watchdog was made from).
  void Resume(std::int64_t done, std::int64_t checks) {
    mNextCheck = (done / cWatchdogEvery + 1) * cWatchdogEvery;
    mChecks = checks;
  }

  double SpeedCeiling() const { return mSpeedCeiling; }  ///< (unit: m/s)
  std::int64_t Checks() const { return mChecks; }

 private:
  double PotentialEnergy(const dem::World& world) const;

  const dem::SceneDesc& mScene;
  SceneSpeeds mSpeeds;
  double mSpeedCeiling = 0.0;
  double mGravity = 0.0;      ///< |g| (unit: m/s^2)
  double mTotalMass = 0.0;    ///< (unit: kg)
  double mStartEnergy = 0.0;  ///< kinetic + gravity potential at the start (unit: J)
  double mStartElastic = 0.0; ///< in the contacts' springs at the start (unit: J)
  double mBudget = 0.0;       ///< start kinetic and elastic energy + M |g| height (unit: J)
  double mRounding = 0.0;     ///< rounding allowance of the potential sum (unit: J)
  std::int64_t mNextCheck = cWatchdogEvery;
  std::int64_t mChecks = 0;
};

}  // namespace repose
