// The calibration's planning (calibration_search.h).
//
// Why runs at the fitted root and not a bracketing method: one run's angle is a draw whose scatter
// (0.3 to 1 deg at full scale) is often larger than what the last digits of a parameter do, so a
// bracket of single runs chases the noise. A fit to every run near the root averages it, and its
// interval says when to stop. The full runs go about the root at +-delta, delta about 1.5 sigma of
// angle: the slope at the scene's own settings is then known from its own runs (a cheap level may
// have another slope), while the runs stay close enough for the window's curvature not to matter.
//
// Seeds: the grid takes the seeds asked (a committed run of the same scene is then found and
// reused); every other run, and every repeat at a value, takes a seed no run of the search has had,
// so no two runs share a fill; the answer's own runs take the seeds asked again.

#include "calibrate/calibration_search.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/text_format.h"
#include "stats/student_t.h"

namespace repose {

namespace {

/// Scatter pooled within values that have several runs, with a prior.
ScatterPrior WithinScatter(const std::vector<CalibrationPoint>& values, ScatterPrior prior) {
  double squares = prior.dof * prior.sd * prior.sd, dof = prior.dof;
  for (const CalibrationPoint& g : values) {
    if (g.anglesDeg.size() < 2) continue;
    const double m = g.MeanDeg();
    for (const double a : g.anglesDeg) squares += (a - m) * (a - m);
    dof += static_cast<double>(g.anglesDeg.size()) - 1.0;
  }
  return {dof > 0.0 ? std::sqrt(squares / dof) : 0.0, dof};
}

}  // namespace

bool LogScale(const SearchSettings& s) { return s.lo > 0.0 && s.hi >= 10.0 * s.lo; }

double CalibrationSearch::Snap(double value) { return SnapValue(value); }

CalibrationSearch::CalibrationSearch(SearchSettings settings) : mSettings(std::move(settings)) {
  std::uint64_t top = 0;
  for (const std::uint64_t s : mSettings.seeds) top = std::max(top, s);
  mNextSeed = top + 1;
  mWindowLo = U(mSettings.lo), mWindowHi = U(mSettings.hi);
}

double CalibrationSearch::U(double value) const { return LogScale(mSettings) ? std::log10(value) : value; }
double CalibrationSearch::FromU(double u) const { return LogScale(mSettings) ? std::pow(10.0, u) : u; }

std::uint64_t CalibrationSearch::NewSeed() { return mNextSeed++; }

void CalibrationSearch::AddKnownRuns(const std::vector<SearchRun>& runs) {
  for (SearchRun r : runs) {
    r.phase = "known";
    mHistory.push_back(r);
  }
  mKnown = mHistory.size();
}

ResponseModel CalibrationSearch::Model() const {
  ModelSettings m;
  m.logScale = LogScale(mSettings);
  m.uMin = U(mSettings.lo), m.uMax = U(mSettings.hi);
  m.windowLo = mWindowLo, m.windowHi = mWindowHi;
  m.targetDeg = mSettings.targetDeg, m.targetSdDeg = mSettings.targetSdDeg;
  m.priorFull = mSettings.priorFull, m.priorCheap = mSettings.priorCheap;
  return ResponseModel(mHistory, m);
}

SearchStep CalibrationSearch::Evaluate(std::vector<double> values, EFidelity level, int seedsEach, std::string phase) {
  SearchStep step;
  step.fidelity = level;
  step.phase = std::move(phase);
  for (const double v : values) {
    for (int k = 0; k < seedsEach; ++k) {
      const bool asked = step.phase == "answer" || (step.phase == "grid" && mPhase == EPhase::Grid && mGridValues.empty());
      const std::uint64_t seed = asked ? mSettings.seeds[static_cast<std::size_t>(k) % mSettings.seeds.size()] : NewSeed();
      step.runs.push_back({Snap(v), seed});
    }
  }
  if (step.phase != "answer") mSearchRuns += static_cast<int>(step.runs.size());
  return step;
}

SearchStep CalibrationSearch::Start() {
  mGridLevel = mSettings.cheap ? EFidelity::Cheap : EFidelity::Full;
  const int n = std::max(3, mSettings.gridPoints);
  const double a = U(mSettings.lo), b = U(mSettings.hi);
  std::vector<double> values;
  for (int i = 0; i < n; ++i) values.push_back(Snap(FromU(a + (b - a) * i / (n - 1))));
  const int seeds = std::min<int>(mSettings.gridSeeds, static_cast<int>(mSettings.seeds.size()));
  SearchStep step = Evaluate(values, mGridLevel, std::max(1, seeds), "grid");
  mGridValues = values;
  return step;
}

std::string CalibrationSearch::Curve() const {
  std::vector<CalibrationPoint> points = GroupRuns(mHistory);
  std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
  std::string text;
  for (const CalibrationPoint& p : points) {
    text += (text.empty() ? "" : "; ") + FormatG(p.value, 6) + ": ";
    text += p.anglesDeg.empty() ? std::string("no angle") : Format("%.2f deg", p.MeanDeg());
    if (p.anglesDeg.size() > 1) text += " (" + std::to_string(p.anglesDeg.size()) + " runs)";
    if (p.fidelity == EFidelity::Cheap) text += " (cheap)";
  }
  return text;
}

SearchStep CalibrationSearch::Fail(std::string error) const {
  SearchStep step;
  step.kind = SearchStep::EKind::Error;
  step.error = std::move(error) + ". The angle so far: " + Curve();
  return step;
}

SearchStep CalibrationSearch::Next(const std::vector<SearchRun>& made) {
  for (const SearchRun& r : made) {
    // A known run of the very same scene is this run: it counts once.
    const auto same = std::find_if(mHistory.begin(), mHistory.begin() + static_cast<std::ptrdiff_t>(mKnown), [&](const SearchRun& k) {
      return k.value == r.value && k.fidelity == r.fidelity && k.seed == r.seed;
    });
    if (same != mHistory.begin() + static_cast<std::ptrdiff_t>(mKnown)) mHistory.erase(same), --mKnown;
    mHistory.push_back(r);
  }
  switch (mPhase) {
    case EPhase::Grid: return AfterGrid();
    case EPhase::Locate: return Locate();
    case EPhase::Rounds: return Round();
    case EPhase::Answer: {
      for (const SearchRun& r : made) {
        if (r.angleDeg) mAnswer->ownAnglesDeg.push_back(*r.angleDeg);
        else ++mAnswer->ownBroke;
      }
      mPhase = EPhase::Done;
      break;
    }
    case EPhase::Done: break;
  }
  SearchStep done;
  done.kind = SearchStep::EKind::Done;
  return done;
}

// The grid judged with the scatter: a difference of two values' means is beyond the scatter
// when it exceeds the 95% t bound of a difference; with the scatter unknown (one run a value and
// no prior) every step against the trend is resolved by more seeds before it is judged.
SearchStep CalibrationSearch::AfterGrid() {
  std::vector<CalibrationPoint> grid;
  int broke = 0;
  for (const double v : mGridValues) {
    CalibrationPoint g;
    g.value = v;
    for (std::size_t i = mKnown; i < mHistory.size(); ++i) {
      const SearchRun& r = mHistory[i];
      if (r.fidelity != mGridLevel || r.value != v || r.phase != "grid") continue;
      if (r.angleDeg) g.anglesDeg.push_back(*r.angleDeg);
      else ++broke;
    }
    if (!g.anglesDeg.empty()) grid.push_back(g);
  }
  if (grid.size() < 2) return Fail("fewer than two values of the grid gave an angle (the others broke)");
  const ScatterPrior scatter = WithinScatter(grid, mGridLevel == EFidelity::Full ? mSettings.priorFull : mSettings.priorCheap);
  const bool known = scatter.dof > 0.0;
  // A step against the trend stops the calibration, so it is judged at 99% (a false stop costs a
  // user the whole search); the other judgements at 95%.
  const double t = known ? StudentTTwoSided(0.95, scatter.dof) : 0.0;
  const double t99 = known ? StudentTTwoSided(0.99, scatter.dof) : 0.0;
  const auto bound = [&](const CalibrationPoint& a, const CalibrationPoint& b, double q) {
    return q * scatter.sd * std::sqrt(1.0 / a.anglesDeg.size() + 1.0 / b.anglesDeg.size());
  };
  const auto more = [&](std::vector<const CalibrationPoint*> at) -> std::optional<SearchStep> {
    std::vector<double> values;
    for (const CalibrationPoint* g : at)
      if (static_cast<int>(g->anglesDeg.size()) < mSettings.maxGridSeeds) values.push_back(g->value);
    if (values.empty()) return std::nullopt;
    return Evaluate(values, mGridLevel, 1, "grid");
  };
  const double target = mSettings.targetDeg;
  const double rise = grid.back().MeanDeg() - grid.front().MeanDeg();
  if (known && std::fabs(rise) <= bound(grid.front(), grid.back(), t)) {
    if (auto step = more({&grid.front(), &grid.back()})) return *step;
    return Fail("the parameter moves the angle too little over its range: " + Format("%.2f", rise) +
                " deg from one end to the other, within the seed scatter (95% bound of a difference: " +
                Format("%.2f", bound(grid.front(), grid.back(), t)) + " deg, one run's sd " + Format("%.2f", scatter.sd) + " deg)");
  }
  const double trend = rise > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    const double step = grid[i + 1].MeanDeg() - grid[i].MeanDeg();
    if (step * trend >= 0.0) continue;
    // Resolved by more seeds while the scatter is unknown or known too loosely to judge it
    // (fewer than 3 degrees of freedom), or while it exceeds the bound.
    const bool beyond = known && -step * trend > bound(grid[i], grid[i + 1], t99);
    if (!known || scatter.dof < 3.0 || beyond) {
      if (auto more_ = more({&grid[i], &grid[i + 1]})) return *more_;
      if (beyond) {
        return Fail("the angle is not monotonic in the parameter: its mean " + std::string(trend > 0 ? "falls" : "rises") +
                    " by " + Format("%.2f", std::fabs(step)) + " deg between " + FormatG(grid[i].value, 6) + " and " +
                    FormatG(grid[i + 1].value, 6) + " (" + std::to_string(grid[i].anglesDeg.size()) + " and " +
                    std::to_string(grid[i + 1].anglesDeg.size()) + " runs), beyond the 99% bound of the seed scatter (" +
                    Format("%.2f", bound(grid[i], grid[i + 1], t99)) + " deg)");
      }
    }
  }
  // The bracket: where the means cross the target; of several (the scatter), the one that holds
  // the root of a line through all the grid's means, or is nearest it.
  std::vector<std::size_t> crossings;
  for (std::size_t i = 0; i + 1 < grid.size(); ++i)
    if ((grid[i].MeanDeg() - target) * (grid[i + 1].MeanDeg() - target) <= 0.0) crossings.push_back(i);
  if (crossings.empty()) {
    const CalibrationPoint& end = std::fabs(grid.front().MeanDeg() - target) < std::fabs(grid.back().MeanDeg() - target) ? grid.front() : grid.back();
    const double reach = known ? t * std::sqrt(scatter.sd * scatter.sd / end.anglesDeg.size() +
                                               mSettings.targetSdDeg * mSettings.targetSdDeg)
                               : INFINITY;
    if (std::fabs(end.MeanDeg() - target) <= reach) {
      if (auto step = more({&end})) return *step;
    }
    double lo = INFINITY, hi = -INFINITY;
    for (const CalibrationPoint& g : grid) lo = std::min(lo, g.MeanDeg()), hi = std::max(hi, g.MeanDeg());
    return Fail("the target " + Format("%.2f", target) + " deg lies outside the angles over the range (" + Format("%.2f", lo) +
                " to " + Format("%.2f", hi) + " deg): widen --range");
  }
  std::size_t chosen = crossings.front();
  if (crossings.size() > 1) {
    std::vector<std::pair<double, double>> means;
    for (const CalibrationPoint& g : grid)
      for (const double a : g.anglesDeg) means.emplace_back(U(g.value), a);
    const ResponseFit line = FitResponse(means, {}, 1 << 30);
    const double root = line.Slope(0.0) != 0.0 ? line.centre + line.scale * (target - line.coef[0]) / line.coef[1] : 0.0;
    double best = INFINITY;
    for (const std::size_t i : crossings) {
      const double a = U(grid[i].value), b = U(grid[i + 1].value);
      const double distance = root < a ? a - root : (root > b ? root - b : 0.0);
      if (distance < best) best = distance, chosen = i;
    }
  }
  mWindowLo = U(grid[chosen].value), mWindowHi = U(grid[chosen + 1].value);
  if (mSettings.cheap) {
    mPhase = EPhase::Locate;
    return Locate();
  }
  mPhase = EPhase::Rounds;
  return Round();
}

