#include "run/run_cli.h"

#include <algorithm>

#include "common/input_error.h"
#include "scene/model_presets.h"

namespace repose {

CLI::App* AddRunCommand(CLI::App& app, RunCommandLine& line) {
  RunCommandOptions& o = line.options;
  CLI::App* run = app.add_subcommand("run", "Run one scene and write DIR/result.json (no SCENE: the paper's scene)");
  run->add_option("scene", o.scenePath, "Scene file (TOML); see `repose scene` for the format");
  run->add_option("--set", o.overrides,
                  "Override a scene key before the scene is read: KEY=VALUE with KEY a dotted path, e.g. "
                  "repose.d=0.0038, simulation.threads=1, bodies[0].radius=0.002; repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  AddModelOption(*run, line.model, o.overrides);
  line.out = run->add_option("--out", o.run.outDir, "Output directory")->capture_default_str();
  run->add_flag("--no-progress", line.noProgress, "Never show the progress line (it shows only on a terminal anyway)");
  run->add_option("--resume", line.resumeDir,
                  "Continue the run stopped in DIR from DIR/checkpoint.bin, bit for bit: its scene is DIR/scene.toml "
                  "(no SCENE or --out with it; --set simulation.threads=N may change the thread count)")
      ->type_name("DIR");
  return run;
}

RunCommandOptions RunCommandOptionsOf(const RunCommandLine& line) {
  RunCommandOptions o = line.options;
  o.run.progress = !line.noProgress;
  if (line.resumeDir.empty()) return o;
  const bool threadsOnly = std::all_of(o.overrides.begin(), o.overrides.end(), [](const std::string& s) {
    return s.rfind("simulation.threads=", 0) == 0;
  });
  if (!o.scenePath.empty() || !threadsOnly || line.out->count() > 0) {
    throw InputError("--resume " + line.resumeDir + ": the scene is the one in DIR/scene.toml; give no SCENE or --out "
                     "with it, and --set only simulation.threads (the one key that changes no bit)");
  }
  o.scenePath = line.resumeDir + "/scene.toml";
  o.run.outDir = line.resumeDir;
  o.run.resume = true;
  return o;
}

}  // namespace repose
