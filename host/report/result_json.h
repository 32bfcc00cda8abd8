#pragma once
/// DIR/result.json (docs/design.md section 6): its text, which the run writes atomically
/// (common/files.h).

#include <string>

#include "report/run_report.h"
#include "scene/scene_file.h"

namespace repose {

/// The JSON text of a report: the stable keys of docs/design.md section 6 plus build, seed, status and
/// an echo of the effective scene.
std::string ResultJsonText(const RunReport& report, const SceneFile& file);

}  // namespace repose
