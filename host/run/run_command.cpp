#include "run/run_command.h"

#include <cstdio>

#include "common/exit_codes.h"
#include "common/input_error.h"
#include "report/summary.h"
#include "scene/scene_file.h"

namespace repose {

int RunOneScene(const RunCommandOptions& options) {
  const SceneFile file = options.scenePath.empty()
                             ? ParseSceneText(DefaultSceneText(), "paper_repose.toml", options.overrides)
                             : LoadSceneFile(options.scenePath, options.overrides);
  const RunReport report = RunScene(file, options.run);
  if (report.end == ERunEnd::Refused) throw InputError(report.failure);
  const std::string& outDir = options.run.outDir;
  PrintSummary(stdout, report, file, outDir);
  std::fflush(stdout);
  switch (report.end) {
    case ERunEnd::Completed: return cExitOk;
    case ERunEnd::Interrupted:
      std::fprintf(stderr, "repose: interrupted at t = %g s; wrote what it had and a checkpoint: repose run --resume %s\n",
                   report.simulated, outDir.c_str());
      return report.stopSignal != 0 ? ExitCodeOfSignal(report.stopSignal) : cExitInterrupted;
    case ERunEnd::Failed:
      std::fprintf(stderr, "repose: run failed: %s\n", report.failure.c_str());
      return cExitRunFailed;
    case ERunEnd::Refused: break;  // thrown above
  }
  return cExitRunFailed;
}

}  // namespace repose
