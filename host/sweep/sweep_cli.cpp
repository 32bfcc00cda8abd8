#include "sweep/sweep_cli.h"

#include <algorithm>
#include <thread>

#include "batch/case_lists.h"

namespace repose {

CLI::App* AddSweepCommand(CLI::App& app, SweepCommandLine& line) {
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run the paper's Table 3 cases (d x seeds), each a `repose run` child process in DIR/cases/d<mm>_s<seed>, "
      "and write DIR/table3.csv, fit.json, plot.svg and report.md. Resumable: rerun the same command after a "
      "Ctrl-C or a failure and only the unfinished cases run (a case stopped part way from its checkpoint)");
  SweepOptions& o = line.options;
  o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  sweep->add_option("scene", line.scene, "Scene file (TOML) with a [repose] table; default: the paper's scene");
  sweep->add_option("--d", line.d,
                    "Centre distances of the grain's two spheres IN MILLIMETRES, comma-separated (0 = one sphere); "
                    "d/d_max = d / (2 x repose.sphere_radius), so 7.6 is the paper's touching spheres")
      ->type_name("LIST")
      ->capture_default_str();
  sweep->add_option("--seeds", line.seeds, "Fill seeds, comma-separated: the repetitions of each d")
      ->type_name("LIST")
      ->capture_default_str();
  sweep->add_option("--jobs", o.jobs, "Cases run at once (each with simulation.threads=1)")->capture_default_str();
  sweep->add_option("--set", line.overrides,
                    "Override a scene key for every case (as for run, in SI units: repose.scale=0.2); "
                    "repose.d and simulation.seed are the sweep's (use --d, --seeds); repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  sweep->add_option("--out", o.outDir, "Output directory")->capture_default_str();
  AddLauncherOptions(*sweep, o.launcher);
  return sweep;
}

SweepOptions SweepOptionsOf(const SweepCommandLine& line) {
  SweepOptions o = line.options;
  o.scenePath = line.scene;
  o.overrides = line.overrides;
  o.dMm = ParseDListMm(line.d, "--d");
  o.seeds = ParseSeedList(line.seeds, "--seeds");
  return o;
}

}  // namespace repose
