#pragma once
/// The `repose pile` command line: its options on a CLI11 app, and the options it makes.

#include <CLI/CLI.hpp>

#include "pile/dump_pile.h"

namespace repose {

/// What the command line gives, before it is checked.
struct PileCommandLine {
  PileOptions options;
};

/// Adds the `pile` subcommand to `app`, its values going to `line`.
CLI::App* AddPileCommand(CLI::App& app, PileCommandLine& line);

/// The options of a parsed command line.
PileOptions PileOptionsOf(const PileCommandLine& line);

}  // namespace repose
