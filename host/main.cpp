// The repose program: command line only. Everything it runs lives in repose_host (tests link it).
// Exit codes (common/exit_codes.h): 0 success, 2 bad input or a scene the setup checks refuse (one
// line on stderr), 3 the run failed, 130 interrupted.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dem/world.h"
#include "common/exit_codes.h"
#include "common/input_error.h"
#include "common/interrupt.h"
#include "run/run_scene.h"
#include "pile/dump_pile.h"
#include "scene/model_presets.h"
#include "scene/scene_file.h"
#include "report/summary.h"
#include "batch/launcher_choice.h"
#include "calibrate/calibrate_cli.h"
#include "fidelity/fidelity_cli.h"
#include "sweep/sweep_cli.h"
#include "common/version.h"

namespace {

using repose::cExitBadInput;
using repose::cExitOk;
using repose::cExitRunFailed;

int Error(const std::string& message, int code) {
  std::fprintf(stderr, "repose: error: %s\n", message.c_str());
  return code;
}

int Run(const std::string& scenePath, const std::vector<std::string>& overrides, const repose::RunOptions& options) {
  const repose::SceneFile file = scenePath.empty()
                                     ? repose::ParseSceneText(repose::DefaultSceneText(), "paper_repose.toml", overrides)
                                     : repose::LoadSceneFile(scenePath, overrides);
  const repose::RunReport report = repose::RunScene(file, options);
  if (report.end == repose::ERunEnd::Refused) return Error(report.failure, cExitBadInput);
  repose::PrintSummary(stdout, report, file, options.outDir);
  std::fflush(stdout);
  switch (report.end) {
    case repose::ERunEnd::Completed: return cExitOk;
    case repose::ERunEnd::Interrupted:
      std::fprintf(stderr, "repose: interrupted at t = %g s; wrote what it had and a checkpoint: repose run --resume %s\n",
                   report.simulated, options.outDir.c_str());
      return report.stopSignal != 0 ? repose::ExitCodeOfSignal(report.stopSignal) : repose::cExitInterrupted;
    case repose::ERunEnd::Failed:
      std::fprintf(stderr, "repose: run failed: %s\n", report.failure.c_str());
      return cExitRunFailed;
    case repose::ERunEnd::Refused: break;  // handled above
  }
  return cExitRunFailed;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"repose: DEM simulation of the angle of repose of two-sphere grains", "repose"};
  app.set_version_flag("--version", "repose " + std::string(repose::ReposeVersion()) + " (" + dem::BuildConfigString() + ")");
  app.require_subcommand(1);

  std::string scenePath;
  std::vector<std::string> overrides;
  repose::RunOptions options;
  bool noProgress = false;
  CLI::App* run = app.add_subcommand("run", "Run one scene and write DIR/result.json (no SCENE: the paper's scene)");
  run->add_option("scene", scenePath, "Scene file (TOML); see `repose scene` for the format");
  run->add_option("--set", overrides,
                  "Override a scene key before the scene is read: KEY=VALUE with KEY a dotted path, e.g. "
                  "repose.d=0.0038, simulation.threads=1, bodies[0].radius=0.002; repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  std::string model;
  repose::AddModelOption(*run, model, overrides);
  run->add_option("--out", options.outDir, "Output directory")->capture_default_str();
  run->add_flag("--no-progress", noProgress, "Never show the progress line (it shows only on a terminal anyway)");
  std::string resumeDir;
  run->add_option("--resume", resumeDir,
                  "Continue the run stopped in DIR from DIR/checkpoint.bin, bit for bit: its scene is DIR/scene.toml "
                  "(no SCENE or --out with it; --set simulation.threads=N may change the thread count)")
      ->type_name("DIR");

  CLI::App* scene = app.add_subcommand("scene", "Print the default (paper) scene as TOML");
  std::string dumpPath, pileScene;
  std::vector<std::string> pileOverrides;
  CLI::App* pile = app.add_subcommand("pile",
                                      "Measure the angle of repose of another code's final state by this program's pile "
                                      "rule: a LIGGGHTS text dump with x, y, z and radius columns (and mol for "
                                      "multisphere bodies); prints the angles as JSON");
  pile->add_option("dump", dumpPath, "The dump file (its last snapshot is measured)")->required();
  pile->add_option("--scene", pileScene, "Scene whose [repose] pile_gap_ratio applies (default: the paper's)");
  pile->add_option("--set", pileOverrides, "Override a key of that scene (KEY=VALUE), as for run")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  repose::SweepCommandLine sweepLine;
  CLI::App* sweep = repose::AddSweepCommand(app, sweepLine);
  repose::FidelityCommandLine fidelityLine;
  CLI::App* fidelity = repose::AddFidelityCommand(app, fidelityLine);
  repose::CalibrateCommandLine calibrateLine;
  CLI::App* calibrate = repose::AddCalibrateCommand(app, calibrateLine);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {  // --help, --version
    return app.exit(success);
  } catch (const CLI::ParseError& error) {
    return Error(std::string(error.what()) + " (see repose --help)", cExitBadInput);
  }

  try {
    if (scene->parsed()) {
      const std::string_view text = repose::DefaultSceneText();
      std::fwrite(text.data(), 1, text.size(), stdout);
      return cExitOk;
    }
    if (pile->parsed()) return repose::RunPileCommand(dumpPath, pileScene, pileOverrides);
    if (sweep->parsed()) return repose::RunSweep(repose::SweepOptionsOf(sweepLine));
    if (fidelity->parsed()) return repose::RunFidelity(repose::FidelityOptionsOf(fidelityLine));
    if (calibrate->parsed()) return repose::RunCalibrate(repose::CalibrateOptionsOf(calibrateLine));
    options.progress = !noProgress;
    if (!resumeDir.empty()) {
      const bool threadsOnly = std::all_of(overrides.begin(), overrides.end(), [](const std::string& s) {
        return s.rfind("simulation.threads=", 0) == 0;
      });
      if (!scenePath.empty() || !threadsOnly || run->count("--out") > 0) {
        return Error("--resume " + resumeDir + ": the scene is the one in DIR/scene.toml; give no SCENE or --out with it, "
                     "and --set only simulation.threads (the one key that changes no bit)",
                     cExitBadInput);
      }
      options.outDir = resumeDir;
      options.resume = true;
      return Run(resumeDir + "/scene.toml", overrides, options);
    }
    return Run(scenePath, overrides, options);
  } catch (const repose::InputError& error) {
    return Error(error.what(), cExitBadInput);
  } catch (const dem::SceneError& error) {
    return Error(error.what(), cExitBadInput);
  } catch (const std::exception& error) {
    return Error(std::string("run failed: ") + error.what(), cExitRunFailed);
  }
}
