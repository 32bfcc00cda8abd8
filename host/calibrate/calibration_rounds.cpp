// The calibration's runs near the root (calibration_search.h, steps 2 and 3): the cheap level's
// location runs, then rounds at the scene's own settings until the 95% interval is within the
// tolerance or a budget ends.
//
// Why runs at the fitted root and not a bracketing method: one run's angle is a draw whose scatter
// (0.3 to 1 deg at full scale) is often larger than what the last digits of a parameter do, so a
// bracket of single runs chases the noise. A fit to every run near the root averages it, and its
// interval says when to stop. The full runs go about the root at +-delta, delta about 1.5 sigma of
// angle: the slope at the scene's own settings is then known from its own runs (a cheap level may
// have another slope), while the runs stay close enough for the window's curvature not to matter.

#include <algorithm>
#include <cmath>

#include "calibrate/calibration_search.h"
#include "stats/student_t.h"

namespace repose {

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
  std::optional<CalibrationAnswer> answer;
  if (std::optional<SearchStep> stop = StopOrPlan(model, mid, answer)) return *stop;
  ++mRounds;
  const auto [centre, slope] = RoundCentre(model, mid, answer);
  const double uMin = U(mSettings.lo), uMax = U(mSettings.hi);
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

// The stop goes by plans (Stein's two-stage idea, repeated): from the first interval with
// minFullRuns full runs, the runs the tolerance needs are planned from the scatter then (the width
// falls as one over the root of the runs; at most twice the runs a plan, at least one round more),
// and when they are made the interval is judged with that same scatter. That estimate came before
// the runs it judges, so the stop cannot pick a round whose scatter happened to come out low; the
// fit's coefficients take every run, and the scatter of all of them is reported beside it.
std::optional<SearchStep> CalibrationSearch::StopOrPlan(const ResponseModel& model, double mid, std::optional<CalibrationAnswer>& answer) {
  const ResponseFit& full = model.Fit(EFidelity::Full);
  const int seeds = static_cast<int>(mSettings.seeds.size());
  const std::optional<CalibrationAnswer> current = model.Answer(seeds, mid);
  answer = current;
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
  return std::nullopt;
}

// The centre of a round, in u, and the slope its spacing takes: the full fit's root when its slope
// is known to have the trend's sign, else the full runs' mean moved along the cheap (or trend)
// slope, else the cheap root.
std::pair<double, double> CalibrationSearch::RoundCentre(const ResponseModel& model, double mid,
                                                         const std::optional<CalibrationAnswer>& answer) const {
  const ResponseFit& full = model.Fit(EFidelity::Full);
  const ResponseFit& cheap = model.Fit(EFidelity::Cheap);
  // The trend of the response over the window (its sign is the grid's).
  const double trendSlope = [&] {
    if (cheap.degree > 0) return cheap.Slope(mid);
    if (full.degree > 0) return full.Slope(mid);
    return 1.0;
  }();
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
  return {std::clamp(centre, U(mSettings.lo), U(mSettings.hi)), slope};
}

}  // namespace repose
