// calibration_coverage [TRIALS] [SEED]: runs TRIALS (default 1000) whole calibrations of every
// synthetic case (coverage_cases.h) and prints, as a markdown table, how often the nominal 95% and
// 68% intervals held the true value, what the runs cost and how wide the intervals were.
// docs/results/calibration/coverage.md is its output.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "calibrate/coverage_cases.h"
#include "stats/proportion.h"

namespace {

/// The 95% Wilson interval of a proportion, as "lo-hi" in percent; "-" with no answers.
std::string Wilson(int hits, int n) { return n == 0 ? std::string("-") : repose::WilsonPercentText95(hits, n); }

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::atoi(argv[1]) : 1000;
  const unsigned long long seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  std::printf("| case | answered | 95%% covered | (95%% CI) | 68%% covered | (95%% CI) | tolerance reached | own mean in its 95%% prediction | runs | full runs | 95%% half-width [deg] |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  int all = 0, all95 = 0, all68 = 0;
  for (const repose::SyntheticResponse& c : repose::coverage::Cases()) {
    const repose::CoverageTally t = repose::RunCoverage(c, trials, seed);
    const int n = t.answered;
    all += n, all95 += t.covered95, all68 += t.covered68;
    std::printf("| %s | %d/%d | %.1f%% | %s | %.1f%% | %s | %.0f%% | %.1f%% | %.1f | %.1f | %.3f |\n", c.name.c_str(), n, t.trials,
                n ? 100.0 * t.covered95 / n : 0.0, Wilson(t.covered95, n).c_str(), n ? 100.0 * t.covered68 / n : 0.0,
                Wilson(t.covered68, n).c_str(), n ? 100.0 * t.converged / n : 0.0, n ? 100.0 * t.ownWithinPrediction / n : 0.0,
                t.runs, t.fullRuns, t.halfWidthDeg);
    if (!t.firstError.empty()) std::fprintf(stderr, "%s: first error: %s\n", c.name.c_str(), t.firstError.c_str());
  }
  std::printf("| **all cases** | %d | %.1f%% | %s | %.1f%% | %s | | | | | |\n", all, 100.0 * all95 / all, Wilson(all95, all).c_str(),
              100.0 * all68 / all, Wilson(all68, all).c_str());
  return 0;
}
