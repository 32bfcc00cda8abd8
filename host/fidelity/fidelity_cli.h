#pragma once
/// The `repose fidelity` command line: its options on a CLI11 app, and the options it makes.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "fidelity/fidelity.h"

namespace repose {

/// What the command line gives, before it is checked.
struct FidelityCommandLine {
  std::string d = "0,3.8,7.6";
  std::string seeds = "1,2,3";
  std::string variants;
  bool noCombine = false;
  FidelityOptions options;
};

/// Adds the `fidelity` subcommand to `app`, its values going to `line`.
CLI::App* AddFidelityCommand(CLI::App& app, FidelityCommandLine& line);

/// The options of a parsed command line. Throws InputError.
FidelityOptions FidelityOptionsOf(const FidelityCommandLine& line);

}  // namespace repose