bool CalibrationSearch::ToleranceMet(const CalibrationAnswer& a) const {
  if (!a.lo95Bounded || !a.hi95Bounded) return false;
  if (mSettings.toleranceDeg > 0.0 && a.halfWidthDeg > mSettings.toleranceDeg) return false;
  if (mSettings.toleranceValue > 0.0 && a.halfWidthValue > mSettings.toleranceValue) return false;
  return true;
}

// At the cheap level: a run at the cheap fit's root until its 95% interval is within the
// tolerance, in angle. It places the full rounds; the answer does not rest on it.
SearchStep CalibrationSearch::Locate() {
  const ResponseModel model = Model();
  const double mid = 0.5 * (mWindowLo + mWindowHi);
  const RootInterval r = model.Root(EFidelity::Cheap, 0.95, mid);
  const ResponseFit& fit = model.Fit(EFidelity::Cheap);
  if (r.found && r.loBounded && r.hiBounded) {
    const double slope = std::fabs(fit.Slope(r.root));
    const double halfDeg = 0.5 * slope * (r.hi - r.lo);
    const double tolDeg = mSettings.toleranceDeg > 0.0 ? mSettings.toleranceDeg
                                                       : mSettings.toleranceValue * slope / std::fabs(FromU(r.hi) - FromU(r.lo)) * (r.hi - r.lo);
    if (halfDeg <= tolDeg) {
      mPhase = EPhase::Rounds;
      return Round();
    }
  }
  if (mLocateRuns >= mSettings.maxLocateRuns || 2 * mSearchRuns >= mSettings.maxRuns) {  // half the budget for full runs
    mPhase = EPhase::Rounds;
    return Round();
  }
  ++mLocateRuns;
  double u = fit.degree > 0 ? r.root : mid;
  if (!(fit.degree > 0) || u <= mWindowLo || u >= mWindowHi) {
    // No usable fit yet: the bracket's secant root.
    const double ya = fit.degree > 0 ? fit.Predict(mWindowLo) : mSettings.targetDeg;
    const double yb = fit.degree > 0 ? fit.Predict(mWindowHi) : mSettings.targetDeg;
    u = ya != yb ? mWindowLo + (mSettings.targetDeg - ya) * (mWindowHi - mWindowLo) / (yb - ya) : mid;
    const double margin = 0.05 * (mWindowHi - mWindowLo);
    u = std::clamp(u, mWindowLo + margin, mWindowHi - margin);
  }
  return Evaluate({FromU(u)}, EFidelity::Cheap, std::max(1, mSettings.gridSeeds), "locate");
}

