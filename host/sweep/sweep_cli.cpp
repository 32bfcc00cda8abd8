#include "sweep/sweep_cli.h"

#include "batch/case_lists.h"

namespace repose {

CLI::App* AddSweepCommand(CLI::App& app, SweepCommandLine& line) {
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run the paper's Table 3 cases (d x seeds), each a `repose run` child process in DIR/cases/d<mm>_s<seed>, "
      "and write DIR/table3.csv, fit.json, plot.svg and report.md. A scene of its own grain ([repose.grain]) has "
      "no d: its seeds are one case group, DIR/cases/grain_s<seed>, reported as their mean angle. Resumable: rerun "
      "the same command after a Ctrl-C or a failure and only the unfinished cases run (a case stopped part way from "
      "its checkpoint)");
  sweep->add_option("--d", line.d,
                    "Centre distances of the grain's two spheres IN MILLIMETRES, comma-separated (0 = one sphere); "
                    "d/d_max = d / (2 x repose.sphere_radius), so 7.6 is the paper's touching spheres; an error "
                    "with a scene of its own grain")
      ->each([&line](const std::string&) { line.options.dGiven = true; })
      ->type_name("LIST")
      ->capture_default_str();
  sweep->add_option("--seeds", line.seeds, "Fill seeds, comma-separated: the repetitions of each d")
      ->type_name("LIST")
      ->capture_default_str();
  sweep->add_option("--compare", line.options.comparePath,
                    "Another sweep's table3.csv: report.md then sets this sweep beside it per d, by both readings of "
                    "the angle, each difference with its 95% interval (e.g. a model choice against the defaults)")
      ->type_name("FILE");
  AddBatchOptions(*sweep, line.options,
                  "Override a scene key for every case (as for run, in SI units: repose.scale=0.2); "
                  "repose.d and simulation.seed are the sweep's (use --d, --seeds); repeatable");
  return sweep;
}

SweepOptions SweepOptionsOf(const SweepCommandLine& line) {
  SweepOptions o = line.options;
  o.dMm = ParseDListMm(line.d, "--d");
  o.seeds = ParseSeedList(line.seeds, "--seeds");
  return o;
}

}  // namespace repose
