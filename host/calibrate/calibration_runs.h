#pragma once
/// The runs of a one-parameter calibration as scenes: the overrides of one run at a value, and the
/// finished runs under --reuse whose scene is one of those runs, which the search takes as known.

#include <optional>
#include <string>
#include <vector>

#include "calibrate/calibrate_options.h"
#include "calibrate/cheap_fidelity.h"
#include "calibrate/response_model.h"

namespace repose {

/// The overrides of one run at `value` of the parameter: the cheap setting's (a coarse-grained
/// one scales the grain's d with its radius, whether d is the parameter or the scene's), then the
/// value.
std::vector<std::string> RunOverrides(const CalibrateParam& p, double value, const CheapFidelity* cheap, double sceneD);

/// Finished runs under --reuse whose scene is this calibration's at some value of the parameter
/// and some seed (the same scene text, byte for byte, at either level): every such run is a draw
/// of the same response, so the fits take it (phase "known"; a grid or round run of the very same
/// scene replaces it). `secondary`: the second parameter's value of the iso point searched.
std::vector<SearchRun> KnownRuns(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap,
                                 const std::optional<double>& secondary, double sceneD);

}  // namespace repose
