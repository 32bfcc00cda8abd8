#include "pile/pile_cli.h"

namespace repose {

CLI::App* AddPileCommand(CLI::App& app, PileCommandLine& line) {
  PileOptions& o = line.options;
  CLI::App* pile = app.add_subcommand("pile",
                                      "Measure the angle of repose of another code's final state by this program's pile "
                                      "rule: a LIGGGHTS text dump with x, y, z and radius columns (and mol for "
                                      "multisphere bodies); prints the angles as JSON");
  pile->add_option("dump", o.dumpPath, "The dump file (its last snapshot is measured)")->required();
  pile->add_option("--scene", o.scenePath, "Scene whose [repose] pile_gap_ratio applies (default: the paper's)");
  pile->add_option("--set", o.overrides, "Override a key of that scene (KEY=VALUE), as for run")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  return pile;
}

PileOptions PileOptionsOf(const PileCommandLine& line) { return line.options; }

}  // namespace repose
