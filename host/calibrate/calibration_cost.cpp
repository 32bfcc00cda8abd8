#include "calibrate/calibration_cost.h"

#include <cmath>

namespace repose {

CalibrationCost CostOf(const std::vector<CalibrationRunKey>& keys, const BatchState& state, const CalibrateOptions& o,
                       const std::vector<CurveSearch>& curves) {
  CalibrationCost c;
  for (std::size_t i = 0; i < keys.size() && i < state.results.size(); ++i) {
    if (!state.results[i]) continue;
    const CaseResult& r = *state.results[i];
    ++c.runs;
    (keys[i].fidelity == EFidelity::Cheap ? c.cheapRuns : c.fullRuns)++;
    if (r.reusedFrom) {
      ++c.reusedRuns;
      continue;
    }
    c.wallS += r.wallSeconds.value_or(0.0);
    c.cpuS += r.cpuSeconds.value_or(0.0);
    c.sphereSteps += r.sphereSteps;
    if (keys[i].fidelity == EFidelity::Full) {
      c.fullWallS += r.wallSeconds.value_or(0.0), c.fullSphereSteps += r.sphereSteps;
      ++c.fullMade;
    }
  }
  // The grid a user would run without the search: spaced at the width of the answer's interval
  // (in the search's coordinate), every value at every seed, at the scene's own settings.
  const CalibrateParam& p = o.params[0];
  const auto u = [&](double v) { return SearchedInLog(p) ? std::log10(v) : v; };
  for (const CurveSearch& curve : curves) {
    if (!curve.answer) continue;
    const double width = std::fabs(u(curve.answer->hi95) - u(curve.answer->lo95));
    if (!(width > 0.0)) continue;
    c.gridValues += static_cast<std::size_t>(std::ceil((u(p.hi) - u(p.lo)) / width)) + 1;
  }
  return c;
}

}  // namespace repose
