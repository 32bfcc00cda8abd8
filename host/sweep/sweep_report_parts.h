#pragma once
/// The parts of report.md that a sweep of the paper's grain (d by d) and one of a scene's own grain
/// (one case group) share: the preamble and the tables of every measurement and of every run.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_fit.h"
#include "sweep/sweep_table.h"

namespace repose {

/// What report.md is made from (sweep_report.h; sweep_grain.h for a scene of its own grain).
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
  bool ownGrain = false;               ///< the scene gives its own grain: one case group, no d axis
};

/// `value` in `format`, or a dash.
std::string OrDash(const std::optional<double>& value, const char* format);

/// Rows of one d: keyed by d rounded to 1 um, since ours come from the command line, the paper's
/// from its table, and both say "7.6".
std::int64_t DKey(double dMm);

/// Mean and sample standard deviation, as "m ± s" in `format`; a dash with no values.
std::string MeanSd(const std::vector<double>& v, const char* format);

/// The runs finished, the settings, machine, build and wall time, the angle's definition (its
/// x axis in `angleNote`) and the cases not finished.
void Preamble(std::string& md, const ReportInput& input, const std::string& angleNote);

/// Each measurement's seed scatter at each d (or over the one group): its mean and one run's
/// standard deviation.
void MeasurementsSection(std::string& md, const ReportInput& input);

/// Every run, one row each.
void RunsSection(std::string& md, const ReportInput& input);

}  // namespace repose
