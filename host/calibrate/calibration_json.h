#pragma once
/// calibration.json: the calibration's settings, each search's values and answer, every run and
/// the cost, for a program to read.

#include <optional>
#include <string>
#include <vector>

#include "batch/batch_runner.h"
#include "calibrate/calibrate_options.h"
#include "calibrate/calibration_record.h"
#include "calibrate/cheap_fidelity.h"

namespace repose {

/// The text of calibration.json as the runs so far give it; `machine` names where they ran.
std::string CalibrationJson(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap,
                            const std::vector<CalibrationRunKey>& keys, const std::vector<CurveSearch>& curves,
                            const BatchState& state, const std::string& machine);

}  // namespace repose
