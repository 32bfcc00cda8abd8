#pragma once
/// Host-internal, for the sweep: its cases, each a `repose run` command line with the scene it
/// will run, and the rule that tells a finished case.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep.h"
#include "sweep_table.h"

namespace repose {

/// One (d, seed) of the sweep.
struct SweepCase {
  double dMm = 0.0;                 ///< (unit: mm)
  std::uint64_t seed = 1;
  std::string name;                 ///< directory under DIR/cases
  std::filesystem::path dir;
  double dOverDmax = 0.0;           ///< as the case's scene has it: d / (2 sphere_radius)
  std::vector<std::string> args;    ///< `repose run ...` arguments
  std::string effectiveToml;        ///< the scene the case runs, as `repose run` writes scene.toml
};

/// Checks what does not need the cases: the lists are not empty, jobs >= 1, no --set of a key the
/// sweep sets itself, and a scene with [repose]. Throws InputError.
void CheckSweepInput(const SweepOptions& options);

/// Every (d, seed), seed by seed, all d for each: a sweep stopped half way already has a whole
/// curve to plot. Parses each case's scene, so bad input fails before anything runs. Throws InputError.
std::vector<SweepCase> PlanSweepCases(const SweepOptions& options, const std::filesystem::path& casesDir);

/// The case's row from its result.json, or empty (with `outWhy`) when it is not a completed run
/// with a pile angle.
std::optional<Table3Row> ReadCompletedCase(const SweepCase& sweepCase, std::string& outWhy);

/// "d = 7.6 mm, seed 2".
std::string CaseLabel(const SweepCase& sweepCase);

/// The command that reproduces the sweep's table (--jobs and --out do not change it).
std::string SweepSettingsLine(const SweepOptions& options);

}  // namespace repose
