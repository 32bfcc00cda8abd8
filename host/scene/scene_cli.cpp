#include "scene/scene_cli.h"

#include <cstdio>
#include <string_view>

#include "common/exit_codes.h"
#include "scene/scene_file.h"

namespace repose {

CLI::App* AddSceneCommand(CLI::App& app) {
  return app.add_subcommand("scene", "Print the default (paper) scene as TOML");
}

int PrintDefaultScene() {
  const std::string_view text = DefaultSceneText();
  std::fwrite(text.data(), 1, text.size(), stdout);
  return cExitOk;
}

}  // namespace repose
