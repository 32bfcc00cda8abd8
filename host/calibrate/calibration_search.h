#pragma once
/// The planning of `repose calibrate`, apart from any DEM: which runs to make next (a parameter
/// value, a fidelity level and a seed each), from the angles of the runs so far, and when to stop.
/// Deterministic (the same angles give the same plan), so a resumed calibration plans exactly what
/// it planned before and finds those runs done.
///
/// Every run is a draw around a smooth response (docs/calibration-statistics.md): the angle at a
/// level L is f_L(u) + e, e ~ N(0, sigma_L^2), u the value or its log10. The search:
///  1. a coarse grid over the range, judged with the scatter: a step against the trend or a target
///     just outside the range gets more seeds at those values before it is called an error;
///  2. at a cheap level, when there is one: runs at the cheap fit's root until its interval is
///     within the tolerance (it only places the full runs; the answer never rests on it);
///  3. rounds at the scene's own settings, at new seeds, about the full fit's root, until the 95%
///     interval of the root is as narrow as the tolerance asks or a budget ends;
///  4. the answer itself, run at the seeds asked, beside its predicted angle.
/// The answer, its intervals and its predictions come from response_model.h.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "calibrate/response_model.h"

namespace repose {

struct SearchSettings {
  double lo = 0.0, hi = 1.0;      ///< the range of the parameter
  double targetDeg = 0.0;
  double targetSdDeg = 0.0;       ///< the lab value's own standard uncertainty (unit: deg)
  /// The stop: the 95% interval's half-width in angle (unit: deg; toleranceDeg) and/or in the
  /// parameter's own unit (toleranceValue); 0 is not asked. With both, both must hold.
  double toleranceDeg = 0.25;
  double toleranceValue = 0.0;
  int gridPoints = 5;             ///< of the coarse grid, ends included (>= 3)
  bool cheap = false;             ///< whether a cheap level runs the grid and locates the root
  int gridSeeds = 1;              ///< runs per grid value (and per cheap location run)
  std::vector<std::uint64_t> seeds{1, 2, 3};  ///< the seeds asked: runs per full round, and the answer's
  int maxGridSeeds = 4;           ///< per grid value, when the scatter must be resolved there
  int maxLocateRuns = 6;          ///< cheap location steps
  int minFullRuns = 6;            ///< full runs near the root before the tolerance may stop the search
  int maxRuns = 60;               ///< all runs of the search (the answer's own runs aside)
  ScatterPrior priorFull, priorCheap;  ///< the fidelity map's scatter, where known
};

/// Whether the range is searched in log10 of the value (both ends > 0, a factor of 10 or more).
bool LogScale(const SearchSettings& s);

/// One run the search asks for.
struct PlannedRun {
  double value = 0.0;
  std::uint64_t seed = 0;
};

/// What the search wants next.
struct SearchStep {
  enum class EKind { Evaluate, Done, Error } kind = EKind::Evaluate;
  std::vector<PlannedRun> runs;  ///< to make (Evaluate), each at `fidelity`
  EFidelity fidelity = EFidelity::Full;
  std::string phase;             ///< "grid", "locate", "round", "answer": for the report
  std::string error;             ///< one paragraph (Error): why, with the curve so far
};

class CalibrationSearch {
 public:
  explicit CalibrationSearch(SearchSettings settings);

  /// Runs made before the search (another calibration's, taken by --reuse): they join every fit.
  void AddKnownRuns(const std::vector<SearchRun>& runs);
  /// The first step (the grid).
  SearchStep Start();
  /// The next step, given the runs of the last step, in its order (angle empty: the run broke).
  SearchStep Next(const std::vector<SearchRun>& made);
  /// Ends the search now (a CPU budget ran out): the answer as the runs so far give it, then its
  /// own runs.
  SearchStep Stop(const std::string& reason);

  /// Every run so far, in the order made (known runs first).
  const std::vector<SearchRun>& History() const { return mHistory; }
  const std::optional<CalibrationAnswer>& Answer() const { return mAnswer; }
  const SearchSettings& Settings() const { return mSettings; }
  /// The model as the runs so far give it (for the report).
  ResponseModel Model() const;

  /// A value as the runs take it: 6 significant digits, so the value searched is the value run.
  static double Snap(double value);

 private:
  double U(double value) const;  ///< the search coordinate: the value or its log10
  double FromU(double u) const;
  // The grid's judgement and its bracket of the target (calibration_grid.cpp).
  struct GridScatter;
  SearchStep AfterGrid();
  std::vector<CalibrationPoint> GridPoints() const;  ///< the grid's values that gave an angle
  std::optional<SearchStep> MoreGridSeeds(const std::vector<const CalibrationPoint*>& at);
  std::optional<SearchStep> JudgeGridTrend(const std::vector<CalibrationPoint>& grid, const GridScatter& s);
  SearchStep BracketTarget(const std::vector<CalibrationPoint>& grid, const GridScatter& s);
  // The runs near the root (calibration_rounds.cpp).
  SearchStep Locate();
  SearchStep Round();
  std::optional<SearchStep> StopOrPlan(const ResponseModel& model, double mid, std::optional<CalibrationAnswer>& answer);
  std::pair<double, double> RoundCentre(const ResponseModel& model, double mid, const std::optional<CalibrationAnswer>& answer) const;
  SearchStep AnswerRuns(std::string reason, bool converged, bool planScatter);
  SearchStep Fail(std::string error) const;
  SearchStep Evaluate(std::vector<double> values, EFidelity level, int seedsEach, std::string phase);
  bool ToleranceMet(const CalibrationAnswer& a) const;
  std::uint64_t NewSeed();
  std::string Curve() const;

  SearchSettings mSettings;
  std::vector<SearchRun> mHistory;
  std::size_t mKnown = 0;  ///< the first runs of mHistory came before the search
  enum class EPhase { Grid, Locate, Rounds, Answer, Done } mPhase = EPhase::Grid;
  EFidelity mGridLevel = EFidelity::Full;
  std::vector<double> mGridValues;
  double mWindowLo = 0.0, mWindowHi = 0.0;  ///< the grid's bracket of the target, in u
  int mLocateRuns = 0;
  int mRounds = 0;
  int mPlannedFullRuns = 0;  ///< full runs the tolerance needs, as last planned
  std::optional<ScatterPrior> mPlanScatter;  ///< the full scatter that plan was made from
  int mSearchRuns = 0;     ///< runs the search asked for (known runs and the answer's aside)
  std::uint64_t mNextSeed = 0;
  std::optional<CalibrationAnswer> mAnswer;
};

}  // namespace repose
