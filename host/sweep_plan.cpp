// The sweep's cases. A case is the same `repose run` command line every time, and its scene is
// parsed here exactly as the case will parse it, so that the effective scene (scene.toml) can tell
// whether a finished case in DIR is one of this sweep's.

#include "sweep_plan.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "input_error.h"
#include "scene_file.h"
#include "sweep_text.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> SplitList(const std::string& text, const std::string& option, const char* example) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty()) throw InputError(option + ": empty item in \"" + text + "\"; expected a list like " + example);
    items.push_back(item);
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

/// The keys the sweep sets itself; a --set of one of them would be overridden for every case.
void RejectSweepKeys(const std::vector<std::string>& overrides) {
  for (const std::string& setting : overrides) {
    const std::string key = setting.substr(0, setting.find('='));
    if (key == "repose.d") throw InputError("--set repose.d: the sweep sets d for each case; use --d (in mm)");
    if (key == "simulation.seed") {
      throw InputError("--set simulation.seed: the sweep sets the seed for each case; use --seeds");
    }
  }
}

SceneFile ParseScene(const std::string& scenePath, const std::vector<std::string>& overrides) {
  return scenePath.empty() ? ParseSceneText(DefaultSceneText(), "paper_repose.toml", overrides)
                           : LoadSceneFile(scenePath, overrides);
}

std::string JoinList(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ",") + item;
  return text;
}

}  // namespace

void CheckSweepInput(const SweepOptions& options) {
  if (options.dMm.empty()) throw InputError("--d: no d values");
  if (options.seeds.empty()) throw InputError("--seeds: no seeds");
  if (options.jobs < 1) throw InputError("--jobs: must be >= 1, got " + std::to_string(options.jobs));
  RejectSweepKeys(options.overrides);
  if (!ParseScene(options.scenePath, options.overrides).repose) {
    throw InputError((options.scenePath.empty() ? std::string("scene") : options.scenePath) +
                     ": has no [repose] table; the sweep runs the repose test");
  }
}

std::vector<SweepCase> PlanSweepCases(const SweepOptions& options, const fs::path& casesDir) {
  std::vector<SweepCase> plan;
  for (const std::uint64_t seed : options.seeds) {
    for (const double dMm : options.dMm) {
      SweepCase c;
      c.dMm = dMm;
      c.seed = seed;
      c.name = CaseDirName(dMm, seed);
      c.dir = casesDir / c.name;
      // Threads first, so that a user's --set simulation.threads=N still wins; d and seed last, so
      // that they are the sweep's. 15 digits print 7.6 mm as 0.0076, the value the scene validates.
      std::vector<std::string> overrides{"simulation.threads=1"};
      overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
      overrides.push_back("repose.d=" + FormatG(dMm / 1000.0, 15));
      overrides.push_back("simulation.seed=" + std::to_string(seed));
      SceneFile file = ParseScene(options.scenePath, overrides);
      c.dOverDmax = file.repose->d / (2.0 * file.repose->sphereRadius);
      c.effectiveToml = std::move(file.effectiveToml);
      c.args.push_back("run");
      if (!options.scenePath.empty()) c.args.push_back(options.scenePath);
      for (const std::string& setting : overrides) {
        c.args.push_back("--set");
        c.args.push_back(setting);
      }
      c.args.insert(c.args.end(), {"--out", c.dir.string(), "--no-progress"});
      plan.push_back(std::move(c));
    }
  }
  return plan;
}

std::optional<Table3Row> ReadCompletedCase(const SweepCase& c, std::string& outWhy) {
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
  if (!result.is_object() || result.value("end", std::string()) != "completed") {
    outWhy = "the run did not complete";
    return std::nullopt;
  }
  const auto number = [&](const char* key) -> std::optional<double> {
    const auto found = result.find(key);
    if (found == result.end() || !found->is_number()) return std::nullopt;
    return found->get<double>();
  };
  const std::optional<double> alphaX = number("alpha_x_deg"), alphaZ = number("alpha_z_deg"),
                              alpha = number("alpha_deg");
  if (!alphaX || !alphaZ || !alpha) {
    outWhy = "result.json has no pile angle";
    return std::nullopt;
  }
  Table3Row row;
  row.dMm = c.dMm;
  row.dOverDmax = c.dOverDmax;
  row.alphaXDeg = *alphaX;
  row.alphaZDeg = *alphaZ;
  row.alphaMeanDeg = *alpha;
  row.repetition = static_cast<std::int64_t>(c.seed);
  row.alphaFitDeg = number("alpha_fit_deg");
  if (const std::optional<double> excluded = number("excluded_grains")) {
    row.excludedGrains = static_cast<std::int64_t>(*excluded);
  }
  row.wallSeconds = number("wall_s");
  return row;
}

std::string CaseLabel(const SweepCase& c) { return "d = " + FormatG(c.dMm, 6) + " mm, seed " + std::to_string(c.seed); }

std::string SweepSettingsLine(const SweepOptions& options) {
  std::vector<std::string> d, seeds;
  for (const double v : options.dMm) d.push_back(FormatG(v, 6));
  for (const std::uint64_t s : options.seeds) seeds.push_back(std::to_string(s));
  std::string line = "repose sweep";
  line += options.scenePath.empty() ? "" : " " + options.scenePath;
  line += " --d " + JoinList(d) + " --seeds " + JoinList(seeds);
  for (const std::string& setting : options.overrides) line += " --set " + setting;
  if (options.scenePath.empty()) line += " (the paper's scene)";
  return line;
}

std::vector<double> PaperDValuesMm() { return {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 7.6}; }

std::vector<double> ParseDListMm(const std::string& text, const std::string& option) {
  std::vector<double> values;
  for (const std::string& item : SplitList(text, option, "0,1,7.6 (mm)")) {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (end != item.c_str() + item.size() || !std::isfinite(value)) {
      throw InputError(option + ": not a number of mm, got \"" + item + "\"");
    }
    if (value < 0.0) throw InputError(option + ": d must be >= 0 mm, got " + item);
    // The case directory and --set repose.d carry 6 significant digits; keep exactly those.
    values.push_back(std::strtod(FormatG(value, 6).c_str(), nullptr));
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::vector<std::uint64_t> ParseSeedList(const std::string& text, const std::string& option) {
  std::vector<std::uint64_t> values;
  for (const std::string& item : SplitList(text, option, "1,2,3")) {
    const bool digits = std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; });
    errno = 0;
    const unsigned long long value = digits ? std::strtoull(item.c_str(), nullptr, 10) : 0;
    if (!digits || errno == ERANGE) throw InputError(option + ": not a non-negative integer seed, got \"" + item + "\"");
    values.push_back(value);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::string CaseDirName(double dMm, std::uint64_t seed) { return "d" + FormatG(dMm, 6) + "_s" + std::to_string(seed); }

}  // namespace repose
