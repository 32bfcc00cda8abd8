#pragma once
/// report.md: the sweep's Table 3 and fit beside the paper's, point by point, by both readings
/// of the angle, beside another sweep when one is given, with the machine, the build and the time
/// it took.

#include <cstdint>
#include <string>
#include <vector>

#include "report/machine.h"
#include "sweep/sweep_fit.h"
#include "sweep/sweep_table.h"

namespace repose {

struct ReportInput {
  std::vector<Table3Row> ours;         ///< finished runs, sorted by d then seed
  QuadraticFit ourFit;
  QuadraticFit ourTopFit;              ///< the fit of the top-of-grain reading
  std::vector<Table3Row> paper;        ///< the paper's 27 runs
  QuadraticFit paperFit;               ///< refitted here from the paper's table
  std::string settings;                ///< how the sweep was run (scene, --set overrides), one line
  std::int64_t casesPlanned = 0;       ///< cases of the sweep, finished or not
  std::vector<std::string> unfinished; ///< "d = 7.6 mm, seed 2: failed (exit 3), see ..." per case
  double sweepSeconds = 0.0;           ///< wall-clock time of this invocation of the sweep (unit: s)
  std::string machine;                 ///< MachineDescription()
  std::string build;                   ///< dem::BuildConfigString()
  std::vector<Table3Row> baseline;     ///< another sweep's runs to compare against; may be empty
  std::string baselineName;            ///< as the report names them (the table3.csv path)
};

/// The Markdown text.
std::string ReportMarkdownText(const ReportInput& input);

}  // namespace repose
