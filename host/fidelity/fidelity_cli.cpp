#include "fidelity/fidelity_cli.h"

#include "batch/case_lists.h"

namespace repose {

CLI::App* AddFidelityCommand(CLI::App& app, FidelityCommandLine& line) {
  CLI::App* fidelity = app.add_subcommand(
      "fidelity",
      "Error against run time: run the scene as given (the reference) and a ladder of cheaper settings of it (step, "
      "float contact law, rig scale, softer grain, a stop when the grains rest, coarser grains; then their best combinations) at each "
      "d and seed, each a `repose run` child on one thread in DIR/cases, and write DIR/fidelity.csv, fidelity.json "
      "(the cheapest setting within the tolerance at every d, as --set overrides), pareto.svg and report.md. "
      "Resumable like sweep");
  FidelityOptions& o = line.options;
  fidelity->add_option("--d", line.d,
                       "Centre distances IN MILLIMETRES, comma-separated (as for sweep; an error with a scene of its "
                       "own grain, whose seeds are the map's one group)")
      ->each([&line](const std::string&) { line.options.dGiven = true; })
      ->type_name("LIST")
      ->capture_default_str();
  fidelity->add_option("--seeds", line.seeds, "Fill seeds, comma-separated: each variant runs every d with each")
      ->type_name("LIST")
      ->capture_default_str();
  fidelity->add_option("--variants", line.variants,
                       "Ladder entries to run besides the reference, comma-separated (default: all): dt0.1, dt0.4, "
                       "dt0.6, dt0.8, float, scale0.4, scale0.6, scale0.8, G1e7, G3e6, G1e6, rest0.05, cg1.25, cg1.5, cg2; with "
                       "[repose.size] also size1, spread0.5")
      ->type_name("LIST");
  fidelity->add_flag("--no-combine", line.noCombine, "Run the single knobs only, no combinations");
  fidelity->add_option("--tolerance", o.toleranceDeg, "Largest 95% prediction bound of a fresh run's angle error (|bias| + t x its scatter, as the variant is used) at every d that the pick may have, deg")
      ->capture_default_str();
  AddBatchOptions(*fidelity, o, "Override a scene key for every case, the reference included (as for sweep); repeatable");
  return fidelity;
}

FidelityOptions FidelityOptionsOf(const FidelityCommandLine& line) {
  FidelityOptions o = line.options;
  o.dMm = ParseDListMm(line.d, "--d");
  o.seeds = ParseSeedList(line.seeds, "--seeds");
  o.combine = !line.noCombine;
  if (!line.variants.empty()) o.variants = SplitCommaList(line.variants, "--variants", "dt0.4,G3e6");
  return o;
}

}  // namespace repose
