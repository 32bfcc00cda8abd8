#pragma once
/// DIR/result.json (docs/design.md section 6), written atomically: a reader sees the old file or the
/// whole new one, never half of it.

#include <filesystem>
#include <string>

#include "run/run_report.h"
#include "scene/scene_file.h"

namespace repose {

/// The JSON text of a report: the stable keys of docs/design.md section 6 plus build, seed, status and
/// an echo of the effective scene.
std::string ResultJsonText(const RunReport& report, const SceneFile& file);

/// Writes `text` to `path` through a temporary file in the same directory and a rename.
/// Throws InputError when it cannot.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace repose
