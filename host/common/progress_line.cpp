#include "common/progress_line.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace repose {

namespace {

/// "1h02m", "3m05s", "12s": short enough to keep the line under one terminal width.
std::string Duration(double seconds) {
  const long total = seconds > 0.0 ? static_cast<long>(seconds + 0.5) : 0;
  char text[32];
  if (total >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", total / 3600, (total / 60) % 60);
  } else if (total >= 60) {
    std::snprintf(text, sizeof text, "%ldm%02lds", total / 60, total % 60);
  } else {
    std::snprintf(text, sizeof text, "%lds", total);
  }
  return text;
}

}  // namespace

ProgressLine::ProgressLine(bool wanted) : mEnabled(wanted && isatty(STDERR_FILENO) == 1) {}

void ProgressLine::Update(double simulated, double duration, std::int64_t steps, std::int64_t plannedSteps,
                          double wallSeconds) {
  if (!mEnabled) return;
  const auto now = std::chrono::steady_clock::now();
  if (mShown && now - mLast < std::chrono::duration<double>(1.0 / cUpdatesPerSecond)) return;
  mLast = now;
  mShown = true;
  const double rate = wallSeconds > 0.0 ? static_cast<double>(steps) / wallSeconds : 0.0;
  const std::string left = rate > 0.0 ? Duration(static_cast<double>(plannedSteps - steps) / rate) : "?";
  // Trailing spaces wipe what a longer previous line left behind.
  std::fprintf(stderr, "\r  t = %.4g / %.4g s   %.3g steps/s   %s left    ", simulated, duration, rate, left.c_str());
  std::fflush(stderr);
}

void ProgressLine::Finish() {
  if (!mEnabled || !mShown) return;
  std::fprintf(stderr, "\r%72s\r", "");
  std::fflush(stderr);
  mShown = false;
}

}  // namespace repose
