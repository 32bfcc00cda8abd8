#pragma once
/// report.md: the calibration for a reader, the answer first (its interval, its prediction and its
/// own runs), then every value run and what the runs cost.

#include <optional>
#include <string>
#include <vector>

#include "batch/batch_runner.h"
#include "calibrate/calibrate_options.h"
#include "calibrate/calibration_record.h"
#include "calibrate/cheap_fidelity.h"

namespace repose {

/// The text of report.md as the runs so far give it; `machine` names where they ran.
std::string CalibrationReport(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap,
                              const std::vector<CalibrationRunKey>& keys, const std::vector<CurveSearch>& curves,
                              const BatchState& state, const std::string& machine);

}  // namespace repose
