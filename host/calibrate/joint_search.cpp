// The joint calibration's planning (joint_search.h).
//
// Why a window: over the paper's whole range of d the bulk density rises and falls again, which no
// quadratic in d and log mu_r follows everywhere; about the estimate, three grid steps each way,
// one does, and the rounds' runs sit inside it. Where the region is wider than the window (a band),
// only the fit of every run can draw it, so that fit draws it.
//
// Seeds: the grid takes the seeds asked (a committed run of the same scene is then found and
// reused); every round run takes a seed no run of the search has had; the answer's runs take the
// seeds asked again.

#include "calibrate/joint_search.h"

#include <algorithm>
#include <cmath>

#include "calibrate/response_model.h"
#include "common/text_format.h"
#include "stats/student_t.h"

namespace repose {

namespace {

constexpr double cWindowSteps = 1.5;  ///< the window's half-width in grid steps
constexpr double cRoundSteps = 0.5;   ///< a round's offsets from the estimate in grid steps
constexpr int cRoundRuns = 5;
/// Which fit a region came from when it may place runs but not answer.
constexpr const char* cPlacementFit = "every run at the cheap setting (placement only)";

/// A quadratic once its covariance would have k + 1 degrees of freedom, the fewest with which
/// Hotelling's bound for k measurements is finite and usable: a plane through a response that
/// turns inside the ranges (the bulk density over d) leaves residuals far larger than the runs'
/// scatter, which the quadratic's wider bound costs less than.
int QuadraticFrom(int k) { return 6 + k + 1; }

bool Inside(const Point2& u, const Point2& lo, const Point2& hi) {
  for (int a = 0; a < 2; ++a) {
    const double eps = 1e-9 * std::max(1.0, hi[a] - lo[a]);
    if (u[a] < lo[a] - eps || u[a] > hi[a] + eps) return false;
  }
  return true;
}

}  // namespace

bool JointLog(const JointSettings& s, int which) { return s.lo[which] > 0.0 && s.hi[which] >= 10.0 * s.lo[which]; }

JointSearch::JointSearch(JointSettings settings) : mSettings(std::move(settings)) {
  std::uint64_t top = 0;
  for (const std::uint64_t s : mSettings.seeds) top = std::max(top, s);
  mNextSeed = top + 1;
  for (int a = 0; a < 2; ++a) {
    mStep[a] = (U(a, mSettings.hi[a]) - U(a, mSettings.lo[a])) / std::max(1, mSettings.gridPoints[a] - 1);
  }
}

double JointSearch::U(int which, double value) const { return JointLog(mSettings, which) ? std::log10(value) : value; }
double JointSearch::FromU(int which, double u) const { return JointLog(mSettings, which) ? std::pow(10.0, u) : u; }

void JointSearch::AddKnownRuns(const std::vector<JointRun>& runs) {
  for (JointRun r : runs) {
    r.phase = "known";
    mHistory.push_back(r);
  }
  mKnown = mHistory.size();
}

double LackOfFitLevel(int k) { return 0.05 / std::max(1, k); }

std::vector<SurfacePoint> JointSearch::PointsOf(const std::vector<JointRun>& runs, bool cheap) const {
  std::vector<SurfacePoint> points;
  for (const JointRun& r : runs)
    if (r.measures && r.phase != "answer" && r.cheap == cheap) points.push_back({U(r.value), *r.measures});
  return points;
}

std::vector<SurfacePoint> JointSearch::PointsIn(const Point2& lo, const Point2& hi) const {
  std::vector<SurfacePoint> points = PointsOf(mHistory, CheapAnswers());
  points.erase(std::remove_if(points.begin(), points.end(), [&](const SurfacePoint& p) { return !Inside(p.u, lo, hi); }),
               points.end());
  return points;
}

JointModel JointSearch::ModelOf(const std::vector<JointRun>& runs, bool cheap) const {
  const std::vector<SurfacePoint> points = PointsOf(runs, cheap);
  const int k = static_cast<int>(mSettings.targets.size());
  return JointModel(FitSurfaceAuto(points, QuadraticFrom(k)), mSettings.targets, U(mSettings.lo), U(mSettings.hi));
}

JointModel JointSearch::GlobalModel() const { return ModelOf(mHistory, CheapAnswers()); }
JointModel JointSearch::MapModel() const { return ModelOf(mHistory, mSettings.cheapGrid); }

JointStep JointSearch::Start() {
  JointStep step;
  step.phase = "grid";
  const int seeds = std::clamp<int>(mSettings.gridSeeds, 1, static_cast<int>(mSettings.seeds.size()));
  for (int b = 0; b < mSettings.gridPoints[1]; ++b)
    for (int a = 0; a < mSettings.gridPoints[0]; ++a) {
      const Point2 u{U(0, mSettings.lo[0]) + mStep[0] * a, U(1, mSettings.lo[1]) + mStep[1] * b};
      for (int s = 0; s < seeds; ++s)
        step.runs.push_back({{SnapValue(FromU(0, u[0])), SnapValue(FromU(1, u[1]))}, mSettings.seeds[s], mSettings.cheapGrid});
    }
  mSearchRuns += static_cast<int>(step.runs.size());
  return step;
}

JointStep JointSearch::Next(const std::vector<JointRun>& made) {
  for (const JointRun& r : made) {
    const auto knownEnd = mHistory.begin() + static_cast<std::ptrdiff_t>(mKnown);
    const auto same = std::find_if(mHistory.begin(), knownEnd,
                                   [&](const JointRun& k) { return k.value == r.value && k.seed == r.seed && k.cheap == r.cheap; });
    if (same != knownEnd) mHistory.erase(same), --mKnown;  // a known run of the very same scene counts once
    mHistory.push_back(r);
  }
  switch (mPhase) {
    case EPhase::Grid: return AfterGrid();
    case EPhase::Rounds: ++mRounds; return Round();
    case EPhase::Answer:
      for (const JointRun& r : made) {
        if (r.measures) mAnswer->own.push_back(*r.measures);
        else ++mAnswer->ownBroke;
      }
      mPhase = EPhase::Done;
      return {JointStep::EKind::Done, {}, "", ""};
    case EPhase::Done: break;
  }
  return {JointStep::EKind::Done, {}, "", ""};
}

JointSearch::RegionOfFit JointSearch::CurrentRegion() const {
  const Point2 boxLo = U(mSettings.lo), boxHi = U(mSettings.hi);
  const JointModel global = GlobalModel();
  const JointRegion whole = global.Region(
      mSettings.lattice, mPhase == EPhase::Grid ? Point2{0.5 * (boxLo[0] + boxHi[0]), 0.5 * (boxLo[1] + boxHi[1])} : mEstimate);
  // A band is a statement about the whole ranges, so the fit of every run judges it (a window
  // inside a band may close about its own runs and leave the truth out).
  // With a cheap grid the runs at the scene's own settings lie about the estimate only: the
  // window's fit answers, contained or not (its region then runs to the window's edge).
  const bool windowOnly = mSettings.cheapGrid && mRounds > 0;
  if (mPhase == EPhase::Rounds && mRounds > 0 && (!whole.band || windowOnly)) {
    Point2 lo{}, hi{};
    for (int a = 0; a < 2; ++a) {
      const double half = cWindowSteps * mStep[a];
      lo[a] = std::max(boxLo[a], std::min(mEstimate[a] - half, boxHi[a] - 2.0 * half));
      hi[a] = std::min(boxHi[a], lo[a] + 2.0 * half);
    }
    const std::vector<SurfacePoint> points = PointsIn(lo, hi);
    const int k = static_cast<int>(mSettings.targets.size());
    const JointModel window(FitSurfaceAuto(points, QuadraticFrom(k)), mSettings.targets, lo, hi);
    if (window.Usable()) {
      const JointRegion r = window.Region(mSettings.lattice, mEstimate);
      // The window's fit holds inside the window only: it answers when its region ends inside it
      // (or at the ranges' own ends).
      bool contained = r.found;
      for (int a = 0; a < 2 && contained; ++a) {
        contained = (r.lo95Bounded[a] || lo[a] <= boxLo[a]) && (r.hi95Bounded[a] || hi[a] >= boxHi[a]);
      }
      if (contained || windowOnly) {
        return {r, window, "the runs within " + FormatG(cWindowSteps, 2) + " grid steps of the estimate",
                static_cast<int>(points.size())};
      }
    }
  }
  if (windowOnly) {
    // Too few runs at the scene's own settings about the estimate for a fit: the cheap grid's places
    // the next round, and answers nothing.
    const JointModel map = MapModel();
    return {map.Region(mSettings.lattice, mEstimate), map, cPlacementFit, map.Fit().runs};
  }
  return {whole, global, CheapAnswers() ? cPlacementFit : "every run", global.Fit().runs};
}

double JointSearch::WidthShare(const JointRegion& r) const {
  double worst = 0.0;
  for (int a = 0; a < 2; ++a) {
    if (!r.lo95Bounded[a] || !r.hi95Bounded[a]) return INFINITY;
    const double range = U(a, mSettings.hi[a]) - U(a, mSettings.lo[a]);
    worst = std::max(worst, 0.5 * (r.hi95[a] - r.lo95[a]) / (mSettings.toleranceShare * range));
  }
  return worst;
}

std::string JointSearch::Closest(const JointRegion& r) const {
  const Point2 v = FromU(r.estimate);
  std::string text = "the closest the fit comes is at (" + FormatG(v[0], 4) + ", " + FormatG(v[1], 4) + "), T = " +
                     Format("%.1f", r.statistic) + " against the 95% bound " + Format("%.1f", r.critical95) + ":";
  for (std::size_t i = 0; i < mSettings.targets.size() && i < r.predicted.size(); ++i) {
    text += " " + mSettings.targets[i].name + " " + FormatG(r.predicted[i], 5) + " for " + FormatG(mSettings.targets[i].value, 5);
  }
  return text;
}

std::vector<LackOfFit> JointSearch::LackOfFitOf(const JointModel& model) const {
  // The test needs the very runs of the fit: every run's, or the window's (its box).
  const bool whole = model.BoxLo() == U(mSettings.lo) && model.BoxHi() == U(mSettings.hi);
  const std::vector<SurfacePoint> points = whole ? PointsOf(mHistory, CheapAnswers()) : PointsIn(model.BoxLo(), model.BoxHi());
  std::vector<LackOfFit> tests;
  for (int i = 0; i < model.Fit().responses; ++i) tests.push_back(LackOfFitTest(points, model.Fit(), i));
  return tests;
}

bool JointSearch::Doubted(const std::vector<LackOfFit>& tests) const {
  const int k = static_cast<int>(tests.size());
  return std::any_of(tests.begin(), tests.end(), [&](const LackOfFit& t) { return t.tested && t.p < LackOfFitLevel(k); });
}

JointStep JointSearch::Fail(std::string error) const {
  JointStep step;
  step.kind = JointStep::EKind::Error;
  step.error = std::move(error);
  return step;
}

JointStep JointSearch::AfterGrid() {
  const RegionOfFit current = CurrentRegion();
  const JointModel& model = current.model;
  const JointRegion& r = current.region;
  if (!model.Usable()) {
    return Fail("the grid's " + std::to_string(model.Fit().runs) + " runs with every measurement cannot carry a fit of " +
                std::to_string(mSettings.targets.size()) + " measurements (too few runs, or runs broke)");
  }
  if (!r.found) return Fail("no point of the two ranges gives the targets together within the runs' scatter; " + Closest(r));
  mEstimate = r.estimate;
  mPhase = EPhase::Rounds;
  return Round();
}

JointStep JointSearch::Round() {
  if (mRounds > 0) {
    const RegionOfFit current = CurrentRegion();
    const JointRegion& r = current.region;
    const int fitRuns = current.fitRuns;
    if (!r.found) return Fail("after " + std::to_string(mRounds) + " rounds no point gives the targets together; " + Closest(r));
    mEstimate = r.estimate;
    const double share = WidthShare(r);
    if (mRounds >= mSettings.minRounds && current.fitOf != cPlacementFit) {
      if (r.band) {
        return AnswerRuns("the 95% region is a band across the ranges: these measurements do not fix both parameters", false,
                          current);
      }
      // The rounds the tolerance needs are planned once, from the scatter of the first rounds
      // (Stein's two-stage idea): a stop at the first narrow region would favour the draws whose
      // scatter came out low, and the regions would cover less than they say.
      // A region that still runs to one end of a range (not a band) has no width to plan from
      // yet: the rounds go on until it has one, or the budget ends.
      if (mPlannedRounds == 0 && std::isfinite(share)) {
        const double more = std::ceil((fitRuns * share * share - fitRuns) / cRoundRuns);
        mPlannedRounds = mRounds + static_cast<int>(std::clamp(more, 0.0, 1000.0));
      }
      if (mPlannedRounds > 0 && mRounds >= mPlannedRounds) {
        return share <= 1.0 ? AnswerRuns("the 95% region is within the tolerance", true, current)
                            : AnswerRuns("the planned rounds are done; the 95% region is " + Format("%.1f", share) +
                                             " x the tolerance",
                                         false, current);
      }
    }
    if (mSearchRuns + cRoundRuns > mSettings.maxRuns) {
      return AnswerRuns("the run budget (" + std::to_string(mSettings.maxRuns) + ") ended before the 95% region reached the tolerance",
                        share <= 1.0, current);
    }
  }
  JointStep step;
  step.phase = "round";
  const Point2 boxLo = U(mSettings.lo), boxHi = U(mSettings.hi);
  const Point2 offsets[cRoundRuns] = {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (const Point2& o : offsets) {
    Point2 u{};
    for (int a = 0; a < 2; ++a) {
      const double d = cRoundSteps * mStep[a];
      const double centre = std::clamp(mEstimate[a], boxLo[a] + d, boxHi[a] - d);
      u[a] = centre + o[a] * d;
    }
    step.runs.push_back({{SnapValue(FromU(0, u[0])), SnapValue(FromU(1, u[1]))}, mNextSeed++});
  }
  mSearchRuns += cRoundRuns;
  return step;
}

JointStep JointSearch::Stop(const std::string& reason) {
  if (mPhase == EPhase::Answer || mPhase == EPhase::Done) return {JointStep::EKind::Done, {}, "", ""};
  const RegionOfFit current = CurrentRegion();
  if (!current.region.found) return Fail(reason + "; no point gives the targets together yet");
  mEstimate = current.region.estimate;
  return AnswerRuns(reason, false, current);
}

JointStep JointSearch::AnswerRuns(std::string reason, bool converged, const RegionOfFit& current) {
  const JointModel& model = current.model;
  JointAnswer a;
  a.region = current.region;
  a.fitOf = current.fitOf;
  a.fitRuns = current.fitRuns;
  if (a.fitOf == cPlacementFit) {
    return Fail(reason + "; the runs at the scene's own settings about the estimate are too few for a fit, and the cheap "
                         "setting's runs only place them");
  }
  a.value = {SnapValue(FromU(0, a.region.estimate[0])), SnapValue(FromU(1, a.region.estimate[1]))};
  for (int k = 0; k < 2; ++k) {
    a.lo95[k] = FromU(k, a.region.lo95[k]), a.hi95[k] = FromU(k, a.region.hi95[k]);
    a.lo68[k] = FromU(k, a.region.lo68[k]), a.hi68[k] = FromU(k, a.region.hi68[k]);
  }
  a.converged = converged;
  a.stopReason = std::move(reason);
  a.fit = model.Fit();
  const SurfaceFit& fit = a.fit;
  const int k = fit.responses;
  a.meanSeeds = static_cast<int>(mSettings.seeds.size());
  const double h = fit.Leverage(a.region.estimate);
  const double t = StudentTTwoSided(0.95, fit.dof);
  a.correlation.assign(k, std::vector<double>(k, 0.0));
  for (int i = 0; i < k; ++i) {
    a.runSd.push_back(fit.Sd(i));
    for (int j = 0; j < k; ++j) a.correlation[i][j] = fit.covariance[i][j] / std::max(1e-300, fit.Sd(i) * fit.Sd(j));
    const double half = t * std::sqrt(fit.covariance[i][i] * (h + 1.0 / a.meanSeeds));
    a.meanLo.push_back(a.region.predicted[i] - half);
    a.meanHi.push_back(a.region.predicted[i] + half);
  }
  a.lackOfFit = LackOfFitOf(model);
  a.fitHolds = !Doubted(a.lackOfFit);
  mAnswer = a;
  mPhase = EPhase::Answer;
  JointStep step;
  step.phase = "answer";
  for (const std::uint64_t s : mSettings.seeds) step.runs.push_back({a.value, s});
  return step;
}

}  // namespace repose
