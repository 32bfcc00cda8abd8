#pragma once
/// The sweep's files in DIR: table3.csv, fit.json, plot.svg and report.md, all four rewritten
/// (atomically) from every finished case, so an interrupted sweep still leaves a consistent set.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/sweep_fit.h"
#include "sweep/sweep_table.h"

namespace repose {

struct SweepOutputsInput {
  std::vector<Table3Row> rows;         ///< finished cases, any order (they are sorted)
  std::string settings;                ///< how the sweep was run, one line
  std::int64_t casesPlanned = 0;
  std::vector<std::string> unfinished; ///< one line per case that failed or is still to run
  double sweepSeconds = 0.0;           ///< (unit: s)
  std::string machine;                 ///< MachineDescription()
  std::vector<Table3Row> baseline;     ///< another sweep's rows to compare against (--compare); may be empty
  std::string baselineName;            ///< where they come from, as the report names them
  bool ownGrain = false;               ///< the scene gives its own grain: one case group (sweep_grain.h)
};

/// fit.json text: our fit by the paper's rule (top-level a2, a1, a0, r2, n, with null coefficients
/// and a reason when they cannot be fitted), our fit of the top-of-grain reading ("top_of_grain"),
/// the paper's table refitted ("paper") and the paper's printed fit.
std::string FitJsonText(const QuadraticFit& ours, const QuadraticFit& oursTop, const QuadraticFit& paper);

/// Our fit over the rows' (d/d_max, angle by `reading`); rows without that reading are left out.
QuadraticFit FitRows(const std::vector<Table3Row>& rows, EAngleReading reading = EAngleReading::Centre);

/// Writes the four files into `dir`. Throws InputError when one cannot be written.
void WriteSweepOutputs(const std::filesystem::path& dir, const SweepOutputsInput& input);

}  // namespace repose
