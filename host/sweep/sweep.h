#pragma once
/// `repose sweep`: the paper's Table 3 cases (docs/design.md section 4), each a `repose run` child
/// process in DIR/cases/d<mm>_s<seed>, on the batch engine (batch/batch_runner.h). A scene of its
/// own grain ([repose.grain]) has no d axis: its seeds are one case group, DIR/cases/grain_s<seed>. Each case is
/// deterministic, so the table does not depend on how the cases were spread over processes.
/// Resumable: a case whose result.json says "completed" (for the same scene) is not run again.

#include <cstdint>
#include <string>
#include <vector>

#include "batch/batch_options.h"
#include "batch/batch_runner.h"
#include "batch/case_lists.h"

namespace repose {

struct SweepOptions : BatchOptions {
  SweepOptions() { outDir = "sweep"; }
  std::vector<double> dMm;              ///< centre distances (unit: mm); the paper's nine by default
  bool dGiven = false;                  ///< --d was on the command line (an error for a scene of its own grain)
  std::vector<std::uint64_t> seeds;     ///< fill seeds (the repetitions); 1, 2, 3 by default
  std::string comparePath;              ///< another sweep's table3.csv for the report to compare against; may be empty
};

/// The paper's d values: 0, 1, ..., 7 mm and 7.6 mm (unit: mm).
std::vector<double> PaperDValuesMm();

/// Runs the sweep and writes its files; prints a line per case to options.progress. Throws InputError for
/// bad input (found before any case starts). Returns the exit code (common/exit_codes.h): cExitOk every
/// case completed, cExitRunFailed some failed, the signal's when stopped.
int RunSweep(const SweepOptions& options);

}  // namespace repose
