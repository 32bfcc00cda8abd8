// The calibration's root finding (calibration_search.h).
//
// Why Illinois false position: the angle is a smooth, monotonic function of the parameters we
// calibrate (over a sensible range), measured with noise (the seed scatter), and every evaluation
// is several full DEM runs. Bisection ignores the slope; the secant method may leave the bracket and
// then chase the noise; plain false position keeps the bracket but can stall with one end fixed.
// Illinois halves the weight of an end kept twice, which restores superlinear convergence and
// never leaves the bracket, so a noisy angle can only slow it down, not send it out of range. A
// Gaussian-process surrogate would spend fewer runs on a very curved response, but needs more
// points to fit than the handful a calibration affords, and its answer depends on a kernel choice.
//
// The stop rule: the bracket spans at most the band in angle (|g_below| + |g_above| <= 2 band),
// with band = max(tolerance, 2 SE of one seed mean): then every value in the bracket gives the target
// within the tolerance, or the seed scatter cannot tell them apart any more.
//
// The answer is not the last value run but the root of a line fitted to every point near it
// (Estimate): the last bracket's two ends can lie closer together than the seed scatter resolves,
// and then their slope is noise (the first full-scale round trip took its slope from two single
// runs 0.16 deg apart and reported an interval that missed the true value); and a confirmation
// that lands within the tolerance but off the target moves the root by its miss over the slope.

#include "calibrate/calibration_search.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/text_format.h"

