#include "calibrate/calibrate_params.h"

#include <algorithm>

#include <toml++/toml.h>

#include "batch/batch_case.h"
#include "common/input_error.h"
#include "common/text_format.h"
#include "scene/scene_file.h"

namespace repose {

std::string Override(const std::string& key, double value) { return key + "=" + FormatG(value, 6); }

std::string ShortKey(const std::string& key) {
  const std::size_t dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string DirKey(std::string key) {
  for (char& c : key)
    if (c == '[' || c == ']' || c == '/' || c == ' ') c = '.';
  return key;
}

std::string TomlPath(const std::string& key) {
  std::string path;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t dot = std::min(key.find('.', begin), key.size());
    const std::string part = key.substr(begin, dot - begin);
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    path += index ? "[" + part + "]" : (path.empty() ? "" : ".") + part;
    begin = dot + 1;
  }
  return path;
}

void CheckRunOptions(const CalibrateOptions& o) {
  if (o.maxCpuHours < 0.0) throw InputError("--max-cpu-hours: must be >= 0, got " + FormatG(o.maxCpuHours, 6));
  if (o.seeds.empty()) throw InputError("--seeds: no seeds");
  if (o.jobs < 1) throw InputError("--jobs: must be >= 1, got " + std::to_string(o.jobs));
  for (const std::string& setting : o.overrides) {
    if (setting.substr(0, setting.find('=')) == "simulation.seed") {
      throw InputError("--set simulation.seed: the calibration sets the seed for each run; use --seeds");
    }
  }
  for (const CalibrateParam& p : o.params) {
    if (p.key == "simulation.seed") throw InputError("--param simulation.seed: the seed is not a parameter; use --seeds");
  }
}

void CheckParamKeys(const CalibrateOptions& o) {
  for (const CalibrateParam& p : o.params) {
    std::vector<std::string> lo = o.overrides, hi = o.overrides;
    lo.push_back(Override(p.key, p.lo));
    hi.push_back(Override(p.key, p.hi));
    if (ParseBatchScene(o.scenePath, lo).effectiveToml == ParseBatchScene(o.scenePath, hi).effectiveToml) {
      throw InputError("--param " + p.key + ": setting it to " + FormatG(p.lo, 6) + " and " + FormatG(p.hi, 6) +
                       " gives the same scene; it is not a parameter of this scene");
    }
  }
}

std::optional<ReusedPoint> ReadReusedPoint(const std::string& sceneText, const std::vector<CalibrateParam>& params) {
  toml::table scene;
  try {
    scene = toml::parse(sceneText);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const std::optional<std::int64_t> seed = scene.at_path("simulation.seed").value<std::int64_t>();
  if (!seed || *seed < 0) return std::nullopt;
  ReusedPoint point;
  point.seed = static_cast<std::uint64_t>(*seed);
  for (const CalibrateParam& p : params) {
    const std::optional<double> value = scene.at_path(TomlPath(p.key)).value<double>();
    if (!value || *value < p.lo || *value > p.hi) return std::nullopt;
    point.values.push_back(*value);
  }
  return point;
}

}  // namespace repose
