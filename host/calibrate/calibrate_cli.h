#pragma once
/// The `repose calibrate` command line: its options on a CLI11 app, and the options it makes.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "calibrate/calibrate.h"

namespace repose {

/// What the command line gives, before it is checked.
struct CalibrateCommandLine {
  std::vector<std::string> params;
  std::vector<std::string> ranges;
  std::string seeds = "1,2,3";
  std::vector<std::string> targets;  ///< "17", "17+-0.5" or "NAME=VALUE[+-SD]" (the lab value's standard uncertainty)
  std::string tolerance;  ///< "0.25" or "0.25deg" (angle), "0.0002value" (the parameter's unit), "5%" (several targets)
  std::string grid;       ///< "5", or "N1,N2" with several targets
  CalibrateOptions options;
};

/// Adds the `calibrate` subcommand to `app`, its values going to `line`.
CLI::App* AddCalibrateCommand(CLI::App& app, CalibrateCommandLine& line);

/// The options of a parsed command line. Throws InputError.
CalibrateOptions CalibrateOptionsOf(const CalibrateCommandLine& line);

}  // namespace repose
