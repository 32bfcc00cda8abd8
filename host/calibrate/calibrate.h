#pragma once
/// `repose calibrate`: the value of a scene parameter that gives a measured angle of repose, with its
/// interval. Runs the repose test where calibration_search.h asks (a value, a level and a seed a
/// run), each run a `repose run` child on one thread through the batch engine,
/// and writes DIR/calibration.json, calibrated.toml, curve.svg and report.md after every run.
/// With a second parameter it traces the iso-angle curve: the first parameter calibrated at each
/// value of a grid of the second. Resumable and parallel exactly like `repose sweep`.

#include "calibrate/calibrate_options.h"

namespace repose {

/// Runs the calibration and writes its files. Throws InputError for bad input (before any run) and
/// when the parameter cannot give the target (after writing the files, which show the curve).
/// Returns the exit code: 0, 3 when a run could not be made, 128 + signal when stopped.
int RunCalibrate(const CalibrateOptions& options);

}  // namespace repose
