#pragma once
/// `repose run`: one scene (a file, or the paper's) run to its files, its summary on stdout and
/// the exit code of how it ended.

#include <string>
#include <vector>

#include "run/run_scene.h"

namespace repose {

struct RunCommandOptions {
  std::string scenePath;               ///< empty: the paper's scene
  std::vector<std::string> overrides;  ///< --set KEY=VALUE, --model's first
  RunOptions run;
};

/// Runs the scene and prints its summary. Returns the exit code (common/exit_codes.h): ok,
/// interrupted (by the signal's code), or run failed. Throws InputError for bad input and for a
/// scene the setup checks refuse (after writing its result.json).
int RunOneScene(const RunCommandOptions& options);

}  // namespace repose
