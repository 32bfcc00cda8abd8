#pragma once
/// The `repose run` command line: its options on a CLI11 app, and the options it makes.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "run/run_command.h"

namespace repose {

/// What the command line gives, before it is checked.
struct RunCommandLine {
  std::string model;
  bool noProgress = false;
  std::string resumeDir;
  CLI::Option* out = nullptr;  ///< --out, to tell whether it was given
  RunCommandOptions options;
};

/// Adds the `run` subcommand to `app`, its values going to `line`.
CLI::App* AddRunCommand(CLI::App& app, RunCommandLine& line);

/// The options of a parsed command line. Throws InputError for --resume with a scene, --out or
/// a --set other than simulation.threads.
RunCommandOptions RunCommandOptionsOf(const RunCommandLine& line);

}  // namespace repose
