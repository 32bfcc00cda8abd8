#pragma once
/// The Slurm launcher: a batch's cases as one job array per round. It writes the array script into
/// DIR/slurm/, submits it with sbatch, follows the tasks with squeue and reports each case as its
/// task ends; the results are the cases' own result.json, read by the batch runner as for the local
/// launcher. A rerun finds the arrays of DIR still queued or running (by job name) and follows them
/// instead of submitting their cases again, so a batch can be left and collected later.
///
/// DIR must be on a file system the nodes share: each task writes a marker (slurm_task) and its
/// exit code (slurm_exit) into its case directory, and a task that ends without a marker the
/// submitting host can see is reported as such.

#include <cstdio>
#include <filesystem>
#include <string>

#include "batch/launcher.h"

namespace repose {

struct SlurmSettings {
  std::string partition;  ///< --partition; empty: the cluster's default
  std::string time;       ///< --time HH:MM:SS per task; empty: the partition's default
  int cpus = 1;           ///< --cpus-per-task (each case runs on one thread)
  std::string extra;      ///< further #SBATCH options, one line, e.g. "--account=geo --qos=short"
  bool noSubmit = false;  ///< write the script only; the user submits it
  double pollSeconds = 2.0;  ///< how often squeue is asked (unit: s)
};

class SlurmLauncher final : public Launcher {
 public:
  /// `program`: the repose binary the tasks run (resolved to an absolute path); `outDir`: the batch's
  /// DIR; `noun`: the command, for the job name and the lines on `progress`.
  SlurmLauncher(SlurmSettings settings, std::string program, std::filesystem::path outDir, std::string noun,
                std::FILE* progress);

  std::size_t Slots() const override;
  int Run(const std::vector<BatchCase>& plan, const std::vector<std::size_t>& queue, LaunchEvents& events) override;

 private:
  SlurmSettings mSettings;
  std::string mProgram;
  std::filesystem::path mOutDir;
  std::string mNoun;
  std::FILE* mProgress;
};

/// The text of a job-array script for `cases` (each a case of the plan), task i running cases[i].
std::string SlurmArrayScript(const SlurmSettings& settings, const std::string& jobName, const std::string& program,
                             const std::filesystem::path& workDir, const std::filesystem::path& logPattern,
                             const std::vector<const BatchCase*>& cases);

/// 'text' quoted for a POSIX shell.
std::string ShellQuote(const std::string& text);

}  // namespace repose
