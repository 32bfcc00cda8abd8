#pragma once
/// The short summary a run prints on stdout: what ran, how fast, what it found, what it wrote.

#include <cstdio>
#include <string>

#include "report/run_report.h"
#include "scene/scene_file.h"

namespace repose {

/// Prints a few lines to `out`; `outDir` prefixes the file names.
void PrintSummary(std::FILE* out, const RunReport& report, const SceneFile& file, const std::string& outDir);

}  // namespace repose
