// The repose program: command line only. Everything it runs lives in repose_host (tests link it).
// Exit codes: 0 success, 2 bad input or a scene the setup checks refuse (one line on stderr), 3 the
// run failed, 130 interrupted.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "dem/world.h"
#include "common/input_error.h"
#include "common/interrupt.h"
#include "run/run_scene.h"
#include "scene/scene_file.h"
#include "report/summary.h"
#include "batch/launcher_choice.h"
#include "calibrate/calibrate_cli.h"
#include "fidelity/fidelity.h"
#include "sweep/sweep.h"
#include "common/version.h"

namespace {

constexpr int cExitOk = 0;
constexpr int cExitBadInput = 2;
constexpr int cExitRunFailed = 3;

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
      return 128 + (report.stopSignal != 0 ? report.stopSignal : 2);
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
  run->add_option("--out", options.outDir, "Output directory")->capture_default_str();
  run->add_flag("--no-progress", noProgress, "Never show the progress line (it shows only on a terminal anyway)");
  std::string resumeDir;
  run->add_option("--resume", resumeDir,
                  "Continue the run stopped in DIR from DIR/checkpoint.bin, bit for bit: its scene is DIR/scene.toml "
                  "(no SCENE or --out with it; --set simulation.threads=N may change the thread count)")
      ->type_name("DIR");

  CLI::App* scene = app.add_subcommand("scene", "Print the default (paper) scene as TOML");
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run the paper's Table 3 cases (d x seeds), each a `repose run` child process in DIR/cases/d<mm>_s<seed>, "
      "and write DIR/table3.csv, fit.json, plot.svg and report.md. Resumable: rerun the same command after a "
      "Ctrl-C or a failure and only the unfinished cases run");
  std::string sweepScene;
  std::string sweepD = "0,1,2,3,4,5,6,7,7.6";
  std::string sweepSeeds = "1,2,3";
  std::vector<std::string> sweepOverrides;
  repose::SweepOptions sweepOptions;
  sweepOptions.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  sweep->add_option("scene", sweepScene, "Scene file (TOML) with a [repose] table; default: the paper's scene");
  sweep->add_option("--d", sweepD,
                    "Centre distances of the grain's two spheres IN MILLIMETRES, comma-separated (0 = one sphere); "
                    "d/d_max = d / (2 x repose.sphere_radius), so 7.6 is the paper's touching spheres")
      ->type_name("LIST")
      ->capture_default_str();
  sweep->add_option("--seeds", sweepSeeds, "Fill seeds, comma-separated: the repetitions of each d")
      ->type_name("LIST")
      ->capture_default_str();
  sweep->add_option("--jobs", sweepOptions.jobs, "Cases run at once (each with simulation.threads=1)")
      ->capture_default_str();
  sweep->add_option("--set", sweepOverrides,
                    "Override a scene key for every case (as for run, in SI units: repose.scale=0.2); "
                    "repose.d and simulation.seed are the sweep's (use --d, --seeds); repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  sweep->add_option("--out", sweepOptions.outDir, "Output directory")->capture_default_str();
  repose::AddLauncherOptions(*sweep, sweepOptions.launcher);

  CLI::App* fidelity = app.add_subcommand(
      "fidelity",
      "Error against run time: run the scene as given (the reference) and a ladder of cheaper settings of it (step, "
      "float contact law, rig scale, softer grain, a stop when the grains rest; then their best combinations) at each "
      "d and seed, each a `repose run` child on one thread in DIR/cases, and write DIR/fidelity.csv, fidelity.json "
      "(the cheapest setting within the tolerance at every d, as --set overrides), pareto.svg and report.md. "
      "Resumable like sweep");
  std::string fidelityScene;
  std::string fidelityD = "0,3.8,7.6";
  std::string fidelitySeeds = "1,2,3";
  std::string fidelityVariants;
  std::vector<std::string> fidelityOverrides;
  bool fidelityNoCombine = false;
  repose::FidelityOptions fidelityOptions;
  fidelityOptions.jobs = sweepOptions.jobs;
  fidelity->add_option("scene", fidelityScene, "Scene file (TOML) with a [repose] table; default: the paper's scene");
  fidelity->add_option("--d", fidelityD, "Centre distances IN MILLIMETRES, comma-separated (as for sweep)")
      ->type_name("LIST")
      ->capture_default_str();
  fidelity->add_option("--seeds", fidelitySeeds, "Fill seeds, comma-separated: each variant runs every d with each")
      ->type_name("LIST")
      ->capture_default_str();
  fidelity->add_option("--variants", fidelityVariants,
                       "Ladder entries to run besides the reference, comma-separated (default: all): dt0.1, dt0.4, "
                       "dt0.6, dt0.8, float, scale0.4, scale0.6, scale0.8, G1e7, G3e6, G1e6, rest0.05")
      ->type_name("LIST");
  fidelity->add_flag("--no-combine", fidelityNoCombine, "Run the single knobs only, no combinations");
  fidelity->add_option("--tolerance", fidelityOptions.toleranceDeg,
                       "Largest |seed-mean angle error| at every d that the pick may have, deg")
      ->capture_default_str();
  fidelity->add_option("--jobs", fidelityOptions.jobs, "Cases run at once (each with simulation.threads=1)")
      ->capture_default_str();
  fidelity->add_option("--set", fidelityOverrides,
                       "Override a scene key for every case, the reference included (as for sweep); repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  fidelity->add_option("--out", fidelityOptions.outDir, "Output directory")->capture_default_str();
  repose::AddLauncherOptions(*fidelity, fidelityOptions.launcher);

  repose::CalibrateCommandLine calibrateLine;
  calibrateLine.options.jobs = sweepOptions.jobs;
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
    if (sweep->parsed()) {
      sweepOptions.scenePath = sweepScene;
      sweepOptions.overrides = sweepOverrides;
      sweepOptions.dMm = repose::ParseDListMm(sweepD, "--d");
      sweepOptions.seeds = repose::ParseSeedList(sweepSeeds, "--seeds");
      return repose::RunSweep(sweepOptions);
    }
    if (fidelity->parsed()) {
      fidelityOptions.scenePath = fidelityScene;
      fidelityOptions.overrides = fidelityOverrides;
      fidelityOptions.dMm = repose::ParseDListMm(fidelityD, "--d");
      fidelityOptions.seeds = repose::ParseSeedList(fidelitySeeds, "--seeds");
      fidelityOptions.combine = !fidelityNoCombine;
      if (!fidelityVariants.empty()) {
        std::size_t begin = 0;
        while (begin <= fidelityVariants.size()) {
          const std::size_t comma = std::min(fidelityVariants.find(',', begin), fidelityVariants.size());
          fidelityOptions.variants.push_back(fidelityVariants.substr(begin, comma - begin));
          begin = comma + 1;
        }
      }
      return repose::RunFidelity(fidelityOptions);
    }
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
