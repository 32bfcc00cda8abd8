#pragma once
/// --launcher local|slurm and its options, the same for every batch command: the one place that
/// adds them to a command line and makes the launcher they choose.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "batch/launcher.h"
#include "batch/slurm_launcher.h"

namespace CLI {
class App;
}

namespace repose {

struct LauncherChoice {
  std::string kind = "local";  ///< "local" or "slurm"
  bool collectOnly = false;    ///< run nothing: collect the finished cases and rewrite the files
  SlurmSettings slurm;
};

/// Adds --launcher, --slurm-partition, --slurm-time, --slurm-cpus, --slurm-extra, --no-submit and
/// --collect-only.
void AddLauncherOptions(CLI::App& command, LauncherChoice& choice);

/// The launcher chosen. `jobs` is the local launcher's. Throws InputError.
std::unique_ptr<Launcher> MakeLauncher(const LauncherChoice& choice, int jobs, const std::string& program,
                                       const std::filesystem::path& outDir, const std::string& noun,
                                       std::FILE* progress);

}  // namespace repose
