#pragma once
/// What a calibration holds as it goes, for its files: the runs planned, each search's values and
/// answer, and the readings of them that more than one of its files writes.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/calibrate_options.h"
#include "calibrate/calibration_search.h"

namespace repose {

/// One planned run of the calibration.
struct CalibrationRunKey {
  std::size_t curve = 0;  ///< which search: 0 for one parameter, the iso point for two
  double value = 0.0;     ///< of the first parameter
  EFidelity fidelity = EFidelity::Full;
  std::uint64_t seed = 0;
  std::string phase;      ///< "grid", "refine", "confirm"
};

/// One search: the whole calibration with one parameter, one point of the iso curve with two.
struct CurveSearch {
  std::optional<double> secondary;           ///< the second parameter's value, with two
  std::vector<CalibrationPoint> history;     ///< the values run so far
  std::optional<CalibrationAnswer> answer;
  std::string error;                         ///< why the search could not give the target
  double targetDeg = 0.0;
};

/// "cheap" or "full".
const char* FidelityName(EFidelity f);
/// Whether the search takes the parameter's range in log10 (LogScale of calibration_search.h).
bool SearchedInLog(const CalibrateParam& p);
/// The mean angle of the answer's own runs; NaN before they are made.
double OwnMean(const CalibrationAnswer& a);
/// The `repose run` command of the scene as calibrated: the user's overrides, then the value(s).
std::string AnswerCommand(const CalibrateOptions& o, const CalibrationAnswer& a, const std::optional<double>& secondary);

}  // namespace repose
