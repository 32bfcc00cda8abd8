#include "stats/lack_of_fit.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "stats/f_distribution.h"

namespace repose {

LackOfFit LackOfFitTest(const std::vector<SurfacePoint>& points, const SurfaceFit& fit, int response) {
  LackOfFit t;
  if (fit.degree == 0 || response < 0 || response >= fit.responses) return t;
  // Replicate groups: the same place exactly (a search makes replicates from the same value).
  std::map<std::array<double, 2>, std::vector<double>> groups;
  for (const SurfacePoint& p : points) groups[p.u].push_back(p.y[static_cast<std::size_t>(response)]);
  double ssPure = 0.0;
  for (const auto& [u, ys] : groups) {
    if (ys.size() < 2) continue;
    double mean = 0.0;
    for (const double y : ys) mean += y / static_cast<double>(ys.size());
    for (const double y : ys) ssPure += (y - mean) * (y - mean);
    t.dofPure += static_cast<double>(ys.size() - 1);
  }
  const double ssResidual = fit.covariance[response][response] * fit.dof;
  t.fitSd = fit.Sd(response);
  t.dofLackOfFit = fit.dof - t.dofPure;
  if (t.dofPure < 1.0 || t.dofLackOfFit < 1.0) return t;
  t.pureSd = std::sqrt(ssPure / t.dofPure);
  t.tested = true;
  const double lackOfFit = std::max(0.0, ssResidual - ssPure) / t.dofLackOfFit;
  if (ssPure <= 0.0) {
    // Replicates that agree to the last bit (a deterministic response): any misfit is a lack of fit.
    t.f = lackOfFit > 0.0 ? INFINITY : 0.0;
    t.p = lackOfFit > 0.0 ? 0.0 : 1.0;
    return t;
  }
  t.f = lackOfFit / (ssPure / t.dofPure);
  t.p = FUpperTail(t.f, t.dofLackOfFit, t.dofPure);
  return t;
}

}  // namespace repose
