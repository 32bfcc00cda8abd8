// The repose program: command line only. Every subcommand is built in its own room (X_cli.h: its
// options on the app, and the options they make) and run by its own function; everything lives
// in repose_host, which the tests link.
// Exit codes (common/exit_codes.h): 0 success, 2 bad input or a scene the setup checks refuse (one
// line on stderr), 3 the run failed, 130 interrupted.

#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "dem/world.h"
#include "calibrate/calibrate_cli.h"
#include "common/exit_codes.h"
#include "common/input_error.h"
#include "common/version.h"
#include "fidelity/fidelity_cli.h"
#include "pile/pile_cli.h"
#include "run/run_cli.h"
#include "scene/scene_cli.h"
#include "sweep/sweep_cli.h"

namespace {

int Error(const std::string& message, int code) {
  std::fprintf(stderr, "repose: error: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace repose;
  CLI::App app{"repose: DEM simulation of the angle of repose of two-sphere grains", "repose"};
  app.set_version_flag("--version", "repose " + std::string(ReposeVersion()) + " (" + dem::BuildConfigString() + ")");
  app.require_subcommand(1);

  RunCommandLine runLine;
  AddRunCommand(app, runLine);
  const CLI::App* scene = AddSceneCommand(app);
  PileCommandLine pileLine;
  const CLI::App* pile = AddPileCommand(app, pileLine);
  SweepCommandLine sweepLine;
  const CLI::App* sweep = AddSweepCommand(app, sweepLine);
  FidelityCommandLine fidelityLine;
  const CLI::App* fidelity = AddFidelityCommand(app, fidelityLine);
  CalibrateCommandLine calibrateLine;
  const CLI::App* calibrate = AddCalibrateCommand(app, calibrateLine);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {  // --help, --version
    return app.exit(success);
  } catch (const CLI::ParseError& error) {
    return Error(std::string(error.what()) + " (see repose --help)", cExitBadInput);
  }

  try {
    if (scene->parsed()) return PrintDefaultScene();
    if (pile->parsed()) return RunPile(PileOptionsOf(pileLine));
    if (sweep->parsed()) return RunSweep(SweepOptionsOf(sweepLine));
    if (fidelity->parsed()) return RunFidelity(FidelityOptionsOf(fidelityLine));
    if (calibrate->parsed()) return RunCalibrate(CalibrateOptionsOf(calibrateLine));
    return RunOneScene(RunCommandOptionsOf(runLine));  // exactly one subcommand is parsed: run
  } catch (const InputError& error) {
    return Error(error.what(), cExitBadInput);
  } catch (const dem::SceneError& error) {
    return Error(error.what(), cExitBadInput);
  } catch (const std::exception& error) {
    return Error(std::string("run failed: ") + error.what(), cExitRunFailed);
  }
}
