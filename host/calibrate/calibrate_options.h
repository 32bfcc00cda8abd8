#pragma once
/// What `repose calibrate` is asked: the parameters and their ranges, the target, the stop and the
/// budgets, the seeds and the cheap setting of the early runs. Apart from calibrate.h, which runs
/// them, so that the pieces of a calibration can take its options without the command itself.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "batch/batch_options.h"
#include "calibrate/joint_model.h"

namespace repose {

/// --param KEY --range LO,HI
struct CalibrateParam {
  std::string key;  ///< a numeric scene key in --set syntax: interactions.0.rolling_friction
  double lo = 0.0, hi = 0.0;
};

struct CalibrateOptions : BatchOptions {
  CalibrateOptions() { outDir = "calibration"; }
  double targetDeg = 0.0;              ///< the measured angle (unit: deg)
  double targetSdDeg = 0.0;            ///< its standard uncertainty (unit: deg)
  /// With two targets or more, every one (a result.json measurement, its value and uncertainty):
  /// the joint calibration of two parameters (joint_calibrate.h).
  std::vector<JointTarget> targets;
  double toleranceShare = 0.05;        ///< the joint stop: the 95% half-width as a share of each range
  std::array<int, 2> jointGrid{4, 4};  ///< the joint grid's values of each parameter
  std::vector<CalibrateParam> params;  ///< one (calibrated) or two (an iso-angle curve)
  std::vector<std::uint64_t> seeds{1, 2, 3};
  double toleranceDeg = 0.25;          ///< the stop: the 95% interval's half-width in angle (unit: deg; 0: not asked)
  double toleranceValue = 0.0;         ///< ... in the parameter's unit (0: not asked)
  int maxRuns = 60;                    ///< budget: runs of one search, the answer's own aside
  double maxCpuHours = 0.0;            ///< budget: CPU hours of the runs made (0: none)
  int gridPoints = 5;                  ///< of the coarse grid of the first parameter
  int gridSeeds = 0;                   ///< runs per grid value (0: the cheap setting's seeds, else 1)
  int isoPoints = 4;                   ///< values of the second parameter on the iso-angle curve
  /// The cheap setting of the early runs: "map" (the pick of fidelityMap, if that file exists),
  /// "none", a fidelity.json path, or a ladder variant of `repose fidelity` ("G3e6", "dt0.4",
  /// "G3e6+dt0.4", with " x1" for one seed).
  std::string fidelity = "map";
  std::string fidelityMap = "docs/results/fidelity/fidelity.json";
};

/// Parses "LO,HI" (two numbers, LO < HI). Throws InputError naming `option`.
CalibrateParam ParseRange(const std::string& key, const std::string& text, const std::string& option);

}  // namespace repose
