#include "batch/batch_options.h"

#include <algorithm>
#include <thread>

#include <CLI/CLI.hpp>

#include "scene/model_presets.h"

namespace repose {

void AddBatchOptions(CLI::App& command, BatchOptions& options, const std::string& setHelp) {
  options.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  command.add_option("scene", options.scenePath, "Scene file (TOML) with a [repose] table; default: the paper's scene");
  command.add_option("--jobs", options.jobs, "Cases run at once (each with simulation.threads=1)")->capture_default_str();
  command.add_option("--set", options.overrides, setHelp)->type_name("KEY=VALUE")->allow_extra_args(false);
  AddModelOption(command, options.model, options.overrides);
  command.add_option("--out", options.outDir, "Output directory")->capture_default_str();
  command
      .add_option("--reuse", options.reuse,
                  "Take the finished runs of the very same scenes found under DIR (a sweep's, a fidelity map's, another "
                  "calibration's) instead of running them: the same scene and seed give the same bits (checked: scene.toml "
                  "byte for byte, physics version, a deterministic build); repeatable. The batch's own finished runs are "
                  "always taken")
      ->type_name("DIR")
      ->allow_extra_args(false);
  AddLauncherOptions(command, options.launcher);
}

}  // namespace repose