namespace repose {

double CalibrationPoint::MeanDeg() const {
  if (anglesDeg.empty()) return NAN;
  return std::accumulate(anglesDeg.begin(), anglesDeg.end(), 0.0) / static_cast<double>(anglesDeg.size());
}

double CalibrationPoint::SdDeg() const {
  if (anglesDeg.size() < 2) return 0.0;
  const double mean = MeanDeg();
  double sum = 0.0;
  for (const double a : anglesDeg) sum += (a - mean) * (a - mean);
  return std::sqrt(sum / static_cast<double>(anglesDeg.size() - 1));
}

bool LogScale(const SearchSettings& s) { return s.lo > 0.0 && s.hi >= 10.0 * s.lo; }

double CalibrationSearch::Snap(double value) { return std::stod(FormatG(value, 6)); }

CalibrationSearch::CalibrationSearch(SearchSettings settings) : mSettings(settings) {}

double CalibrationSearch::U(double value) const { return LogScale(mSettings) ? std::log10(value) : value; }
double CalibrationSearch::FromU(double u) const { return LogScale(mSettings) ? std::pow(10.0, u) : u; }

SearchStep CalibrationSearch::Start() {
  SearchStep step;
  step.fidelity = mSettings.cheap ? EFidelity::Cheap : EFidelity::Full;
  step.phase = "grid";
  const int n = std::max(3, mSettings.gridPoints);
  const double a = U(mSettings.lo), b = U(mSettings.hi);
  for (int i = 0; i < n; ++i) step.values.push_back(Snap(FromU(a + (b - a) * i / (n - 1))));
  return step;
}

double CalibrationSearch::SdRun(EFidelity fidelity) const {
  double squares = 0.0, dof = 0.0;
  for (const CalibrationPoint& p : mHistory) {
    if (p.fidelity != fidelity || p.anglesDeg.empty()) continue;
    const double n = static_cast<double>(p.anglesDeg.size());
    squares += (n - 1.0) * p.SdDeg() * p.SdDeg();
    dof += n - 1.0;
  }
  return dof > 0.0 ? std::sqrt(squares / dof) : mSettings.knownSdDeg;
}

double CalibrationSearch::SeDeg(EFidelity fidelity) const {
  std::size_t seeds = 1;
  for (const CalibrationPoint& p : mHistory) {
    if (p.fidelity == fidelity) seeds = std::max(seeds, p.anglesDeg.size());
  }
  return SdRun(fidelity) / std::sqrt(static_cast<double>(seeds));
}

double CalibrationSearch::Band(EFidelity fidelity) const { return std::max(mSettings.toleranceDeg, 2.0 * SeDeg(fidelity)); }

double CalibrationSearch::PerUnit(double slopeU, double value) const {
  return LogScale(mSettings) ? slopeU / (value * std::log(10.0)) : slopeU;
}

double CalibrationSearch::Slope(const Bracket& b) const {
  return (b.above.MeanDeg() - b.below.MeanDeg()) / (U(b.above.value) - U(b.below.value));
}

std::string CalibrationSearch::Curve() const {
  std::vector<const CalibrationPoint*> points;
  for (const CalibrationPoint& p : mHistory) points.push_back(&p);
  std::stable_sort(points.begin(), points.end(), [](const auto* a, const auto* b) { return a->value < b->value; });
  std::string text;
  for (const CalibrationPoint* p : points) {
    text += (text.empty() ? "" : "; ") + FormatG(p->value, 6) + ": ";
    text += p->anglesDeg.empty() ? std::string("no angle") : Format("%.2f deg", p->MeanDeg());
    if (p->fidelity == EFidelity::Cheap) text += " (cheap)";
  }
  return text;
}

SearchStep CalibrationSearch::Fail(std::string error) const {
  SearchStep step;
  step.kind = SearchStep::EKind::Error;
  step.error = std::move(error) + ". The angle so far: " + Curve();
  return step;
}

SearchStep CalibrationSearch::Next(const std::vector<CalibrationPoint>& evaluated) {
  mHistory.insert(mHistory.end(), evaluated.begin(), evaluated.end());
  const double target = mSettings.targetDeg;
  switch (mPhase) {
    case EPhase::Grid: {
      std::vector<const CalibrationPoint*> usable;
      for (const CalibrationPoint& p : evaluated)
        if (!p.anglesDeg.empty()) usable.push_back(&p);
      if (usable.size() < 2) return Fail("fewer than two values of the grid gave an angle (the others broke)");
      const EFidelity level = evaluated.front().fidelity;
      const double seDiff = std::sqrt(2.0) * SeDeg(level);
      const double rise = usable.back()->MeanDeg() - usable.front()->MeanDeg();
      if (std::fabs(rise) <= 2.0 * seDiff) {
        return Fail("the parameter moves the angle too little over its range: " + Format("%.2f", rise) +
                    " deg from one end to the other, within the seed scatter (2 SE of a difference: " +
                    Format("%.2f", 2.0 * seDiff) + " deg)");
      }
      const double trend = rise > 0.0 ? 1.0 : -1.0;
      for (std::size_t i = 0; i + 1 < usable.size(); ++i) {
        const double step = usable[i + 1]->MeanDeg() - usable[i]->MeanDeg();
        if (step * trend < -2.0 * seDiff) {
          return Fail("the angle is not monotonic in the parameter: it " + std::string(trend > 0 ? "falls" : "rises") +
                      " by " + Format("%.2f", std::fabs(step)) + " deg between " + FormatG(usable[i]->value, 6) + " and " +
                      FormatG(usable[i + 1]->value, 6) + ", beyond the seed scatter, against the trend over the range");
        }
      }
      for (std::size_t i = 0; i + 1 < usable.size(); ++i) {
        const double ga = usable[i]->MeanDeg() - target, gb = usable[i + 1]->MeanDeg() - target;
        if (ga * gb > 0.0) continue;
        Bracket b;
        b.below = ga <= 0.0 && gb >= 0.0 ? *usable[i] : *usable[i + 1];
        b.above = ga <= 0.0 && gb >= 0.0 ? *usable[i + 1] : *usable[i];
        if (b.below.MeanDeg() > target) std::swap(b.below, b.above);
        mBracket = b;
        mGridCount = mHistory.size();
        mGridLoU = std::min(U(b.below.value), U(b.above.value));
        mGridHiU = std::max(U(b.below.value), U(b.above.value));
        mGridSlope = Slope(b);
        mPhase = EPhase::Refine;
        mLevel = level;
        return Refine(level, "refine");
      }
      double lo = INFINITY, hi = -INFINITY;
      for (const CalibrationPoint* p : usable) lo = std::min(lo, p->MeanDeg()), hi = std::max(hi, p->MeanDeg());
      return Fail("the target " + Format("%.2f", target) + " deg lies outside the angles over the range (" +
                  Format("%.2f", lo) + " to " + Format("%.2f", hi) + " deg): widen --range");
    }
    case EPhase::Refine: {
      const CalibrationPoint& p = evaluated.front();
      if (p.anglesDeg.empty()) return Fail("every run of the value " + FormatG(p.value, 6) + " broke");
      Bracket& b = *mBracket;
      if (p.MeanDeg() < target) {
        b.below = p, b.weightBelow = 1.0;
        if (b.keptSide == 1) b.weightAbove *= 0.5;
        b.keptSide = 1;
      } else {
        b.above = p, b.weightAbove = 1.0;
        if (b.keptSide == -1) b.weightBelow *= 0.5;
        b.keptSide = -1;
      }
      ++mRefinements;
      return Refine(mLevel, "refine");
    }
    case EPhase::Confirm:
    case EPhase::Secant: {
      const CalibrationPoint& p = evaluated.front();
      if (p.anglesDeg.empty()) return Fail("every run of the value " + FormatG(p.value, 6) + " at the scene's own settings broke");
      const CalibrationPoint& previous = mConfirm ? *mConfirm : p;
      const double g = p.MeanDeg() - target;
      if (mConfirm && (g > 0.0) != (previous.MeanDeg() - target > 0.0)) {
        // The two full-fidelity values bracket the target: Illinois again, at full fidelity.
        Bracket b;
        b.below = g < 0.0 ? p : previous;
        b.above = g < 0.0 ? previous : p;
        mBracket = b;
        mPhase = EPhase::Refine;
        mLevel = EFidelity::Full;
        mRefinements = 0;
        return Refine(EFidelity::Full, "refine");
      }
      if (std::fabs(g) <= Band(EFidelity::Full)) {
        CalibrationAnswer a;
        a.fidelity = EFidelity::Full;
        a.confirmed = true;
        a.converged = true;
        a.stopReason = "the cheap answer, run at the scene's own settings, gives the target within " +
                       Format("%.2f", Band(EFidelity::Full)) + " deg";
        Estimate(a);
        mAnswer = a;
        mPhase = EPhase::Done;
        SearchStep done;
        done.kind = SearchStep::EKind::Done;
        return done;
      }
      if (mSecants >= 3) {
        return Fail("at the scene's own settings the angle does not come within " + Format("%.2f", Band(EFidelity::Full)) +
                    " deg of the target after 3 secant steps from the cheap answer");
      }
      // A secant step: with the two full points once there are two, else the cheap slope.
      double slope = mCheapSlope;
      if (mConfirm && U(p.value) != U(previous.value)) {
        const double s = (p.MeanDeg() - previous.MeanDeg()) / (U(p.value) - U(previous.value));
        if (s * mCheapSlope > 0.0) slope = s;
      }
      const double u = std::clamp(U(p.value) - g / slope, U(mSettings.lo), U(mSettings.hi));
      const double next = Snap(FromU(u));
      if (next == p.value) {
        return Fail("at the scene's own settings the target lies beyond the range (the angle at " + FormatG(p.value, 6) +
                    " is " + Format("%.2f", p.MeanDeg()) + " deg): widen --range");
      }
      mConfirm = p;
      mPhase = EPhase::Secant;
      ++mSecants;
      SearchStep step;
      step.values = {next};
      step.fidelity = EFidelity::Full;
      step.phase = "confirm";
      return step;
    }
    case EPhase::Done:
      break;
  }
  SearchStep done;
  done.kind = SearchStep::EKind::Done;
  return done;
}

SearchStep CalibrationSearch::Refine(EFidelity fidelity, const std::string& phase) {
  const Bracket& b = *mBracket;
  const double gBelow = b.below.MeanDeg() - mSettings.targetDeg, gAbove = b.above.MeanDeg() - mSettings.targetDeg;
  const double band = Band(fidelity);
  if (std::fabs(gBelow) + std::fabs(gAbove) <= 2.0 * band) {
    return Finish(b, fidelity, true, "the bracket spans at most " + Format("%.2f", band) + " deg either side of the target");
  }
  if (mRefinements >= mSettings.maxRefinements) {
    return Finish(b, fidelity, false, "stopped after " + std::to_string(mRefinements) + " refinements");
  }
  const double ua = U(b.below.value), ub = U(b.above.value);
  const double wa = b.weightBelow * gBelow, wb = b.weightAbove * gAbove;
  double u = ua - wa * (ub - ua) / (wb - wa);
  // Keep off the ends: a value a hair from an end teaches nothing the end does not.
  const double lo = std::min(ua, ub), hi = std::max(ua, ub), margin = 0.05 * (hi - lo);
  u = std::clamp(u, lo + margin, hi - margin);
  const double value = Snap(FromU(u));
  if (value == b.below.value || value == b.above.value) {
    return Finish(b, fidelity, true, "the bracket is as narrow as 6 significant digits allow");
  }
  SearchStep step;
  step.values = {value};
  step.fidelity = fidelity;
  step.phase = phase;
  return step;
}

SearchStep CalibrationSearch::Finish(const Bracket& b, EFidelity fidelity, bool converged, std::string reason) {
  const double ua = U(b.below.value), ub = U(b.above.value);
  const double ga = b.below.MeanDeg() - mSettings.targetDeg, gb = b.above.MeanDeg() - mSettings.targetDeg;
  const double u = gb == ga ? 0.5 * (ua + ub) : ua - ga * (ub - ua) / (gb - ga);
  const double slope = Slope(b);
  if (fidelity == EFidelity::Cheap) {
    // Confirmation: the cheap answer at the scene's own settings.
    mCheapSlope = slope;
    mPhase = EPhase::Confirm;
    SearchStep step;
    step.values = {Snap(FromU(u))};
    step.fidelity = EFidelity::Full;
    step.phase = "confirm";
    return step;
  }
  CalibrationAnswer a;
  a.fidelity = EFidelity::Full;
  a.confirmed = std::min(std::fabs(ga), std::fabs(gb)) <= Band(EFidelity::Full);
  a.converged = converged;
  a.stopReason = std::move(reason);
  Estimate(a);
  mAnswer = a;
  mPhase = EPhase::Done;
  SearchStep done;
  done.kind = SearchStep::EKind::Done;
  return done;
}

// The line: one slope common to both fidelities, each with its own offset (a cheap setting may
// read high or low), fitted by least squares to the seed means, each weighted by its seeds, of
// the points in the grid's bracket of the target and of every point run after the grid (the
// refinements, the confirmation and its secant steps). The root: where the line through the full
// points' weighted mean crosses the target. Its standard error by the delta method, from the SE
// of that mean and of the slope; the interval is +-2 of them. A slope of the wrong sign or none
// (too few or too close points) falls back to the grid bracket's own secant.
void CalibrationSearch::Estimate(CalibrationAnswer& a) const {
  struct Sums {
    double w = 0.0, wu = 0.0, wy = 0.0;
  };
  Sums sums[2];
  std::vector<std::size_t> used;
  const double eps = 1e-12 * std::max(1.0, std::fabs(mGridHiU - mGridLoU));
  for (std::size_t i = 0; i < mHistory.size(); ++i) {
    const CalibrationPoint& p = mHistory[i];
    if (p.anglesDeg.empty()) continue;
    const double u = U(p.value);
    if (i < mGridCount && (u < mGridLoU - eps || u > mGridHiU + eps)) continue;
    Sums& s = sums[p.fidelity == EFidelity::Full ? 1 : 0];
    const double w = static_cast<double>(p.anglesDeg.size());
    s.w += w, s.wu += w * u, s.wy += w * p.MeanDeg();
    used.push_back(i);
  }
  double sxx = 0.0, sxy = 0.0;
  for (const std::size_t i : used) {
    const CalibrationPoint& p = mHistory[i];
    const Sums& s = sums[p.fidelity == EFidelity::Full ? 1 : 0];
    const double w = static_cast<double>(p.anglesDeg.size());
    const double du = U(p.value) - s.wu / s.w, dy = p.MeanDeg() - s.wy / s.w;
    sxx += w * du * du, sxy += w * du * dy;
  }
  double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  const bool fitted = slope != 0.0 && slope * mGridSlope > 0.0;
  if (!fitted) slope = mGridSlope;
  const Sums& full = sums[1];
  const double u0 = full.wu / full.w, y0 = full.wy / full.w;
  const double u = std::clamp(u0 + (mSettings.targetDeg - y0) / slope, U(mSettings.lo), U(mSettings.hi));
  // One run's scatter: the full runs' pooled sd, or what the caller knows when that is larger
  // (single cheap runs carry the slope and scatter at least as much).
  const double sdRun = SdRun(EFidelity::Full);
  const double sdSlope = std::max(sdRun, mSettings.knownSdDeg);
  const double seMean = sdRun / std::sqrt(full.w);
  const double seSlope = fitted && sxx > 0.0 ? sdSlope / std::sqrt(sxx) : 0.0;
  const double miss = mSettings.targetDeg - y0;
  const double seU = std::sqrt(seMean * seMean / (slope * slope) + miss * miss * seSlope * seSlope / std::pow(slope, 4.0));
  a.value = Snap(FromU(u));
  a.slopeDegPerUnit = PerUnit(slope, a.value);
  a.seDeg = SeDeg(EFidelity::Full);
  a.intervalLo = FromU(u - 2.0 * seU), a.intervalHi = FromU(u + 2.0 * seU);
  a.toleranceLo = FromU(u - mSettings.toleranceDeg / std::fabs(slope));
  a.toleranceHi = FromU(u + mSettings.toleranceDeg / std::fabs(slope));
  if (a.toleranceLo > a.toleranceHi) std::swap(a.toleranceLo, a.toleranceHi);
}

}  // namespace repose
