#include "run/watchdog_guard.h"

#include <chrono>

namespace repose {

WatchdogGuard::WatchdogGuard(const RunContext& run, const dem::SceneDesc& scene)
    : mRun(run), mWatchdog(scene, run.world) {}

void WatchdogGuard::Start(const RunLoopState* resumed) {
  if (!resumed) return;
  mWatchdog.Resume(mRun.Done(), resumed->watchdogChecks);
  mRun.report.watchdogSeconds = resumed->watchdogSeconds;
}

std::int64_t WatchdogGuard::NextStep(std::int64_t /*done*/) const { return mWatchdog.NextCheck(); }

bool WatchdogGuard::Act(std::int64_t done, bool stateWritten) {
  if (done != mWatchdog.NextCheck() && !stateWritten) return false;
  return Stops(done);
}

void WatchdogGuard::Save(RunLoopState& out) {
  out.watchdogChecks = mWatchdog.Checks();
  out.watchdogSeconds = mRun.report.watchdogSeconds;
}

void WatchdogGuard::Finish() {
  // A run that reached its end is checked there too, whatever the step count.
  const std::int64_t done = mRun.Done();
  if (mRun.report.end == ERunEnd::Completed && done != mWatchdog.NextCheck() - cWatchdogEvery) Stops(done);
  mRun.report.watchdogChecks = mWatchdog.Checks();
}

bool WatchdogGuard::Stops(std::int64_t done) {
  const auto start = std::chrono::steady_clock::now();
  const std::optional<WatchdogFailure> failure = mWatchdog.Check(mRun.world, done);
  mRun.report.watchdogSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (failure) mRun.Fail(failure->quantity, failure->text);
  return failure.has_value();
}

}  // namespace repose