// A round at the scene's own settings: as many runs as seeds asked, at new seeds, about the best
// guess of the full root.
SearchStep CalibrationSearch::Round() {
  const ResponseModel model = Model();
  const ResponseFit& full = model.Fit(EFidelity::Full);
  const ResponseFit& cheap = model.Fit(EFidelity::Cheap);
  const double mid = 0.5 * (mWindowLo + mWindowHi);
  const int seeds = static_cast<int>(mSettings.seeds.size());
  // The stop goes by plans (Stein's two-stage idea, repeated): from the first interval with
  // minFullRuns full runs, the runs the tolerance needs are planned from the scatter then (the
  // width falls as one over the root of the runs; at most twice the runs a plan, at least one
  // round more), and when they are made the interval is judged with that same scatter. That
  // estimate came before the runs it judges, so the stop cannot pick a round whose scatter
  // happened to come out low; the fit's coefficients take every run, and the scatter of all of
  // them is reported beside it.
  const std::optional<CalibrationAnswer> current = model.Answer(seeds, mid);
  std::optional<CalibrationAnswer> answer = current;
  if (mPlanScatter) answer = model.Answer(seeds, mid, &*mPlanScatter);
  if (mPlanScatter && answer && full.runs >= mPlannedFullRuns && ToleranceMet(*answer)) {
    return AnswerRuns("the 95% interval is within the tolerance", true, true);
  }
  if (current && full.runs >= mSettings.minFullRuns && full.runs >= mPlannedFullRuns && full.dof > 0.0) {
    double ratio = 1.0;
    if (current->lo95Bounded && current->hi95Bounded) {
      if (mSettings.toleranceDeg > 0.0) ratio = std::max(ratio, current->halfWidthDeg / mSettings.toleranceDeg);
      if (mSettings.toleranceValue > 0.0) ratio = std::max(ratio, current->halfWidthValue / mSettings.toleranceValue);
    } else {
      ratio = 2.0;
    }
    mPlannedFullRuns = std::max(full.runs + seeds, static_cast<int>(std::ceil(full.runs * std::min(ratio * ratio, 2.0))));
    mPlanScatter = ScatterPrior{full.sd, full.dof};
  }
  if (mSearchRuns >= mSettings.maxRuns) {
    return AnswerRuns("the run budget (" + std::to_string(mSettings.maxRuns) + " runs) ended before the 95% interval reached the tolerance",
                      false, false);
  }
  ++mRounds;
  // The trend of the response over the window (its sign is the grid's).
  const double trendSlope = [&] {
    if (cheap.degree > 0) return cheap.Slope(mid);
    if (full.degree > 0) return full.Slope(mid);
    return 1.0;
  }();
  // The centre: the full fit's root when its slope is known to have the trend's sign, else the
  // full runs' mean moved along the cheap (or trend) slope, else the cheap root.
  double centre = mid;
  double slope = trendSlope;
  const bool fullSlopeKnown = [&] {
    if (full.degree == 0 || full.dof <= 0.0) return false;
    const double s = full.Slope(full.centre);
    const double se = std::sqrt(full.xtxInv[1][1]) * full.sd / full.scale;
    return s * trendSlope > 0.0 && std::fabs(s) > StudentTTwoSided(0.95, full.dof) * se;
  }();
  if (fullSlopeKnown && answer) {
    centre = model.U(answer->value);
    slope = full.Slope(centre);
  } else if (full.runs > 0) {
    double su = 0.0, sy = 0.0;
    int n = 0;
    for (const SearchRun& r : mHistory) {
      if (r.fidelity != EFidelity::Full || !r.angleDeg || (r.phase != "round" && r.phase != "locate")) continue;
      su += U(r.value), sy += *r.angleDeg, ++n;
    }
    if (n > 0 && trendSlope != 0.0) centre = su / n + (mSettings.targetDeg - sy / n) / trendSlope;
    else if (full.degree > 0) centre = model.Root(EFidelity::Full, 0.95, mid).root;
  } else if (cheap.degree > 0) {
    centre = model.Root(EFidelity::Cheap, 0.95, mid).root;
  }
  const double uMin = U(mSettings.lo), uMax = U(mSettings.hi);
  centre = std::clamp(centre, uMin, uMax);
  const double sigma = full.dof > 0.0 ? full.sd
                       : mSettings.priorFull.dof > 0.0 ? mSettings.priorFull.sd
                       : cheap.dof > 0.0 ? cheap.sd
                       : std::max(mSettings.toleranceDeg, 0.25);
  const double spacing = (uMax - uMin) / std::max(2, mSettings.gridPoints - 1);
  const double delta = std::clamp(1.5 * sigma / std::max(std::fabs(slope), 1e-300), 1e-4 * (uMax - uMin), 0.5 * spacing);
  const int n = static_cast<int>(mSettings.seeds.size());
  std::vector<double> values;
  for (int k = 0; k < n; ++k) {
    double offset = 0.0;
    if (n % 2 == 0 || k > 0) {
      const int pair = n % 2 == 0 ? k : k - 1;
      offset = (pair % 2 == 0 ? -1.0 : 1.0) * delta;
      if (n == 1) offset = (mRounds % 2 == 0 ? 1.0 : -1.0) * delta;
    }
    values.push_back(FromU(std::clamp(centre + offset, uMin, uMax)));
  }
  return Evaluate(values, EFidelity::Full, 1, "round");
}

