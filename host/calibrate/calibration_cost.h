#pragma once
/// What a calibration's runs cost, and what a plain grid of full runs at the answer's resolution
/// would cost: calibration.json and report.md both say it.

#include <cstddef>
#include <vector>

#include "batch/batch_runner.h"
#include "calibrate/calibrate_options.h"
#include "calibrate/calibration_record.h"

namespace repose {

/// The totals of the runs done, and the size of a plain grid at the answer's resolution.
struct CalibrationCost {
  std::size_t runs = 0, cheapRuns = 0, fullRuns = 0;
  std::size_t reusedRuns = 0;  ///< taken from finished runs of the same scene: not in the sums
  double wallS = 0.0, cpuS = 0.0, sphereSteps = 0.0;
  double fullWallS = 0.0, fullSphereSteps = 0.0;  ///< sums over the full runs made
  std::size_t fullMade = 0;                       ///< full runs made (not reused)
  std::size_t gridValues = 0;                     ///< a plain grid's values at the answer's resolution (0: no answer)
};

CalibrationCost CostOf(const std::vector<CalibrationRunKey>& keys, const BatchState& state, const CalibrateOptions& o,
                       const std::vector<CurveSearch>& curves);

}  // namespace repose
