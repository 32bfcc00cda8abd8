#pragma once
/// One run of a scene: build the world in one aligned block, step it to the scene's duration in
/// chunks with the observers the scene asks for (the watchdog, trace rows, snapshots, the repose
/// test's fill reading, the rest stop, checkpoints: run_observer.h), report progress, stop cleanly on
/// Ctrl-C, and write DIR/result.json.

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

}  // namespace repose
