#pragma once
/// The planning of `repose calibrate` with several targets and two parameters, apart from any DEM:
/// which runs to make next (a point of the two parameters and a seed each), from the measurements
/// of the runs so far, and when to stop. Deterministic in the measurements, so a resumed
/// calibration plans what it planned before and finds those runs done. The model is
/// joint_model.h's. The search:
///  1. a grid over the two ranges (ends included), one seed a point: the sensitivity map;
///  2. rounds of five runs at new seeds, the estimate and half a grid step either side of it in
///     each parameter, fitted with the grid's points about it (a window of three grid steps each
///     way, where a quadratic holds well); the region from the window's fit while it lies inside
///     the window, else from every run;
///  3. after two rounds, the rounds the tolerance needs (the 95% half-width in each parameter a
///     share of its range as searched) planned from the scatter so far and then made, unless the
///     region is a band (the targets do not fix both parameters: more runs narrow the band, they
///     do not close it) or the run budget ends first;
///  4. the answer run at the seeds asked, beside the measurements it predicts there.
/// With a cheap setting (--fidelity), the grid runs at it: its fit places the first round and draws
/// the sensitivity map, and every region after that comes from the runs at the scene's own settings
/// within the window alone (a cheap level's response may differ from the scene's by an offset the
/// map bounds but does not remove), so the answer never rests on a cheap run.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/joint_model.h"
#include "stats/lack_of_fit.h"

namespace repose {

struct JointSettings {
  Point2 lo{0.0, 0.0}, hi{1.0, 1.0};  ///< the ranges of the two parameters (their own units)
  std::vector<JointTarget> targets;
  double toleranceShare = 0.05;        ///< the stop: the 95% half-width as a share of each range searched
  std::array<int, 2> gridPoints{4, 4};
  int gridSeeds = 1;
  bool cheapGrid = false;              ///< the grid runs at a cheap setting, which only places the rounds
  std::vector<std::uint64_t> seeds{1, 2, 3};  ///< the grid's and the answer's
  int minRounds = 2;
  int maxRuns = 60;                    ///< runs of the search (the answer's own aside)
  int lattice = 81;                    ///< of the region, each way
};

/// Whether a parameter is searched in log10 (both ends > 0, a factor of 10 or more).
bool JointLog(const JointSettings& s, int which);

struct JointRun {
  Point2 value{};
  std::uint64_t seed = 0;
  std::optional<std::vector<double>> measures;  ///< one per target; none: the run broke
  std::string phase;                            ///< "known", "grid", "round", "answer"
  bool cheap = false;                           ///< made at the cheap setting
};

struct JointStep {
  enum class EKind { Evaluate, Done, Error } kind = EKind::Evaluate;
  struct Run {
    Point2 value{};
    std::uint64_t seed = 0;
    bool cheap = false;  ///< at the cheap setting
  };
  std::vector<Run> runs;
  std::string phase;
  std::string error;
};

/// The answer: the estimate and its region in the parameters' own units, and the answer's runs.
struct JointAnswer {
  JointRegion region;                  ///< in u (the search's coordinates)
  Point2 value{};                      ///< the estimate
  Point2 lo95{}, hi95{}, lo68{}, hi68{};
  SurfaceFit fit;                      ///< the fit the region comes from, over region.boxLo..boxHi
  std::string fitOf;                   ///< "the runs within ... of the estimate" or "every run"
  bool converged = false;
  std::string stopReason;
  int fitRuns = 0;
  std::vector<double> runSd;           ///< one run's sd of each measurement (the fit's)
  std::vector<std::vector<double>> correlation;
  int meanSeeds = 0;
  std::vector<double> meanLo, meanHi;  ///< 95% prediction of each measurement's meanSeeds-run mean at the estimate
  std::vector<std::vector<double>> own;  ///< the answer's runs' measurements
  int ownBroke = 0;
  std::vector<LackOfFit> lackOfFit;    ///< of the fit against its replicate runs, per measurement
  bool fitHolds = true;                ///< no measurement's lack of fit at the 5% level shared over the measurements
};


/// The level at which one of k lack-of-fit tests says the fit does not hold: 5% shared over the k
/// measurements (Bonferroni), so that a fit that holds is doubted in at most 5% of calibrations.
double LackOfFitLevel(int k);

class JointSearch {
 public:
  explicit JointSearch(JointSettings settings);

  void AddKnownRuns(const std::vector<JointRun>& runs);
  JointStep Start();
  JointStep Next(const std::vector<JointRun>& made);
  JointStep Stop(const std::string& reason);

  const std::vector<JointRun>& History() const { return mHistory; }
  const std::optional<JointAnswer>& Answer() const { return mAnswer; }
  const JointSettings& Settings() const { return mSettings; }
  /// The fit of every run at the level that answers now (the cheap setting's until the first
  /// round is made, then the scene's own).
  JointModel GlobalModel() const;
  /// The sensitivity map: the fit of every run at the grid's level.
  JointModel MapModel() const;

  double U(int which, double value) const;
  double FromU(int which, double u) const;
  Point2 U(const Point2& value) const { return {U(0, value[0]), U(1, value[1])}; }
  Point2 FromU(const Point2& u) const { return {FromU(0, u[0]), FromU(1, u[1])}; }

 private:
  JointModel ModelOf(const std::vector<JointRun>& runs, bool cheap) const;
  /// The runs a fit at the level `cheap` takes (the answer's aside, and broken runs), in u.
  std::vector<SurfacePoint> PointsOf(const std::vector<JointRun>& runs, bool cheap) const;
  /// Whether the fits that answer now are the cheap setting's (the grid's, before any round).
  bool CheapAnswers() const { return mSettings.cheapGrid && mRounds == 0; }
  /// Those of every run inside lo..hi (a window's).
  std::vector<SurfacePoint> PointsIn(const Point2& lo, const Point2& hi) const;
  JointStep AfterGrid();
  JointStep Round();
  /// A region and the fit it came from (CurrentRegion's).
  struct RegionOfFit {
    JointRegion region;
    JointModel model;
    std::string fitOf;
    int fitRuns = 0;
  };
  /// The answer from the region the stop was judged on.
  JointStep AnswerRuns(std::string reason, bool converged, const RegionOfFit& current);
  JointStep Fail(std::string error) const;
  /// The region the runs give now (the window's fit where it holds), and which fit gave it.
  RegionOfFit CurrentRegion() const;
  /// The worst of the 95% half-widths over the tolerance (inf: the region runs to a range's end).
  double WidthShare(const JointRegion& r) const;
  std::string Closest(const JointRegion& r) const;
  /// The lack-of-fit test of `model`'s fit on the runs it was fitted to, per measurement.
  std::vector<LackOfFit> LackOfFitOf(const JointModel& model) const;
  /// Whether any tested measurement says the fit does not hold.
  bool Doubted(const std::vector<LackOfFit>& tests) const;

  JointSettings mSettings;
  std::vector<JointRun> mHistory;
  std::size_t mKnown = 0;
  enum class EPhase { Grid, Rounds, Answer, Done } mPhase = EPhase::Grid;
  Point2 mStep{};          ///< the grid's step in u
  Point2 mEstimate{};      ///< in u
  int mRounds = 0;
  int mPlannedRounds = 0;  ///< the rounds the tolerance needs, planned once (0: not yet)
  int mSearchRuns = 0;
  std::uint64_t mNextSeed = 0;
  std::optional<JointAnswer> mAnswer;
};

}  // namespace repose
