#include "batch/launcher_choice.h"

#include <CLI/CLI.hpp>

#include "batch/local_launcher.h"
#include "common/input_error.h"

namespace repose {

namespace {

/// --collect-only: a launcher that runs nothing, so the batch only reads what DIR holds.
class CollectOnlyLauncher final : public Launcher {
 public:
  std::size_t Slots() const override { return 0; }
  int Run(const std::vector<BatchCase>&, const std::vector<std::size_t>&, LaunchEvents&) override { return 0; }
};

}  // namespace

void AddLauncherOptions(CLI::App& command, LauncherChoice& choice) {
  command.add_option("--launcher", choice.kind,
                     "Where the cases run: local (child processes here, --jobs at once) or slurm (one job array per "
                     "round, submitted with sbatch and followed with squeue; DIR must be on a file system the "
                     "cluster's nodes share, and a rerun follows what is still queued instead of submitting it again)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  command.add_option("--slurm-partition", choice.slurm.partition, "Slurm partition (default: the cluster's)");
  command.add_option("--slurm-time", choice.slurm.time, "Time limit per task, [D-]HH:MM:SS (default: the partition's)")
      ->type_name("TIME");
  command.add_option("--slurm-cpus", choice.slurm.cpus, "CPUs per task (each case runs on one thread)")
      ->capture_default_str();
  command.add_option("--slurm-extra", choice.slurm.extra,
                     "Further sbatch options for the array script, e.g. \"--account=geo --qos=short\"")
      ->type_name("\"OPTIONS\"");
  command.add_flag("--no-submit", choice.slurm.noSubmit,
                   "With --launcher slurm: write DIR/slurm/array_N.sh only; submit it yourself, then run the same "
                   "command again to follow and collect it");
  command.add_flag("--collect-only", choice.collectOnly,
                   "Run no case: collect the finished cases in DIR and rewrite the files (after copying results in, "
                   "or after changing how the report is written)");
}

std::unique_ptr<Launcher> MakeLauncher(const LauncherChoice& choice, int jobs, const std::string& program,
                                       const std::filesystem::path& outDir, const std::string& noun,
                                       std::FILE* progress) {
  if (choice.collectOnly) return std::make_unique<CollectOnlyLauncher>();
  if (choice.kind == "slurm") return std::make_unique<SlurmLauncher>(choice.slurm, program, outDir, noun, progress);
  if (choice.kind != "local") throw InputError("--launcher: must be local or slurm, got \"" + choice.kind + "\"");
  if (choice.slurm.noSubmit) throw InputError("--no-submit: only with --launcher slurm");
  return std::make_unique<LocalLauncher>(jobs, program);
}

}  // namespace repose
