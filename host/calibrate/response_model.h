#pragma once
/// The statistical model of a calibration's runs (docs/calibration-statistics.md): at each
/// fidelity level L the angle of a run is f_L(u) + e, e ~ N(0, sigma_L^2) independent between runs,
/// u the parameter or its log10, f_L smooth (a line, or a parabola once the runs can carry one)
/// over the window of u that brackets the target. Each level has its own response and scatter;
/// sigma_L is pooled from the level's residuals about its fit, with the fidelity map's estimate
/// as a prior where one is known. The answer rests on the full level alone: the root of
/// f_full(u) = target, its interval by inverting the fit (Fieller's interval for a line), and the
/// angle a new run (or an n-seed mean) gives there.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stats/response_fit.h"

namespace repose {

/// Fidelity levels: a cheap setting the early runs may use, and the scene's own settings.
enum class EFidelity { Cheap, Full };

/// A value as the runs take it: 6 significant digits, so the value searched is the value run.
double SnapValue(double value);

/// One run: where it was made, and its angle (none: its physics failed or it was refused).
struct SearchRun {
  double value = 0.0;
  EFidelity fidelity = EFidelity::Full;
  std::uint64_t seed = 0;
  std::optional<double> angleDeg;
  std::string phase;  ///< "known", "grid", "locate", "round", "answer"
};

/// The runs of one value at one level, for tables and plots.
struct CalibrationPoint {
  double value = 0.0;
  EFidelity fidelity = EFidelity::Full;
  std::vector<double> anglesDeg;  ///< one per run that gave an angle (unit: deg)
  int brokeRuns = 0;
  std::string phase;              ///< of its first run

  double MeanDeg() const;
  double SdDeg() const;  ///< sample standard deviation; 0 with fewer than two angles
};

/// Groups runs by (value, level), in the order each first appears.
std::vector<CalibrationPoint> GroupRuns(const std::vector<SearchRun>& runs);

/// The answer of a calibration, from the full level's fit.
struct CalibrationAnswer {
  double value = 0.0;                 ///< the root of f_full(u) = target
  double lo95 = 0.0, hi95 = 0.0;      ///< the 95% interval of the value
  bool lo95Bounded = false, hi95Bounded = false;  ///< false: the interval runs to the range's end
  double lo68 = 0.0, hi68 = 0.0;      ///< the 68% interval
  double halfWidthValue = 0.0;        ///< (hi95 - lo95) / 2 (unit: the parameter's)
  double halfWidthDeg = 0.0;          ///< in angle: the 95% half-width of the fitted angle at the answer (unit: deg)
  double slopeDegPerUnit = 0.0;       ///< d alpha / d value at the answer
  double sdRunDeg = 0.0;              ///< one full run's scatter the intervals use (unit: deg)
  double dof = 0.0;                   ///< its degrees of freedom (the prior's included)
  double sdAllRunsDeg = 0.0;          ///< pooled over every full run in the fit (unit: deg)
  double dofAllRuns = 0.0;
  int fullRuns = 0;                   ///< full runs in the fit
  int degree = 0;                     ///< 1: a line, 2: a parabola
  double predictedDeg = 0.0;          ///< f_full at the answer
  double oneRunLo = 0.0, oneRunHi = 0.0;    ///< 95% prediction interval of one new run there
  int meanSeeds = 0;
  double meanLo = 0.0, meanHi = 0.0;        ///< ... of a meanSeeds-seed mean
  std::optional<double> cheapOffsetDeg;     ///< f_cheap - f_full at the answer
  double cheapOffsetSeDeg = 0.0;
  bool converged = false;             ///< the interval reached the tolerance
  std::string stopReason;
  std::vector<double> ownAnglesDeg;   ///< the answer's own runs, at the seeds asked
  int ownBroke = 0;
};

struct ModelSettings {
  bool logScale = false;
  double uMin = 0.0, uMax = 1.0;      ///< the range, in u
  double windowLo = 0.0, windowHi = 1.0;  ///< grid and known runs count inside it (in u)
  int placedOnly = 1 << 30;                 ///< from this many runs placed near the root, only they count
  double targetDeg = 0.0, targetSdDeg = 0.0;
  ScatterPrior priorFull, priorCheap;
};

class ResponseModel {
 public:
  ResponseModel(const std::vector<SearchRun>& runs, const ModelSettings& settings);

  const ResponseFit& Fit(EFidelity level) const { return level == EFidelity::Full ? mFull : mCheap; }
  double U(double value) const;
  double FromU(double u) const;
  /// The root of one level's fit and its interval at `level` (a probability), nearest `nearU`.
  RootInterval Root(EFidelity fidelity, double level, double nearU) const;
  /// The answer from the full fit, if it has a root in the range; predictions for `meanSeeds`.
  /// With `scatter`, the intervals take that estimate of sigma instead of the fit's own.
  std::optional<CalibrationAnswer> Answer(int meanSeeds, double nearU, const ScatterPrior* scatter = nullptr) const;

 private:
  ModelSettings mSettings;
  ResponseFit mFull, mCheap;
};

}  // namespace repose
