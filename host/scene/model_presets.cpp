#include "scene/model_presets.h"

#include <CLI/CLI.hpp>

#include "common/input_error.h"

namespace repose {

std::vector<std::string> ModelPresetNames() { return {"edem", "liggghts"}; }

std::vector<std::string> ModelPresetOverrides(const std::string& name) {
  if (name == "edem") return {"model.rolling=edem_cdt", "model.rolling_lever=body"};
  if (name == "liggghts") return {"model.rolling=liggghts_cdt", "model.rolling_lever=sphere"};
  throw InputError("--model: must be edem or liggghts, got \"" + name + "\"");
}

void AddModelOption(CLI::App& command, std::string& outName, std::vector<std::string>& ioOverrides) {
  command
      .add_option("--model", outName,
                  "Set the [model] table to one code's choices: edem (EDEM's standard rolling model, the lever from "
                  "the body's centre of mass) or liggghts (LIGGGHTS 3.8's `rolling_friction cdt`: the relative spin "
                  "and R*); a --set model.KEY=VALUE changes one of them")
      ->type_name("NAME")
      ->check(CLI::IsMember(ModelPresetNames()));
  command.parse_complete_callback([&outName, &ioOverrides] {
    if (outName.empty()) return;
    const std::vector<std::string> preset = ModelPresetOverrides(outName);
    ioOverrides.insert(ioOverrides.begin(), preset.begin(), preset.end());
  });
}

}  // namespace repose
