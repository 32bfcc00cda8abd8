#include "calibrate/response_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/text_format.h"
#include "stats/student_t.h"

namespace repose {

double SnapValue(double value) { return std::stod(FormatG(value, 6)); }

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

std::vector<CalibrationPoint> GroupRuns(const std::vector<SearchRun>& runs) {
  std::vector<CalibrationPoint> points;
  for (const SearchRun& r : runs) {
    auto p = std::find_if(points.begin(), points.end(),
                          [&](const CalibrationPoint& q) { return q.value == r.value && q.fidelity == r.fidelity; });
    if (p == points.end()) {
      points.push_back({r.value, r.fidelity, {}, 0, r.phase});
      p = points.end() - 1;
    }
    if (r.angleDeg) p->anglesDeg.push_back(*r.angleDeg);
    else ++p->brokeRuns;
  }
  return points;
}

ResponseModel::ResponseModel(const std::vector<SearchRun>& runs, const ModelSettings& settings) : mSettings(settings) {
  // The runs placed near the root (locate, round) always count; a grid or known run counts inside
  // the window only, and only while a level has fewer than `placedOnly` placed runs: the grid's
  // values lie where the response may bend, and once enough runs sit near the root a line there
  // needs no far point.
  const double eps = 1e-9 * std::max(1.0, std::fabs(settings.windowHi - settings.windowLo));
  const auto collect = [&](EFidelity level) {
    std::vector<std::pair<double, double>> placed, near;
    for (const SearchRun& r : runs) {
      if (!r.angleDeg || r.fidelity != level || r.phase == "answer") continue;
      const double u = U(r.value);
      if (r.phase == "locate" || r.phase == "round") placed.emplace_back(u, *r.angleDeg);
      else if (u >= settings.windowLo - eps && u <= settings.windowHi + eps) near.emplace_back(u, *r.angleDeg);
    }
    if (static_cast<int>(placed.size()) < settings.placedOnly) placed.insert(placed.end(), near.begin(), near.end());
    return placed;
  };
  // A parabola that never reaches the target in the range (a bend the scatter made) gives way to
  // the line.
  const auto fit = [&](EFidelity level, ScatterPrior prior) {
    const std::vector<std::pair<double, double>> uy = collect(level);
    ResponseFit f = FitResponse(uy, prior);
    const double near = 0.5 * (settings.windowLo + settings.windowHi);
    if (f.degree == 2 && !InvertResponse(f, settings.targetDeg, settings.targetSdDeg, 0.95, settings.uMin, settings.uMax, near).found) {
      f = FitPolynomial(uy, prior, 1);
    }
    return f;
  };
  mFull = fit(EFidelity::Full, settings.priorFull);
  mCheap = fit(EFidelity::Cheap, settings.priorCheap);
}

double ResponseModel::U(double value) const { return mSettings.logScale ? std::log10(value) : value; }
double ResponseModel::FromU(double u) const { return mSettings.logScale ? std::pow(10.0, u) : u; }

RootInterval ResponseModel::Root(EFidelity fidelity, double level, double nearU) const {
  return InvertResponse(Fit(fidelity), mSettings.targetDeg, mSettings.targetSdDeg, level, mSettings.uMin, mSettings.uMax, nearU);
}

std::optional<CalibrationAnswer> ResponseModel::Answer(int meanSeeds, double nearU, const ScatterPrior* scatter) const {
  ResponseFit f = mFull;
  if (scatter) f.sd = scatter->sd, f.dof = scatter->dof;
  const double target = mSettings.targetDeg, targetSd = mSettings.targetSdDeg;
  const RootInterval r95 = InvertResponse(f, target, targetSd, 0.95, mSettings.uMin, mSettings.uMax, nearU);
  if (!r95.found) return std::nullopt;
  const RootInterval r68 = InvertResponse(f, target, targetSd, 0.68, mSettings.uMin, mSettings.uMax, r95.root);
  CalibrationAnswer a;
  const double u = r95.root;
  a.value = SnapValue(FromU(u));
  a.lo95 = FromU(r95.lo), a.hi95 = FromU(r95.hi);
  a.lo95Bounded = r95.loBounded, a.hi95Bounded = r95.hiBounded;
  a.lo68 = r68.found ? FromU(r68.lo) : a.value, a.hi68 = r68.found ? FromU(r68.hi) : a.value;
  const double slopeU = f.Slope(u);
  a.slopeDegPerUnit = mSettings.logScale ? slopeU / (FromU(u) * std::log(10.0)) : slopeU;
  a.halfWidthValue = 0.5 * (a.hi95 - a.lo95);
  a.sdRunDeg = f.sd, a.dof = f.dof, a.fullRuns = f.runs, a.degree = f.degree;
  a.sdAllRunsDeg = mFull.sd, a.dofAllRuns = mFull.dof;
  a.predictedDeg = f.Predict(u);
  const double t = StudentTTwoSided(0.95, f.dof), varFit = f.VarPredict(u), var1 = f.sd * f.sd;
  // In angle: the 95% half-width of the fitted angle at the answer (with the lab value's own
  // uncertainty), the interval of the value seen through the response. Unlike the value's
  // interval it does not lean on the slope's estimate, so a stop on it does not favour runs
  // whose slope came out steep.
  a.halfWidthDeg = t * std::sqrt(varFit + targetSd * targetSd);
  a.oneRunLo = a.predictedDeg - t * std::sqrt(varFit + var1);
  a.oneRunHi = a.predictedDeg + t * std::sqrt(varFit + var1);
  a.meanSeeds = std::max(1, meanSeeds);
  a.meanLo = a.predictedDeg - t * std::sqrt(varFit + var1 / a.meanSeeds);
  a.meanHi = a.predictedDeg + t * std::sqrt(varFit + var1 / a.meanSeeds);
  if (mCheap.degree > 0 && mCheap.dof > 0.0) {
    a.cheapOffsetDeg = mCheap.Predict(u) - a.predictedDeg;
    a.cheapOffsetSeDeg = std::sqrt(mCheap.VarPredict(u) + varFit);
  }
  return a;
}

}  // namespace repose
