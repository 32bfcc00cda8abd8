#include "batch/batch_options.h"

#include <algorithm>
#include <thread>

#include <CLI/CLI.hpp>

namespace repose {

void AddBatchOptions(CLI::App& command, BatchOptions& options, const std::string& setHelp) {
  options.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  command.add_option("scene", options.scenePath, "Scene file (TOML) with a [repose] table; default: the paper's scene");
  command.add_option("--jobs", options.jobs, "Cases run at once (each with simulation.threads=1)")->capture_default_str();
  command.add_option("--set", options.overrides, setHelp)->type_name("KEY=VALUE")->allow_extra_args(false);
  command.add_option("--out", options.outDir, "Output directory")->capture_default_str();
  AddLauncherOptions(command, options.launcher);
}

}  // namespace repose
