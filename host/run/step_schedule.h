#pragma once
/// Simulated times as step numbers: the run loop and its observers count steps from the start of
/// the run, so where anything happens depends on the scene alone, never on how the loop chunks its
/// steps.

#include <cstdint>

namespace repose {

/// Steps needed to reach `duration` with step `dt`: the smallest n with n dt >= duration, forgiving
/// rounding (2.5 s at dt = 2.5e-5 s is 100000 steps, not 100001).
std::int64_t StepsForDuration(double duration, double dt);

/// The step of simulated time `t`: 0 for t = 0, else StepsForDuration(t, dt).
std::int64_t StepAtTime(double t, double dt);

/// When trace rows (or checkpoints) are due: the first step at or after each multiple of the
/// interval, so that their spacing averages to the interval even when dt does not divide it (and
/// an interval below dt gives every step).
class IntervalSchedule {
 public:
  IntervalSchedule(double interval, double dt) : mInterval(interval), mDt(dt) { Advance(0); }
  /// Steps from the start of the run to the next one.
  std::int64_t Next() const { return mNext; }
  /// Moves the schedule past `done` steps.
  void Advance(std::int64_t done) {
    while (mNext <= done) mNext = StepsForDuration(static_cast<double>(++mIndex) * mInterval, mDt);
  }

 private:
  double mInterval;
  double mDt;
  std::int64_t mIndex = 0;
  std::int64_t mNext = 0;
};

}  // namespace repose
