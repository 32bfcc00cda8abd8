#pragma once
/// The root finding of `repose calibrate`, apart from any DEM: which parameter values to run next,
/// from the seed-mean angles of the values run so far, and when to stop. Deterministic (the same
/// angles give the same values), so a resumed calibration plans exactly what it planned before and
/// finds those runs done.
///
/// The search: a coarse grid over the range (log-spaced when the range spans a factor of 10 or
/// more), a bracket of the target between two neighbouring grid values, then the Illinois variant of
/// false position inside the bracket (why: calibration_search.cpp), all at the cheap fidelity when
/// there is one; then confirmation at the scene's own settings: the cheap answer is run there, and
/// if its angle misses, a secant step with the cheap slope and Illinois again, at full fidelity.

#include <optional>
#include <string>
#include <vector>

namespace repose {

/// Fidelity levels: the cheap setting the early runs may use, and the scene's own settings.
enum class EFidelity { Cheap, Full };

/// One parameter value as run: the angles of its seeds that gave one.
struct CalibrationPoint {
  double value = 0.0;
  EFidelity fidelity = EFidelity::Full;
  std::vector<double> anglesDeg;  ///< one per seed whose run gave an angle (unit: deg)
  int brokeRuns = 0;              ///< runs of this value whose physics failed or were refused

  double MeanDeg() const;
  double SdDeg() const;  ///< sample standard deviation; 0 with fewer than two angles
};

struct SearchSettings {
  double lo = 0.0, hi = 1.0;   ///< the range of the parameter
  double targetDeg = 0.0;
  double toleranceDeg = 0.25;  ///< how close to the target the angle must be (unit: deg)
  int gridPoints = 5;          ///< of the coarse grid, ends included (>= 3)
  int maxRefinements = 8;      ///< Illinois steps per fidelity before the search gives up
  bool cheap = false;          ///< whether a cheap fidelity runs the grid and the first refinement
  /// Seed scatter of one run (unit: deg) when the points cannot estimate it (one seed each):
  /// the caller's knowledge, e.g. from the fidelity map; 0: none known.
  double knownSdDeg = 0.0;
};

/// Whether the range is searched in log10 of the value (both ends > 0, a factor of 10 or more).
bool LogScale(const SearchSettings& s);

/// What the search wants next.
struct SearchStep {
  enum class EKind { Evaluate, Done, Error } kind = EKind::Evaluate;
  std::vector<double> values;  ///< to run (Evaluate), each at `fidelity`
  EFidelity fidelity = EFidelity::Full;
  std::string phase;           ///< "grid", "refine", "confirm": for the report
  std::string error;           ///< one paragraph (Error): why, with the curve so far
};

/// The answer once the search is Done.
struct CalibrationAnswer {
  double value = 0.0;            ///< the root of the line fitted to the runs near it
  double intervalLo = 0.0;       ///< values consistent with the target given the seed scatter
  double intervalHi = 0.0;
  double toleranceLo = 0.0;      ///< values whose angle is within the tolerance of the target
  double toleranceHi = 0.0;
  double slopeDegPerUnit = 0.0;  ///< d alpha / d value at the answer (unit: deg per unit of the value)
  double seDeg = 0.0;            ///< standard error of one value's seed mean (unit: deg); the
                                 ///< interval is narrower when several values near the root pool
                                 ///< their seeds, wider for the slope's own uncertainty
  EFidelity fidelity = EFidelity::Full;  ///< of the runs that fixed it
  bool confirmed = false;        ///< a full-fidelity value within the band of the target
  bool converged = false;        ///< false: stopped at maxRefinements
  std::string stopReason;
};

class CalibrationSearch {
 public:
  explicit CalibrationSearch(SearchSettings settings);

  /// The first step (the grid).
  SearchStep Start();
  /// The next step, given the points of the values of the last step, in their order.
  SearchStep Next(const std::vector<CalibrationPoint>& evaluated);

  /// Every point so far, in the order run.
  const std::vector<CalibrationPoint>& History() const { return mHistory; }
  const std::optional<CalibrationAnswer>& Answer() const { return mAnswer; }
  const SearchSettings& Settings() const { return mSettings; }

  /// A value as the runs take it: 6 significant digits, so the value searched is the value run.
  static double Snap(double value);

 private:
  struct Bracket {
    CalibrationPoint below, above;  ///< angle below and above the target
    double weightBelow = 1.0, weightAbove = 1.0;  ///< Illinois: halved for an end kept twice
    int keptSide = 0;               ///< -1 below kept last time, +1 above, 0 none yet
  };

  double U(double value) const;  ///< the search coordinate: the value or its log10
  double FromU(double u) const;
  double SdRun(EFidelity fidelity) const;  ///< pooled sd of one run at this fidelity (or knownSdDeg)
  double SeDeg(EFidelity fidelity) const;  ///< pooled SE of one seed mean at this fidelity
  double Band(EFidelity fidelity) const;   ///< max(tolerance, 2 SE)
  double Slope(const Bracket& b) const;    ///< deg per unit of U
  double PerUnit(double slopeU, double value) const;  ///< a slope in U to deg per unit of the value
  SearchStep Refine(EFidelity fidelity, const std::string& phase);
  SearchStep Finish(const Bracket& b, EFidelity fidelity, bool converged, std::string reason);
  /// The answer's value, slope and intervals from every point near the root (Estimate in the .cpp).
  void Estimate(CalibrationAnswer& a) const;
  SearchStep Fail(std::string error) const;
  std::string Curve() const;

  SearchSettings mSettings;
  std::vector<CalibrationPoint> mHistory;
  enum class EPhase { Grid, Refine, Confirm, Secant, Done } mPhase = EPhase::Grid;
  EFidelity mLevel = EFidelity::Full;  ///< of the refinement under way
  std::optional<Bracket> mBracket;
  std::size_t mGridCount = 0;             ///< the first points of mHistory are the grid's
  double mGridLoU = 0.0, mGridHiU = 0.0;  ///< the grid's bracket of the target, in U
  double mGridSlope = 0.0;                ///< its secant slope (deg per unit of U)
  int mRefinements = 0;
  double mCheapSlope = 0.0;
  std::optional<CalibrationPoint> mConfirm;  ///< the first full point (Confirm)
  int mSecants = 0;
  std::optional<CalibrationAnswer> mAnswer;
};

}  // namespace repose
