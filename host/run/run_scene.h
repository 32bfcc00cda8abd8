#pragma once
/// One run of a scene: build the world in one aligned block, step it to the scene's duration in
/// chunks, trace, report progress, stop cleanly on Ctrl-C, and write DIR/result.json.

#include <cstdint>
#include <string>

#include "report/run_report.h"
#include "scene/scene_file.h"

namespace repose {

struct RunOptions {
  std::string outDir = "out";  ///< created if missing; gets result.json, scene.toml, trace.csv
  bool progress = true;        ///< show the progress line (only ever when stderr is a terminal)
  bool resume = false;         ///< continue from outDir/checkpoint.bin (the scene must be the one it holds)
};

/// Runs the scene and writes its files. Throws InputError for a scene the kernel rejects or an
/// output directory that cannot be written; a failed step is reported in the result (end == Failed).
RunReport RunScene(const SceneFile& file, const RunOptions& options);

/// Steps needed to reach `duration` with step `dt`: the smallest n with n dt >= duration, forgiving
/// rounding (2.5 s at dt = 2.5e-5 s is 100000 steps, not 100001).
std::int64_t StepsForDuration(double duration, double dt);

}  // namespace repose
