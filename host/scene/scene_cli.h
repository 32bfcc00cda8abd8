#pragma once
/// The `repose scene` command line: the paper's scene, printed as TOML.

#include <CLI/CLI.hpp>

namespace repose {

/// Adds the `scene` subcommand to `app`.
CLI::App* AddSceneCommand(CLI::App& app);

/// The command: prints the paper's scene (DefaultSceneText) on stdout. Returns the exit code.
int PrintDefaultScene();

}  // namespace repose
