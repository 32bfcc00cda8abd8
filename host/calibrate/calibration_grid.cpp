// The calibration's coarse grid judged with the scatter (calibration_search.h, step 1): a
// difference of two values' means is beyond the scatter when it exceeds the 95% t bound of a
// difference; with the scatter unknown (one run a value and no prior) every step against the trend
// is resolved by more seeds before it is judged. A grid that passes gives the bracket of the target
// that the later steps search in.

#include <algorithm>
#include <cmath>

#include "calibrate/calibration_search.h"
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

/// The grid's seed scatter and the t quantiles the judgements take.
struct CalibrationSearch::GridScatter {
  ScatterPrior scatter;
  bool known = false;  ///< whether the scatter has degrees of freedom
  double t = 0.0;      ///< 95%, two-sided
  double t99 = 0.0;    ///< 99%, for a step against the trend
  /// The bound of a difference of two values' means at the quantile q.
  double Bound(const CalibrationPoint& a, const CalibrationPoint& b, double q) const {
    return q * scatter.sd * std::sqrt(1.0 / a.anglesDeg.size() + 1.0 / b.anglesDeg.size());
  }
};

SearchStep CalibrationSearch::AfterGrid() {
  const std::vector<CalibrationPoint> grid = GridPoints();
  if (grid.size() < 2) return Fail("fewer than two values of the grid gave an angle (the others broke)");
  GridScatter s;
  s.scatter = WithinScatter(grid, mGridLevel == EFidelity::Full ? mSettings.priorFull : mSettings.priorCheap);
  s.known = s.scatter.dof > 0.0;
  // A step against the trend stops the calibration, so it is judged at 99% (a false stop costs a
  // user the whole search); the other judgements at 95%.
  s.t = s.known ? StudentTTwoSided(0.95, s.scatter.dof) : 0.0;
  s.t99 = s.known ? StudentTTwoSided(0.99, s.scatter.dof) : 0.0;
  if (std::optional<SearchStep> step = JudgeGridTrend(grid, s)) return *step;
  return BracketTarget(grid, s);
}

std::vector<CalibrationPoint> CalibrationSearch::GridPoints() const {
  std::vector<CalibrationPoint> grid;
  for (const double v : mGridValues) {
    CalibrationPoint g;
    g.value = v;
    for (std::size_t i = mKnown; i < mHistory.size(); ++i) {
      const SearchRun& r = mHistory[i];
      if (r.fidelity != mGridLevel || r.value != v || r.phase != "grid") continue;
      if (r.angleDeg) g.anglesDeg.push_back(*r.angleDeg);
    }
    if (!g.anglesDeg.empty()) grid.push_back(g);
  }
  return grid;
}

std::optional<SearchStep> CalibrationSearch::MoreGridSeeds(const std::vector<const CalibrationPoint*>& at) {
  std::vector<double> values;
  for (const CalibrationPoint* g : at)
    if (static_cast<int>(g->anglesDeg.size()) < mSettings.maxGridSeeds) values.push_back(g->value);
  if (values.empty()) return std::nullopt;
  return Evaluate(values, mGridLevel, 1, "grid");
}

std::optional<SearchStep> CalibrationSearch::JudgeGridTrend(const std::vector<CalibrationPoint>& grid, const GridScatter& s) {
  const double rise = grid.back().MeanDeg() - grid.front().MeanDeg();
  if (s.known && std::fabs(rise) <= s.Bound(grid.front(), grid.back(), s.t)) {
    if (auto step = MoreGridSeeds({&grid.front(), &grid.back()})) return *step;
    return Fail("the parameter moves the angle too little over its range: " + Format("%.2f", rise) +
                " deg from one end to the other, within the seed scatter (95% bound of a difference: " +
                Format("%.2f", s.Bound(grid.front(), grid.back(), s.t)) + " deg, one run's sd " + Format("%.2f", s.scatter.sd) + " deg)");
  }
  const double trend = rise > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    const double step = grid[i + 1].MeanDeg() - grid[i].MeanDeg();
    if (step * trend >= 0.0) continue;
    // Resolved by more seeds while the scatter is unknown or known too loosely to judge it
    // (fewer than 3 degrees of freedom), or while it exceeds the bound.
    const bool beyond = s.known && -step * trend > s.Bound(grid[i], grid[i + 1], s.t99);
    if (!s.known || s.scatter.dof < 3.0 || beyond) {
      if (auto more = MoreGridSeeds({&grid[i], &grid[i + 1]})) return *more;
      if (beyond) {
        return Fail("the angle is not monotonic in the parameter: its mean " + std::string(trend > 0 ? "falls" : "rises") +
                    " by " + Format("%.2f", std::fabs(step)) + " deg between " + FormatG(grid[i].value, 6) + " and " +
                    FormatG(grid[i + 1].value, 6) + " (" + std::to_string(grid[i].anglesDeg.size()) + " and " +
                    std::to_string(grid[i + 1].anglesDeg.size()) + " runs), beyond the 99% bound of the seed scatter (" +
                    Format("%.2f", s.Bound(grid[i], grid[i + 1], s.t99)) + " deg)");
      }
    }
  }
  return std::nullopt;
}

// The bracket: where the means cross the target; of several (the scatter), the one that holds the
// root of a line through all the grid's means, or is nearest it.
SearchStep CalibrationSearch::BracketTarget(const std::vector<CalibrationPoint>& grid, const GridScatter& s) {
  const double target = mSettings.targetDeg;
  std::vector<std::size_t> crossings;
  for (std::size_t i = 0; i + 1 < grid.size(); ++i)
    if ((grid[i].MeanDeg() - target) * (grid[i + 1].MeanDeg() - target) <= 0.0) crossings.push_back(i);
  if (crossings.empty()) {
    const CalibrationPoint& end = std::fabs(grid.front().MeanDeg() - target) < std::fabs(grid.back().MeanDeg() - target) ? grid.front() : grid.back();
    const double reach = s.known ? s.t * std::sqrt(s.scatter.sd * s.scatter.sd / end.anglesDeg.size() +
                                                   mSettings.targetSdDeg * mSettings.targetSdDeg)
                                 : INFINITY;
    if (std::fabs(end.MeanDeg() - target) <= reach) {
      if (auto step = MoreGridSeeds({&end})) return *step;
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

}  // namespace repose
