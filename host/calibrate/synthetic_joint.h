#pragma once
/// Whole joint calibrations on synthetic responses: the real search (joint_search.h) against known
/// measurements of two parameters with random, correlated normal scatter, many times, to measure
/// how often its 95% and 68% regions hold the truth and how often it calls a band a band. The joint
/// coverage test and `joint_coverage` (docs/results/calibration/joint/coverage.md) use it.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "calibrate/joint_search.h"

namespace repose {

/// Measurement i: m_i(u) = y_i + g_i . du + c_i[0] du1^2 + c_i[1] du1 du2 + c_i[2] du2^2
///                        + b_i[0] du1^3 + b_i[1] du2^3, du = u - u*
/// in the search's coordinates (log10 where it searches in log), u* the truth; one run's scatter
/// sigma_i, the first two measurements correlated by rho. The lab value is y_i exactly, or with
/// its own uncertainty labSd_i drawn anew for every trial.
struct SyntheticJoint {
  std::string name;
  Point2 truth{};                            ///< in the parameters' own units
  std::vector<std::array<double, 2>> gradient;
  std::vector<std::array<double, 3>> curvature;
  std::vector<std::array<double, 2>> cubic;  ///< b_i: a shape no quadratic follows (empty: none)
  std::vector<double> sigma;
  double rho = 0.0;
  std::vector<double> labSd;
  bool band = false;                         ///< the targets cannot fix both parameters
  JointSettings settings;                    ///< ranges, target names and values (y_i), grid, stop
  /// With settings.cheapGrid: the cheap setting's runs are m_i(u) + cheapOffset_i, their scatter
  /// cheapSigmaScale x sigma_i (a fidelity level that keeps the shape within an offset).
  std::vector<double> cheapOffset;
  double cheapSigmaScale = 1.0;
};

struct JointTally {
  int trials = 0, answered = 0;
  int covered95 = 0, covered68 = 0;
  int bands = 0;        ///< answers that called their region a band
  int converged = 0;
  double runs = 0.0;    ///< per calibration, the answer's own included
  int lackOfFitTested = 0;  ///< answers whose fit had replicates to test its shape against
  int fitDoubted = 0;       ///< answers whose lack-of-fit test said the fit does not hold
  int coveredTrusted95 = 0; ///< answers not doubted whose 95% region held the truth
  std::string firstError;
};

JointTally RunJointCoverage(const SyntheticJoint& response, int trials, std::uint64_t seed);

/// The cases the coverage test and bench run: lines and quadratics, correlated scatter, a lab
/// uncertainty, a weak second measurement, a band, and grids at a cheap setting.
std::vector<SyntheticJoint> JointCoverageCases();

/// The cases of the lack-of-fit test, each grid made twice (--grid-seeds 2): quadratics, whose fit
/// holds (the test doubts it at its own level only), and a bulk density that turns as a cubic
/// over the range of d, which no quadratic follows over the whole grid.
std::vector<SyntheticJoint> LackOfFitCases();

}  // namespace repose
