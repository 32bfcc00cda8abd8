#pragma once
/// What every batch command (sweep, fidelity, calibrate) takes alike: the scene, --set overrides,
/// --jobs, --out and the launcher. The one place that adds them to a command line, so the four
/// read and behave the same.

#include <cstdio>
#include <string>
#include <vector>

#include "batch/launcher_choice.h"

namespace CLI {
class App;
}

namespace repose {

struct BatchOptions {
  std::string scenePath;                   ///< scene file; empty: the paper's scene
  std::vector<std::string> overrides;      ///< --set KEY=VALUE for every case (after --model's)
  std::string model;                       ///< --model NAME (scene/model_presets.h), already in overrides
  int jobs = 1;                            ///< cases at once (each on one thread)
  std::string outDir;                      ///< the batch's directory
  std::string program = "/proc/self/exe";  ///< the repose binary the cases run
  std::FILE* progress = stdout;            ///< gets a line per finished case and the summary
  LauncherChoice launcher;                 ///< where the cases run
  std::vector<std::string> reuse;          ///< --reuse: directories of finished runs to take (finished_runs.h)
};

/// Adds the scene positional, --jobs (default: one per core), --set (`setHelp` says what it
/// overrides for this command), --model, --out (default: options.outDir), --reuse and the
/// launcher's options.
void AddBatchOptions(CLI::App& command, BatchOptions& options, const std::string& setHelp);

}  // namespace repose
