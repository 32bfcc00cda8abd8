#pragma once
/// Whole calibrations on synthetic responses: the real search (calibration_search.h) run against a
/// known f(u) with random normal scatter, many times, to measure how often its intervals hold the
/// truth (their coverage) and what the runs cost. The coverage test and `calibration_coverage`
/// (docs/results/calibration/coverage.md) both use it.

#include <cstdint>
#include <string>

#include "calibrate/calibration_search.h"

namespace repose {

/// A synthetic response. The full level: f(u) = target + slope (u - u*) + curvature (u - u*)^2,
/// u the value or its log10 as the search takes it, u* the true root. The cheap level:
/// f(u) + cheapOffset + (cheapSlopeFactor - 1) slope (u - u*).
struct SyntheticResponse {
  std::string name;
  double trueValue = 0.0;
  double slopeDegPerU = 1.0;
  double curvatureDegPerU2 = 0.0;
  double sigmaFullDeg = 0.5, sigmaCheapDeg = 0.5;
  double cheapOffsetDeg = 0.0, cheapSlopeFactor = 1.0;
  /// The fidelity map's prior for the full level: sd = priorSdFactor x sigmaFull with priorDof
  /// degrees of freedom (0: none).
  double priorDof = 0.0, priorSdFactor = 1.0;
  SearchSettings settings;  ///< range, target, tolerance, levels, seeds, budget
};

/// What many calibrations of one response gave.
struct CoverageTally {
  int trials = 0;
  int answered = 0;            ///< ended with an answer (the others: an error)
  int covered95 = 0, covered68 = 0;
  int converged = 0;           ///< reached the tolerance (the others: the budget)
  int ownWithinPrediction = 0;  ///< the answer's own n-seed mean inside its 95% prediction
  double runs = 0.0, fullRuns = 0.0;  ///< per calibration, the answer's own runs included
  double halfWidthDeg = 0.0;   ///< mean of the 95% interval's half-width in angle
  std::string firstError;
};

/// `trials` calibrations of `response`, each with its own random scatter from `seed`.
CoverageTally RunCoverage(const SyntheticResponse& response, int trials, std::uint64_t seed);

}  // namespace repose
