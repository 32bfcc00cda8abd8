#pragma once
/// `repose calibrate` with several targets: two scene parameters from two or more measurements of
/// the same test (any result.json reports: the angle, the poured bulk density, the pile's height),
/// with their joint 95% region. Runs the repose test where joint_search.h asks, each run a
/// `repose run` child on one thread through the batch engine, and writes DIR/calibration.json,
/// calibrated.toml, region.svg, maps.svg and report.md after every run (joint_outputs.h).
/// Resumable and parallel like every batch command; --reuse takes finished runs of the same scene
/// at any values of the two parameters.

#include "calibrate/calibrate_options.h"

namespace repose {

/// Runs the joint calibration. Throws InputError for bad input (before any run) and when the
/// targets cannot be reached together in the ranges (after writing the files). Returns the exit
/// code like RunCalibrate.
int RunJointCalibrate(const CalibrateOptions& options);

}  // namespace repose
