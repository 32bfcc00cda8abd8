#include "calibrate/calibrate_cli.h"

#include <cmath>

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
      "DIR/calibration.json, calibrated.toml, curve.svg (iso.svg) and report.md. With --target twice or more (NAME=VALUE, "
      "any measurement result.json reports) and two --param: both parameters from the measurements together, with their "
      "joint 95% region (region.svg, maps.svg), and a plain statement when the measurements do not fix both. Resumable like sweep");
  CalibrateOptions& o = line.options;
  c->add_option("--target", line.targets,
                "The measured angle of repose, deg; DEG+-SD gives its standard uncertainty too (e.g. 17+-0.5), which the "
                "interval includes. Repeated as NAME=VALUE[+-SD] with a result.json measurement each (alpha_deg=17, "
                "bulk_density_kg_m3=720+-5): the joint calibration of two --param")
      ->type_name("DEG[+-SD]")
      ->required()
      ->allow_extra_args(false);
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
                "(0.0002value); both as 0.25deg,0.0002value. With several targets: the 95% region's half-width in each "
                "parameter as a share of its range searched (5%) (default: 0.25deg; with several targets 5%)");
  c->add_option("--max-runs", o.maxRuns, "Budget: runs of the search (the answer's own runs aside)")->capture_default_str();
  c->add_option("--max-cpu-hours", o.maxCpuHours, "Budget: CPU hours of the runs made (0: none)")->capture_default_str();
  c->add_option("--grid", line.grid,
                "Values of the first coarse grid, ends included (default: 5); with several targets N1,N2 of the two "
                "parameters' grid (default: 4,4), or N for both")
      ->type_name("N[,N2]");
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
  // --target DEG[+-SD], or NAME=VALUE[+-SD] repeated
  for (const std::string& text : line.targets) {
    const std::size_t eq = text.find('=');
    const std::string name = eq == std::string::npos ? "alpha_deg" : text.substr(0, eq);
    const std::string number = eq == std::string::npos ? text : text.substr(eq + 1);
    const std::size_t pm = number.find("+-");
    const std::string what = " (" + (eq == std::string::npos ? std::string("an angle in deg, or DEG+-SD") : name + "=VALUE[+-SD]") + ")";
    JointTarget t{name, ParseFiniteNumber(number.substr(0, pm), "--target", what.c_str()), 0.0};
    if (pm != std::string::npos) t.sd = ParseFiniteNumber(number.substr(pm + 2), "--target", " (the SD after +-)");
    if (t.sd < 0.0) throw InputError("--target: the standard uncertainty after +- must be >= 0, got " + text);
    o.targets.push_back(t);
  }
  const bool joint = o.targets.size() > 1;
  if (!joint) {
    if (o.targets.front().name != "alpha_deg") {
      throw InputError("--target " + line.targets.front() + ": one target calibrates the angle (alpha_deg); give two or more for a joint calibration");
    }
    o.targetDeg = o.targets.front().value, o.targetSdDeg = o.targets.front().sd;
    o.targets.clear();
  }
  // --tolerance X[deg] and/or Xvalue; P% with several targets
  o.toleranceDeg = 0.0, o.toleranceValue = 0.0;
  const std::string tolerance = !line.tolerance.empty() ? line.tolerance : (joint ? "5%" : "0.25deg");
  for (const std::string& item : SplitCommaList(tolerance, "--tolerance", joint ? "5%" : "0.25deg")) {
    const auto ends = [&](const std::string& tail) {
      return item.size() > tail.size() && item.compare(item.size() - tail.size(), tail.size(), tail) == 0;
    };
    if (joint != ends("%")) {
      throw InputError("--tolerance " + item + (joint ? ": with several targets give the 95% region's half-width as a share of each range, e.g. 5%"
                                                      : ": a share (%) is for several targets; give 0.25deg or 0.0002value"));
    }
    if (joint) {
      o.toleranceShare = 0.01 * ParseFiniteNumber(item.substr(0, item.size() - 1), "--tolerance", " (a share of each range, e.g. 5%)");
    } else if (ends("value")) {
      o.toleranceValue = ParseFiniteNumber(item.substr(0, item.size() - 5), "--tolerance", " (a half-width in the parameter's unit)");
    } else {
      o.toleranceDeg = ParseFiniteNumber(ends("deg") ? item.substr(0, item.size() - 3) : item, "--tolerance",
                                         " (a half-width in deg, e.g. 0.25 or 0.25deg, or 0.0002value)");
    }
  }
  // --grid N or N1,N2
  if (!line.grid.empty()) {
    std::vector<int> counts;
    for (const std::string& item : SplitCommaList(line.grid, "--grid", joint ? "4,4" : "5")) {
      const double n = ParseFiniteNumber(item, "--grid", " (a count of values)");
      if (n != std::floor(n) || n < 3 || n > 50) throw InputError("--grid: each count must be a whole number from 3 to 50, got " + item);
      counts.push_back(static_cast<int>(n));
    }
    if (counts.size() > (joint ? 2u : 1u)) throw InputError("--grid: give " + std::string(joint ? "N or N1,N2" : "one count") + ", got " + line.grid);
    o.gridPoints = counts[0];
    o.jointGrid = {counts[0], counts.back()};
  }
  if (line.params.size() != line.ranges.size()) {
    throw InputError("--range: give one LO,HI per --param (" + std::to_string(line.params.size()) + " --param, " +
                     std::to_string(line.ranges.size()) + " --range)");
  }
  for (std::size_t i = 0; i < line.params.size(); ++i) o.params.push_back(ParseRange(line.params[i], line.ranges[i], "--range"));
  return o;
}

}  // namespace repose
