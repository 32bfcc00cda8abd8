#pragma once
/// The report's comparisons with uncertainty: both readings of our angle against the paper's
/// repetitions, per d, and this sweep against another one (--compare). Each difference of means
/// carries its 95% half-width from the runs' own scatter (Welch), and the number of runs.

#include <string>

#include "sweep/sweep_report.h"

namespace repose {

/// "## Two readings beside the paper": per d, both readings' means against the paper's, and the
/// reading's own effect (top - centre over the same runs).
void TwoReadingsSection(std::string& md, const ReportInput& input);

/// "## Against <baseline>": per d (one row for a scene's own grain), this sweep minus the baseline
/// by each reading; nothing when input.baseline is empty.
void BaselineSection(std::string& md, const ReportInput& input);

}  // namespace repose
