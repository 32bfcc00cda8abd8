#pragma once
/// report.md: the sweep's Table 3 and fit beside the paper's, point by point, by both readings
/// of the angle, beside another sweep when one is given, with the machine, the build and the time
/// it took.

#include <cstdint>
#include <string>
#include <vector>

#include "report/machine.h"
#include "sweep/sweep_report_parts.h"

namespace repose {

/// The Markdown text.
std::string ReportMarkdownText(const ReportInput& input);

}  // namespace repose
