#include "scene/model_presets.h"

#include <CLI/CLI.hpp>

#include "common/input_error.h"

namespace repose {

std::vector<std::string> ModelPresetNames() { return {"edem", "edem27", "liggghts"}; }

std::vector<std::string> ModelPresetOverrides(const std::string& name) {
  // EDEM's documentation (Hertz-Mindlin (no slip) and Standard Rolling Friction, help.altair.com)
  // writes both the Coulomb limit and the rolling torque with F_n, the Hertz part it defines
  // beside the damping force F_nd, and R_i from the contact point to the centre of mass.
  // LIGGGHTS 3.8: rolling from kn dn (the Hertz part), Coulomb from the total normal force.
  // Neither preset names model.damping_step: LIGGGHTS's velocity Verlet (fix nve) hands its pair
  // styles the half-step velocity, as ours does, and EDEM's documentation does not state its
  // integrator, so both keep the default (and the scenes of finished preset runs keep their bytes).
  if (name == "edem")
    return {"model.rolling=edem_cdt", "model.rolling_lever=body", "model.rolling_normal_force=elastic",
            "model.coulomb_normal_force=elastic"};
  // The paper's EDEM 2.7 runs as far as its text and EDEM's documentation say how they differ from
  // the design's defaults: the rolling lever R_i from the grain's centre of mass. Everything else
  // stays the default, so that each run differs from the default table by that one choice.
  if (name == "edem27") return {"model.rolling_lever=body"};
  if (name == "liggghts")
    return {"model.rolling=liggghts_cdt", "model.rolling_lever=sphere", "model.rolling_normal_force=elastic",
            "model.coulomb_normal_force=total"};
  throw InputError("--model: must be edem, edem27 or liggghts, got \"" + name + "\"");
}

void AddModelOption(CLI::App& command, std::string& outName, std::vector<std::string>& ioOverrides) {
  command
      .add_option("--model", outName,
                  "Set the [model] table to one code's choices: edem (EDEM's standard rolling model, the lever from "
                  "the body's centre of mass), edem27 (the paper's EDEM 2.7 runs: the design's defaults with only the "
                  "rolling lever from the grain's centre of mass) or liggghts (LIGGGHTS 3.8's `rolling_friction cdt`: the relative spin "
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
