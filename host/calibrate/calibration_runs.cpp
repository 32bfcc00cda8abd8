#include "calibrate/calibration_runs.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "batch/batch_case.h"
#include "batch/finished_runs.h"
#include "calibrate/calibrate_params.h"
#include "calibrate/calibration_search.h"
#include "common/files.h"
#include "scene/scene_file.h"

namespace repose {

namespace fs = std::filesystem;

std::vector<std::string> RunOverrides(const CalibrateParam& p, double value, const CheapFidelity* cheap, double sceneD) {
  std::vector<std::string> own = cheap ? cheap->sets : std::vector<std::string>{};
  const double scale = cheap ? cheap->dScale : 1.0;
  if (p.key == "repose.d") {
    own.push_back(Override(p.key, value * scale));
  } else {
    if (scale != 1.0) own.push_back(Override("repose.d", sceneD * scale));
    own.push_back(Override(p.key, value));
  }
  return own;
}

std::vector<SearchRun> KnownRuns(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap,
                                 const std::optional<double>& secondary, double sceneD) {
  std::vector<SearchRun> known;
  if (o.reuse.empty()) return known;
  std::vector<fs::path> dirs(o.reuse.begin(), o.reuse.end());
  const FinishedRuns finished(dirs);
  for (const auto& [text, dir] : finished.Runs()) {
    const std::optional<ReusedPoint> point = ReadReusedPoint(text, {o.params[0]});
    if (!point) continue;
    const double value = point->values[0];
    for (const EFidelity level : {EFidelity::Full, EFidelity::Cheap}) {
      if (level == EFidelity::Cheap && !cheap) continue;
      const double at = level == EFidelity::Cheap && o.params[0].key == "repose.d" ? value / cheap->dScale : value;
      std::vector<std::string> own = RunOverrides(o.params[0], at, level == EFidelity::Cheap ? &*cheap : nullptr, sceneD);
      if (secondary) own.push_back(Override(o.params[1].key, *secondary));
      own.push_back("simulation.seed=" + std::to_string(point->seed));
      if (ParseBatchScene(o.scenePath, CaseOverrides(o.overrides, own)).effectiveToml != text) continue;
      nlohmann::json result;
      try {
        result = nlohmann::json::parse(ReadWholeFile((dir / "result.json").string()));
      } catch (const std::exception&) {
        break;
      }
      if (result.value("failed", false) || !result["alpha_deg"].is_number()) break;
      known.push_back({CalibrationSearch::Snap(at), level, point->seed, result["alpha_deg"].get<double>(), "known"});
      break;
    }
  }
  return known;
}

}  // namespace repose
