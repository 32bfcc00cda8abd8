// A case is the same `repose run` command line every time, and its scene is parsed here exactly as
// the case will parse it, so that the effective scene (scene.toml) can tell whether a finished case
// in DIR is one of this batch's.

#include "batch/batch_case.h"

#include <nlohmann/json.hpp>

#include "batch/finished_runs.h"
#include "common/files.h"
#include "common/input_error.h"
#include "scene/scene_file.h"

namespace repose {

namespace fs = std::filesystem;

SceneFile ParseBatchScene(const std::string& scenePath, const std::vector<std::string>& overrides) {
  return scenePath.empty() ? ParseSceneText(DefaultSceneText(), "paper_repose.toml", overrides)
                           : LoadSceneFile(scenePath, overrides);
}

void RejectBatchKeys(const std::vector<std::string>& overrides, const std::string& noun) {
  for (const std::string& setting : overrides) {
    const std::string key = setting.substr(0, setting.find('='));
    if (key == "repose.d") throw InputError("--set repose.d: the " + noun + " sets d for each case; use --d (in mm)");
    if (key == "simulation.seed") {
      throw InputError("--set simulation.seed: the " + noun + " sets the seed for each case; use --seeds");
    }
  }
}

std::vector<std::string> CaseOverrides(const std::vector<std::string>& user, const std::vector<std::string>& own) {
  std::vector<std::string> overrides{"simulation.threads=1"};
  overrides.insert(overrides.end(), user.begin(), user.end());
  overrides.insert(overrides.end(), own.begin(), own.end());
  return overrides;
}

BatchCase PlanRunCase(const std::string& scenePath, const std::vector<std::string>& overrides, const fs::path& casesDir,
                      std::string name, std::string label, SceneFile* outFile) {
  BatchCase c;
  c.dir = casesDir / name;
  c.name = std::move(name);
  c.label = std::move(label);
  SceneFile file = ParseBatchScene(scenePath, overrides);
  c.effectiveToml = file.effectiveToml;
  c.args.push_back("run");
  if (!scenePath.empty()) c.args.push_back(scenePath);
  for (const std::string& setting : overrides) {
    c.args.push_back("--set");
    c.args.push_back(setting);
  }
  c.args.insert(c.args.end(), {"--out", c.dir.string(), "--no-progress"});
  if (outFile != nullptr) *outFile = std::move(file);
  return c;
}

std::optional<CaseResult> ReadCaseResult(const BatchCase& c, bool failedRunsCount, std::string& outWhy) {
  const fs::path path = c.dir / "result.json";
  std::error_code error;
  if (!fs::exists(path, error)) {
    outWhy = "no result.json";
    return std::nullopt;
  }
  nlohmann::json result;
  try {
    result = nlohmann::json::parse(ReadWholeFile(path));
  } catch (const nlohmann::json::exception&) {
    outWhy = "result.json is not JSON";
    return std::nullopt;
  }
  const std::string end = result.is_object() ? result.value("end", std::string()) : std::string();
  const bool failed = end == "failed" || end == "refused";
  if (end != "completed" && !(failed && failedRunsCount)) {
    outWhy = "the run did not complete";
    return std::nullopt;
  }
  const auto number = [&](const char* key) -> std::optional<double> {
    const auto found = result.find(key);
    if (found == result.end() || !found->is_number()) return std::nullopt;
    return found->get<double>();
  };
  CaseResult out;
  out.failed = failed;
  out.refused = end == "refused";
  if (failed) out.failure = result.value("failure", std::string("failed"));
  const std::optional<double> alphaX = number("alpha_x_deg"), alphaZ = number("alpha_z_deg"),
                              alpha = number("alpha_deg");
  if (!failed) {
    if (!alphaX || !alphaZ || !alpha) {
      outWhy = "result.json has no pile angle";
      return std::nullopt;
    }
    out.alphaXDeg = *alphaX;
    out.alphaZDeg = *alphaZ;
    out.alphaDeg = *alpha;
  }
  out.alphaFitDeg = number("alpha_fit_deg");
  if (const std::optional<double> excluded = number("excluded_grains")) {
    out.excludedGrains = static_cast<std::int64_t>(*excluded);
  }
  out.bulkDensity = number("bulk_density_kg_m3");
  out.fillHeight = number("fill_height_m");
  out.fillMass = number("fill_mass_kg");
  out.pileTopHeight = number("pile_top_height_m");
  out.footprintDiameter = number("pile_footprint_diameter_m");
  out.strayShare = number("stray_share");
  out.wallSeconds = number("wall_s");
  out.cpuSeconds = number("cpu_s");
  out.steps = number("steps").value_or(0.0);
  out.sphereSteps = out.steps * number("spheres").value_or(0.0);
  out.simulatedSeconds = number("simulated_s").value_or(0.0);
  const auto rest = result.find("stopped_at_rest");
  out.stoppedAtRest = rest != result.end() && rest->is_boolean() && rest->get<bool>();
  out.reusedFrom = ReusedFrom(c.dir);
  for (const auto& [key, value] : result.items())
    if (value.is_number()) out.numbers[key] = value.get<double>();
  return out;
}

}  // namespace repose
