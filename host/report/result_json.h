#pragma once
/// DIR/result.json (docs/design.md section 6): its text, which the run writes atomically
/// (common/files.h).

#include <string>
#include <vector>

#include "report/run_report.h"
#include "scene/scene_file.h"

namespace repose {

/// The JSON text of a report: the stable keys of docs/design.md section 6 plus build, seed, status and
/// an echo of the effective scene.
std::string ResultJsonText(const RunReport& report, const SceneFile& file);

/// The keys of result.json that are measurements of the repose test (numbers a lab could read
/// too): what `repose calibrate --target NAME=VALUE` may name.
const std::vector<std::string>& ResultMeasurementKeys();

}  // namespace repose