SearchStep CalibrationSearch::AnswerRuns(std::string reason, bool converged, bool planScatter) {
  const ResponseModel model = Model();
  const ScatterPrior* scatter = planScatter && mPlanScatter ? &*mPlanScatter : nullptr;
  std::optional<CalibrationAnswer> answer =
      model.Answer(static_cast<int>(mSettings.seeds.size()), 0.5 * (mWindowLo + mWindowHi), scatter);
  if (!answer) {
    return Fail("the runs at the scene's own settings give no value for the target (" + reason +
                "): their fit has no root in the range that the scatter allows");
  }
  answer->converged = converged;
  answer->stopReason = std::move(reason);
  mAnswer = answer;
  mPhase = EPhase::Answer;
  return Evaluate({answer->value}, EFidelity::Full, static_cast<int>(mSettings.seeds.size()), "answer");
}

SearchStep CalibrationSearch::Stop(const std::string& reason) {
  if (mPhase == EPhase::Grid) return Fail("stopped (" + reason + ") before the grid bracketed the target");
  if (mPhase == EPhase::Answer || mPhase == EPhase::Done) {
    SearchStep done;
    done.kind = SearchStep::EKind::Done;
    return done;
  }
  return AnswerRuns(reason, false, false);
}

}  // namespace repose
