#include "calibrate/cheap_fidelity.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/files.h"
#include "common/input_error.h"
#include "common/text_format.h"
#include "fidelity/fidelity_plan.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

/// The pick of a fidelity map (its fidelity.json at `path`); none when the pick is the reference itself.
std::optional<CheapFidelity> FromMap(const std::string& path, const std::vector<std::uint64_t>& seeds) {
  nlohmann::json map;
  try {
    map = nlohmann::json::parse(ReadWholeFile(path));
  } catch (const std::exception& error) {
    throw InputError("--fidelity " + path + ": not a fidelity map's fidelity.json (" + error.what() + ")");
  }
  const nlohmann::json& pick = map["pick"];
  if (!pick.is_object() || !pick["sets"].is_array()) {
    throw InputError("--fidelity " + path + ": the fidelity map has no pick yet (see its report.md)");
  }
  CheapFidelity cheap;
  cheap.name = pick.value("variant", std::string("pick"));
  for (const nlohmann::json& set : pick["sets"]) cheap.sets.push_back(set.get<std::string>());
  const std::size_t perD = pick.value("seeds_per_d", seeds.size());
  cheap.seeds.assign(seeds.begin(), seeds.begin() + static_cast<std::ptrdiff_t>(std::min(perD, seeds.size())));
  cheap.source = "the pick of the fidelity map " + path;
  cheap.dScale = pick.value("d_scale", 1.0);
  if (cheap.sets.empty() && cheap.seeds.size() == seeds.size()) return std::nullopt;  // the reference itself
  return cheap;
}

}  // namespace

std::optional<CheapFidelity> ResolveFidelity(const CalibrateOptions& o, const SceneFile& reference) {
  if (o.fidelity == "none") return std::nullopt;
  if (o.fidelity == "map") {
    if (!fs::exists(o.fidelityMap)) {
      SayLine(o.progress, "calibrate: no fidelity map at " + o.fidelityMap + "; every run at the scene's own settings");
      return std::nullopt;
    }
    return FromMap(o.fidelityMap, o.seeds);
  }
  if (o.fidelity.size() > 5 && o.fidelity.substr(o.fidelity.size() - 5) == ".json") return FromMap(o.fidelity, o.seeds);
  // A ladder variant, or several joined by '+', optionally " x1".
  std::string name = o.fidelity;
  bool oneSeed = false;
  if (name.size() > 3 && name.substr(name.size() - 3) == " x1") oneSeed = true, name.resize(name.size() - 3);
  const std::vector<FidelityVariant> ladder = SingleKnobVariants(reference);
  CheapFidelity cheap;
  cheap.name = o.fidelity;
  std::size_t begin = 0;
  while (begin <= name.size()) {
    const std::size_t plus = std::min(name.find('+', begin), name.size());
    const std::string part = name.substr(begin, plus - begin);
    begin = plus + 1;
    if (part == "reference") continue;
    const auto found = std::find_if(ladder.begin(), ladder.end(), [&](const FidelityVariant& v) { return v.name == part; });
    if (found == ladder.end()) {
      std::string known;
      for (std::size_t i = 1; i < ladder.size(); ++i) known += (i > 1 ? ", " : "") + ladder[i].name;
      throw InputError("--fidelity: no variant \"" + part + "\" in the fidelity ladder of this scene; it has " + known +
                       " (join with +, add \" x1\" for one seed), or give none, map or a fidelity.json");
    }
    cheap.sets.insert(cheap.sets.end(), found->sets.begin(), found->sets.end());
    cheap.dScale *= found->dScale;
  }
  cheap.seeds = o.seeds;
  if (oneSeed) cheap.seeds.resize(1);
  cheap.source = "--fidelity " + o.fidelity;
  if (cheap.sets.empty() && cheap.seeds.size() == o.seeds.size()) return std::nullopt;
  return cheap;
}

ScatterPrior MapScatter(const CalibrateOptions& o, const SceneFile& reference) {
  if (!fs::exists(o.fidelityMap) || o.params[0].key == "repose.d" || !reference.repose) return {};
  nlohmann::json map;
  try {
    map = nlohmann::json::parse(ReadWholeFile(o.fidelityMap));
  } catch (const std::exception&) {
    return {};
  }
  std::vector<std::string> others;
  for (const std::string& s : o.overrides)
    if (s.rfind("repose.d=", 0) != 0) others.push_back(s);
  if (!map["overrides"].is_array() || map["overrides"].get<std::vector<std::string>>() != others) return {};
  if (map.value("scene", std::string()) != (o.scenePath.empty() ? std::string("the paper's scene") : o.scenePath)) return {};
  if (!map["variants"].is_array() || map["variants"].empty()) return {};
  const double dMm = reference.repose->d * 1000.0;
  for (const nlohmann::json& point : map["variants"][0]["by_d"]) {
    if (std::fabs(point.value("d_mm", -1.0) - dMm) > 1e-6) continue;
    const double runs = point.value("runs", 0.0);
    if (runs >= 2.0) return {point.value("sd_deg", 0.0), runs - 1.0};
  }
  return {};
}

void CheckCheap(const CalibrateOptions& o, const CheapFidelity& cheap) {
  std::vector<std::string> withCheap = o.overrides;
  withCheap.insert(withCheap.end(), cheap.sets.begin(), cheap.sets.end());
  ParseBatchScene(o.scenePath, withCheap);
  SayLine(o.progress, "calibrate: early runs at " + cheap.name + " (" + cheap.source + "), " + std::to_string(cheap.seeds.size()) +
                          " seed(s) a grid value; the answer rests on runs at the scene's own settings");
}

}  // namespace repose
