#pragma once
/// The calibration's pictures: curve.svg (every run's angle against the parameter, the target band
/// and the answer) and, with two parameters, iso.svg (the values that give the target angle).

#include <string>
#include <vector>

#include "calibrate/calibrate_options.h"
#include "calibrate/calibration_record.h"

namespace repose {

std::string CurveSvg(const CalibrateOptions& o, const std::vector<CurveSearch>& curves);
std::string IsoSvg(const CalibrateOptions& o, const std::vector<CurveSearch>& curves);

}  // namespace repose
