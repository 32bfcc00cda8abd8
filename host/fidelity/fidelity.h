#pragma once
/// `repose fidelity`: the error of cheaper settings against run time. Runs the scene as given (the
/// reference) and a ladder of cheaper variants of it (fidelity_plan.h) at each d and seed, each a
/// `repose run` child on one thread through the batch engine (a scene of its own grain has no d:
/// its seeds are the map's one group), then combinations of the knobs that
/// kept the angle; writes DIR/fidelity.csv, fidelity.json, pareto.svg and report.md after every
/// case. Resumable and parallel exactly like `repose sweep`.

#include <cstdint>
#include <string>
#include <vector>

#include "batch/batch_options.h"

namespace repose {

/// The overrides (--set) hold for every case, the reference included.
struct FidelityOptions : BatchOptions {
  FidelityOptions() { outDir = "fidelity"; }
  std::vector<double> dMm{0.0, 3.8, 7.6};       ///< (unit: mm)
  bool dGiven = false;                 ///< --d was on the command line (an error for a scene of its own grain)
  /// The scene gives its own grain ([repose.grain]): no d axis, so the map's one group is its seeds,
  /// keyed d = 0 in dMm; set by RunFidelity from the scene.
  bool ownGrain = false;
  std::vector<std::uint64_t> seeds{1, 2, 3};
  std::vector<std::string> variants;   ///< ladder entries to run (empty: all)
  bool combine = true;                 ///< plan combinations once the single knobs are in
  double toleranceDeg = 0.5;           ///< largest 95% prediction bound of a fresh run's error at every d that a pick may have (unit: deg)
};

/// Runs the map and writes its files. Throws InputError for bad input (before any case starts).
/// Returns the exit code: 0, 3 when a case could not run (a variant whose physics fails is a
/// result, not a failure), 128 + signal when stopped.
int RunFidelity(const FidelityOptions& options);

}  // namespace repose
