#pragma once
/// The `repose sweep` command line: its options on a CLI11 app, and the options it makes.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sweep/sweep.h"

namespace repose {

/// What the command line gives, before it is checked.
struct SweepCommandLine {
  std::string d = "0,1,2,3,4,5,6,7,7.6";
  std::string seeds = "1,2,3";
  SweepOptions options;
};

/// Adds the `sweep` subcommand to `app`, its values going to `line` (jobs: one per core).
CLI::App* AddSweepCommand(CLI::App& app, SweepCommandLine& line);

/// The options of a parsed command line. Throws InputError.
SweepOptions SweepOptionsOf(const SweepCommandLine& line);

}  // namespace repose
