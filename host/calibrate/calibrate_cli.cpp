#include "calibrate/calibrate_cli.h"

#include "batch/case_lists.h"
#include "common/input_error.h"

namespace repose {

CLI::App* AddCalibrateCommand(CLI::App& app, CalibrateCommandLine& line) {
  CLI::App* c = app.add_subcommand(
      "calibrate",
      "Find the value of a scene parameter whose mean angle of repose equals a measured one, with its 95% interval: a "
      "coarse grid over --range judged with the seed scatter, runs at a cheap setting of the fidelity map to place the "
      "rest, then rounds at the scene's own settings at new seeds until the interval's half-width is --tolerance or a "
      "budget ends, and the answer run at --seeds; each run a `repose run` child on one thread in DIR/cases. "
      "With --param twice, the iso-angle curve: the first parameter calibrated at values of the second. Writes "
      "DIR/calibration.json, calibrated.toml, curve.svg (iso.svg) and report.md. Resumable like sweep");
  CalibrateOptions& o = line.options;
  c->add_option("--target", line.target,
                "The measured angle of repose, deg; DEG+-SD gives its standard uncertainty too (e.g. 17+-0.5), which the "
                "interval includes")
      ->type_name("DEG[+-SD]")
      ->required();
  c->add_option("--param", line.params,
                "A numeric scene key in --set syntax, e.g. interactions.0.rolling_friction, interactions.0.static_friction "
                "or repose.d (metres); twice for an iso-angle curve (the first is calibrated)")
      ->type_name("KEY")
      ->required()
      ->allow_extra_args(false);
  c->add_option("--range", line.ranges, "LO,HI of each --param, in its order (searched in log10 when HI >= 10 LO > 0)")
      ->type_name("LO,HI")
      ->required()
      ->allow_extra_args(false);
  c->add_option("--seeds", line.seeds,
                "Fill seeds, comma-separated: the grid takes the first (--grid-seeds of them), a round at the scene's own "
                "settings makes one run per seed given (each at a new seed beyond these), and the answer runs at these")
      ->type_name("LIST")
      ->capture_default_str();
  c->add_option("--tolerance", line.tolerance,
                "The stop: the 95% interval's half-width, in angle (0.25 or 0.25deg) or in the parameter's own unit "
                "(0.0002value); both as 0.25deg,0.0002value")
      ->capture_default_str();
  c->add_option("--max-runs", o.maxRuns, "Budget: runs of the search (the answer's own runs aside)")->capture_default_str();
  c->add_option("--max-cpu-hours", o.maxCpuHours, "Budget: CPU hours of the runs made (0: none)")->capture_default_str();
  c->add_option("--grid", o.gridPoints, "Values of the first coarse grid, ends included")->capture_default_str();
  c->add_option("--grid-seeds", o.gridSeeds,
                "Runs per grid value (default: the cheap setting's seeds, else 1; more are added where the scatter must be resolved)");
  c->add_option("--iso-points", o.isoPoints, "Values of the second parameter on the iso-angle curve")->capture_default_str();
  c->add_option("--fidelity", o.fidelity,
                "Cheap setting of the early runs: map (the pick of --fidelity-map, when it exists), none, a fidelity.json, "
                "or ladder variants of `repose fidelity` joined by + (e.g. G3e6+dt0.4, \"dt0.4 x1\" for one seed)")
      ->capture_default_str();
  c->add_option("--fidelity-map", o.fidelityMap, "The fidelity map whose pick --fidelity map uses")->capture_default_str();
  AddBatchOptions(*c, o, "Override a scene key for every run (as for sweep); repeatable");
  return c;
}

CalibrateOptions CalibrateOptionsOf(const CalibrateCommandLine& line) {
  CalibrateOptions o = line.options;
  o.seeds = ParseSeedList(line.seeds, "--seeds");
  // --target DEG[+-SD]
  const std::size_t pm = line.target.find("+-");
  o.targetDeg = ParseFiniteNumber(line.target.substr(0, pm), "--target", " (an angle in deg, or DEG+-SD)");
  o.targetSdDeg = pm == std::string::npos ? 0.0 : ParseFiniteNumber(line.target.substr(pm + 2), "--target", " (the SD after +-, deg)");
  if (o.targetSdDeg < 0.0) throw InputError("--target: the standard uncertainty after +- must be >= 0, got " + line.target);
  // --tolerance X[deg] and/or Xvalue
  o.toleranceDeg = 0.0, o.toleranceValue = 0.0;
  for (const std::string& item : SplitCommaList(line.tolerance, "--tolerance", "0.25deg")) {
    const auto ends = [&](const std::string& tail) {
      return item.size() > tail.size() && item.compare(item.size() - tail.size(), tail.size(), tail) == 0;
    };
    if (ends("value")) {
      o.toleranceValue = ParseFiniteNumber(item.substr(0, item.size() - 5), "--tolerance", " (a half-width in the parameter's unit)");
    } else {
      o.toleranceDeg = ParseFiniteNumber(ends("deg") ? item.substr(0, item.size() - 3) : item, "--tolerance",
                                         " (a half-width in deg, e.g. 0.25 or 0.25deg, or 0.0002value)");
    }
  }
  if (line.params.size() != line.ranges.size()) {
    throw InputError("--range: give one LO,HI per --param (" + std::to_string(line.params.size()) + " --param, " +
                     std::to_string(line.ranges.size()) + " --range)");
  }
  for (std::size_t i = 0; i < line.params.size(); ++i) o.params.push_back(ParseRange(line.params[i], line.ranges[i], "--range"));
  return o;
}

}  // namespace repose
