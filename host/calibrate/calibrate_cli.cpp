#include "calibrate/calibrate_cli.h"

#include "batch/case_lists.h"
#include "common/input_error.h"

namespace repose {

CLI::App* AddCalibrateCommand(CLI::App& app, CalibrateCommandLine& line) {
  CLI::App* c = app.add_subcommand(
      "calibrate",
      "Find the value of a scene parameter whose seed-mean angle of repose equals a measured one: a coarse grid over "
      "--range, then Illinois false position inside the bracket, early runs at a cheap setting of the fidelity map and "
      "the answer confirmed at the scene's own settings; each run a `repose run` child on one thread in DIR/cases. "
      "With --param twice, the iso-angle curve: the first parameter calibrated at values of the second. Writes "
      "DIR/calibration.json, calibrated.toml, curve.svg (iso.svg) and report.md. Resumable like sweep");
  CalibrateOptions& o = line.options;
  c->add_option("--target", o.targetDeg, "The measured angle of repose, deg")->required();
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
  c->add_option("--seeds", line.seeds, "Fill seeds, comma-separated: each value runs with each")
      ->type_name("LIST")
      ->capture_default_str();
  c->add_option("--tolerance", o.toleranceDeg, "How close to the target the angle must come, deg")->capture_default_str();
  c->add_option("--grid", o.gridPoints, "Values of the first coarse grid, ends included")->capture_default_str();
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
  if (line.params.size() != line.ranges.size()) {
    throw InputError("--range: give one LO,HI per --param (" + std::to_string(line.params.size()) + " --param, " +
                     std::to_string(line.ranges.size()) + " --range)");
  }
  for (std::size_t i = 0; i < line.params.size(); ++i) o.params.push_back(ParseRange(line.params[i], line.ranges[i], "--range"));
  return o;
}

}  // namespace repose
