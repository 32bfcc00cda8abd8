#include "calibrate/synthetic_calibration.h"

#include <cmath>
#include <random>

namespace repose {

namespace {

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

}  // namespace

CoverageTally RunCoverage(const SyntheticResponse& response, int trials, std::uint64_t seed) {
  CoverageTally tally;
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  SearchSettings settings = response.settings;
  if (response.priorDof > 0.0) settings.priorFull = {response.priorSdFactor * response.sigmaFullDeg, response.priorDof};
  const bool log = LogScale(settings);
  const auto u = [&](double value) { return log ? std::log10(value) : value; };
  const double uStar = u(response.trueValue);
  const auto angle = [&](double value, EFidelity level) {
    const double du = u(value) - uStar;
    double f = settings.targetDeg + response.slopeDegPerU * du + response.curvatureDegPerU2 * du * du;
    double sigma = response.sigmaFullDeg;
    if (level == EFidelity::Cheap) {
      f += response.cheapOffsetDeg + (response.cheapSlopeFactor - 1.0) * response.slopeDegPerU * du;
      sigma = response.sigmaCheapDeg;
    }
    return f + sigma * normal(random);
  };
  for (int trial = 0; trial < trials; ++trial) {
    ++tally.trials;
    CalibrationSearch search(settings);
    SearchStep step = search.Start();
    int runs = 0, fullRuns = 0;
    for (int guard = 0; guard < 1000 && step.kind == SearchStep::EKind::Evaluate; ++guard) {
      std::vector<SearchRun> made;
      for (const PlannedRun& p : step.runs) {
        made.push_back({p.value, step.fidelity, p.seed, angle(p.value, step.fidelity), step.phase});
        ++runs;
        if (step.fidelity == EFidelity::Full) ++fullRuns;
      }
      step = search.Next(made);
    }
    tally.runs += runs, tally.fullRuns += fullRuns;
    if (!search.Answer() || step.kind != SearchStep::EKind::Done) {
      if (tally.firstError.empty()) tally.firstError = step.error;
      continue;
    }
    const CalibrationAnswer& a = *search.Answer();
    ++tally.answered;
    const double lo = std::min(a.lo95, a.hi95), hi = std::max(a.lo95, a.hi95);
    tally.covered95 += lo <= response.trueValue && response.trueValue <= hi;
    tally.covered68 += std::min(a.lo68, a.hi68) <= response.trueValue && response.trueValue <= std::max(a.lo68, a.hi68);
    tally.converged += a.converged;
    const double own = Mean(a.ownAnglesDeg);
    tally.ownWithinPrediction += a.meanLo <= own && own <= a.meanHi;
    tally.halfWidthDeg += a.halfWidthDeg;
  }
  if (tally.trials > 0) tally.runs /= tally.trials, tally.fullRuns /= tally.trials;
  if (tally.answered > 0) tally.halfWidthDeg /= tally.answered;
  return tally;
}

}  // namespace repose
