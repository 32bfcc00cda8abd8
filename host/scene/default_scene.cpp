// The paper's scene text. CMake embeds host/scenes/paper_repose.toml as a raw string at configure
// time, so the file in the repository is the one source of truth for `repose scene` and `repose run`.

#include "scene/scene_file.h"

#include "paper_repose_toml.h"  // generated: cPaperReposeToml

namespace repose {

std::string_view DefaultSceneText() { return cPaperReposeToml; }

}  // namespace repose
