#pragma once
/// The sweep of a scene of its own grain ([repose.grain]): no d axis, so its seeds are one case
/// group and there is no quadratic in d/d_max to fit; its fit.json, report.md and plot.svg give
/// the group's mean angle with its standard error over the seeds, by each reading.

#include <string>
#include <vector>

#include "stats/sample_stats.h"
#include "sweep/sweep_report_parts.h"
#include "sweep/sweep_table.h"

namespace repose {

/// The rows' angles by `reading` over the seeds (rows without that reading are left out).
SampleStats SeedStats(const std::vector<Table3Row>& rows, EAngleReading reading);

/// fit.json: the model (one case group, no quadratic), then per reading n, mean, sd, se, min and
/// max in deg (null with no runs).
std::string GrainFitJsonText(const std::vector<Table3Row>& rows);

/// report.md: the preamble, the angle over the seeds by each reading, every measurement and every run.
std::string GrainReportMarkdownText(const ReportInput& input);

/// plot.svg: each run's angle against its seed by both readings, the mean and its +-1 se band.
std::string GrainPlotSvgText(const std::vector<Table3Row>& rows, const std::string& note);

}  // namespace repose
