// joint_coverage [TRIALS] [SEED]: runs TRIALS (default 1000) whole joint calibrations of every
// synthetic case (synthetic_joint.h) and prints, as a markdown table, how often the nominal 95% and
// 68% regions held the true pair of parameters, how often each called its region a band, and what
// the runs cost; then, for the cases whose grid is made twice, how often the lack-of-fit test
// doubted the fit (a quadratic that holds, and a cubic response no quadratic follows).
// docs/results/calibration/joint/coverage.md is its output.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "calibrate/synthetic_joint.h"
#include "stats/proportion.h"

namespace {

/// A proportion in percent with its 95% Wilson interval: "94.2% (92.6-95.5)".
std::string Percent(int hits, int n) {
  if (n == 0) return "–";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f%% (", 100.0 * hits / n);
  return text + repose::WilsonPercentText95(hits, n) + ")";
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::atoi(argv[1]) : 1000;
  const unsigned long long seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  std::printf("| case | a band? | answered | 95%% covered (95%% CI) | 68%% covered (95%% CI) | called a band | tolerance reached | runs |\n");
  std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  int all = 0, all95 = 0, all68 = 0;
  for (const repose::SyntheticJoint& c : repose::JointCoverageCases()) {
    const repose::JointTally t = repose::RunJointCoverage(c, trials, seed);
    const int n = t.answered;
    all += n, all95 += t.covered95, all68 += t.covered68;
    std::printf("| %s | %s | %d/%d | %s | %s | %s | %s | %.1f |\n", c.name.c_str(), c.band ? "yes" : "no", n, t.trials,
                Percent(t.covered95, n).c_str(), Percent(t.covered68, n).c_str(), Percent(t.bands, n).c_str(),
                Percent(t.converged, n).c_str(), t.runs);
    if (!t.firstError.empty()) std::fprintf(stderr, "%s: first error: %s\n", c.name.c_str(), t.firstError.c_str());
  }
  std::printf("| **all cases** | | %d | %s | %s | | | |\n", all, Percent(all95, all).c_str(), Percent(all68, all).c_str());

  std::printf("\n| case (grid made twice) | answered | 95%% covered (95%% CI) | fit tested | fit doubted (95%% CI) | covered when not doubted | runs |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const repose::SyntheticJoint& c : repose::LackOfFitCases()) {
    const repose::JointTally t = repose::RunJointCoverage(c, trials, seed);
    const int n = t.answered;
    std::printf("| %s | %d/%d | %s | %d | %s | %s | %.1f |\n", c.name.c_str(), n, t.trials, Percent(t.covered95, n).c_str(),
                t.lackOfFitTested, Percent(t.fitDoubted, n).c_str(), Percent(t.coveredTrusted95, n - t.fitDoubted).c_str(), t.runs);
  }
  return 0;
}
