#pragma once
/// The progress line on stderr during a run: simulated time, steps/s, time left. Shown only when
/// stderr is a terminal (a log file should not fill with carriage returns).

#include <chrono>
#include <cstdint>

namespace repose {

class ProgressLine {
 public:
  /// Shows nothing unless `wanted` and stderr is a terminal.
  explicit ProgressLine(bool wanted);

  /// Rewrites the line, at most cUpdatesPerSecond times a second (cheap to call every chunk).
  /// `simulated` and `duration` (unit: s), `wallSeconds` the stepping time so far (unit: s).
  void Update(double simulated, double duration, std::int64_t steps, std::int64_t plannedSteps, double wallSeconds);

  /// Clears the line so the summary starts on a clean one.
  void Finish();

  static constexpr double cUpdatesPerSecond = 4.0;

 private:
  bool mEnabled;
  bool mShown = false;
  std::chrono::steady_clock::time_point mLast;
};

}  // namespace repose
