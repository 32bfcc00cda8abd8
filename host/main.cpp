// The repose program: command line only. Everything it runs lives in repose_host (tests link it).
// Exit codes: 0 success, 2 bad input (one line on stderr), 3 the run failed, 130 interrupted.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dem/world.h"
#include "input_error.h"
#include "interrupt.h"
#include "run_scene.h"
#include "scene_file.h"
#include "summary.h"
#include "version.h"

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
  repose::PrintSummary(stdout, report, file, options.outDir);
  std::fflush(stdout);
  switch (report.end) {
    case repose::ERunEnd::Completed: return cExitOk;
    case repose::ERunEnd::Interrupted:
      std::fprintf(stderr, "repose: interrupted at t = %g s; wrote what it had\n", report.simulated);
      return repose::cInterruptedExitCode;
    case repose::ERunEnd::Failed:
      std::fprintf(stderr, "repose: run failed: %s\n", report.failure.c_str());
      return cExitRunFailed;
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

  CLI::App* scene = app.add_subcommand("scene", "Print the default (paper) scene as TOML");
  CLI::App* sweep = app.add_subcommand("sweep", "Run the paper's Table 3 cases (not implemented yet)");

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
    if (sweep->parsed()) return Error("sweep not implemented yet", cExitBadInput);
    options.progress = !noProgress;
    return Run(scenePath, overrides, options);
  } catch (const repose::InputError& error) {
    return Error(error.what(), cExitBadInput);
  } catch (const dem::SceneError& error) {
    return Error(error.what(), cExitBadInput);
  } catch (const std::exception& error) {
    return Error(std::string("run failed: ") + error.what(), cExitRunFailed);
  }
}
