#pragma once
// The synthetic calibrations the coverage table and the coverage test run: responses shaped like
// the committed full-scale calibrations (docs/results/calibration/): a linear parameter (the
// grain's d in m, 1,500 deg/m) and a log one (a friction over a decade and more), straight and
// curved, one run's scatter 0.1 to 1 deg, with and without a cheap level that reads high and has
// another slope, with and without the fidelity map's scatter as a prior.

#include <string>
#include <vector>

#include "calibrate/synthetic_calibration.h"

namespace repose::coverage {

inline SearchSettings LinearD(double toleranceDeg) {
  SearchSettings s;
  s.lo = 0.0, s.hi = 0.0076, s.targetDeg = 17.0, s.toleranceDeg = toleranceDeg;
  return s;
}

inline SearchSettings LogFriction(double toleranceDeg) {
  SearchSettings s;
  s.lo = 0.002, s.hi = 0.05, s.targetDeg = 15.8, s.toleranceDeg = toleranceDeg;
  return s;
}

/// Every case: its name says the response, sigma, levels and stop.
inline std::vector<SyntheticResponse> Cases() {
  std::vector<SyntheticResponse> cases;
  const auto add = [&](std::string name, SearchSettings settings, double trueValue, double slope, double curvature,
                       double sigmaFull) {
    SyntheticResponse r;
    r.name = std::move(name);
    r.settings = settings;
    r.trueValue = trueValue, r.slopeDegPerU = slope, r.curvatureDegPerU2 = curvature;
    r.sigmaFullDeg = r.sigmaCheapDeg = sigmaFull;
    cases.push_back(r);
    return &cases.back();
  };
  for (const double sigma : {0.1, 0.5, 1.0}) {
    const std::string s = " sigma " + std::to_string(sigma).substr(0, 3);
    add("d, line," + s + ", full only, tol 0.25", LinearD(0.25), 0.00443, 1570.0, 0.0, sigma);
    add("d, curved," + s + ", full only, tol 0.25", LinearD(0.25), 0.00443, 1570.0, 1.2e5, sigma);
    add("friction (log), line," + s + ", full only, tol 0.25", LogFriction(0.25), 0.0093, 3.0, 0.0, sigma);
    add("friction (log), curved," + s + ", full only, tol 0.25", LogFriction(0.25), 0.0093, 3.0, 1.5, sigma);
    SyntheticResponse* c = add("d, curved," + s + ", cheap +0.6 deg x0.7 slope sigma x1.5, tol 0.25", LinearD(0.25), 0.00443,
                               1570.0, 1.2e5, sigma);
    c->settings.cheap = true, c->cheapOffsetDeg = 0.6, c->cheapSlopeFactor = 0.7, c->sigmaCheapDeg = 1.5 * sigma;
    c = add("friction (log), line," + s + ", cheap -0.4 deg x1.3 slope, prior 6 dof, tol 0.25", LogFriction(0.25), 0.0093, 3.0,
            0.0, sigma);
    c->settings.cheap = true, c->cheapOffsetDeg = -0.4, c->cheapSlopeFactor = 1.3, c->priorDof = 6.0;
  }
  SyntheticResponse* c = add("d, line, sigma 0.5, full only, tol 0.5, budget 20 runs", LinearD(0.5), 0.00443, 1570.0, 0.0, 0.5);
  c->settings.maxRuns = 20;
  c = add("d, line, sigma 0.5, full only, tol 0.1 (budget ends)", LinearD(0.1), 0.00443, 1570.0, 0.0, 0.5);
  c = add("d, line, sigma 0.5, grid 3 seeds, tol 0.25", LinearD(0.25), 0.00443, 1570.0, 0.0, 0.5);
  c->settings.gridSeeds = 3;
  return cases;
}

}  // namespace repose::coverage
