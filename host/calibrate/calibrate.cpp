// `repose calibrate` on the batch engine: a search (calibration_search.h) asks for values, each
// value becomes one case per seed, the runner runs the cases not done yet and the search reads their
// angles. The plan only grows, and the search is deterministic in the angles, so a resumed
// calibration replays the same values and finds their runs done.

#include "calibrate/calibrate.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "batch/batch_runner.h"
#include "batch/case_lists.h"
#include "calibrate/calibration_outputs.h"
#include "common/input_error.h"
#include "common/text_format.h"
#include "fidelity/fidelity_plan.h"
#include "scene/scene_file.h"
#include "sweep/sweep.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

std::string Override(const std::string& key, double value) { return key + "=" + FormatG(value, 6); }

/// "interactions.0.rolling_friction" -> "rolling_friction": for labels.
std::string ShortKey(const std::string& key) {
  const std::size_t dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

/// A directory-safe form of a key: brackets become dots.
std::string DirKey(std::string key) {
  for (char& c : key)
    if (c == '[' || c == ']' || c == '/' || c == ' ') c = '.';
  return key;
}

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
  if (cheap.sets.empty() && cheap.seeds.size() == seeds.size()) return std::nullopt;  // the reference itself
  return cheap;
}

/// The cheap setting --fidelity names, or none.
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
  }
  cheap.seeds = o.seeds;
  if (oneSeed) cheap.seeds.resize(1);
  cheap.source = "--fidelity " + o.fidelity;
  if (cheap.sets.empty() && cheap.seeds.size() == o.seeds.size()) return std::nullopt;
  return cheap;
}

void CheckOptions(const CalibrateOptions& o) {
  if (o.params.empty()) throw InputError("--param: give the scene key to calibrate (e.g. --param interactions.0.rolling_friction)");
  if (o.params.size() > 2) throw InputError("--param: at most two (the second traces the iso-angle curve)");
  if (!std::isfinite(o.targetDeg) || o.targetDeg <= 0.0 || o.targetDeg >= 90.0) {
    throw InputError("--target: must be an angle in (0, 90) deg, got " + FormatG(o.targetDeg, 6));
  }
  if (!(o.toleranceDeg > 0.0)) throw InputError("--tolerance: must be > 0 deg, got " + FormatG(o.toleranceDeg, 6));
  if (o.seeds.empty()) throw InputError("--seeds: no seeds");
  if (o.gridPoints < 3) throw InputError("--grid: must be >= 3, got " + std::to_string(o.gridPoints));
  if (o.isoPoints < 2) throw InputError("--iso-points: must be >= 2, got " + std::to_string(o.isoPoints));
  if (o.jobs < 1) throw InputError("--jobs: must be >= 1, got " + std::to_string(o.jobs));
  for (const std::string& setting : o.overrides) {
    if (setting.substr(0, setting.find('=')) == "simulation.seed") {
      throw InputError("--set simulation.seed: the calibration sets the seed for each run; use --seeds");
    }
  }
  for (const CalibrateParam& p : o.params) {
    if (p.key == "simulation.seed") throw InputError("--param simulation.seed: the seed is not a parameter; use --seeds");
  }
  if (o.params.size() == 2 && o.params[0].key == o.params[1].key) throw InputError("--param: the two parameters are the same key");
}

/// The cases of one search step: each value at each seed of its fidelity.
struct StepCases {
  std::vector<std::vector<std::size_t>> byValue;  ///< plan indices per value of the step
};

class Calibration {
 public:
  Calibration(const CalibrateOptions& o, std::optional<CheapFidelity> cheap, BatchRunner& runner, CalibrationFiles& files)
      : mO(o), mCheap(std::move(cheap)), mRunner(runner), mFiles(files) {}

  /// Runs one search to its end; false when stopped by a signal or when runs could not be made.
  bool Search(std::size_t curve, const SearchSettings& settings) {
    CalibrationSearch search(settings);
    SearchStep step = search.Start();
    while (step.kind == SearchStep::EKind::Evaluate) {
      const StepCases cases = Plan(curve, step);
      mOutcome = mRunner.Run(mPlan, mWhat, mFiles, mState);
      if (mOutcome.stopSignal != 0) return false;
      std::vector<CalibrationPoint> points;
      for (std::size_t v = 0; v < step.values.size(); ++v) {
        CalibrationPoint p;
        p.value = step.values[v];
        p.fidelity = step.fidelity;
        for (const std::size_t i : cases.byValue[v]) {
          if (!mState.results[i]) return false;  // a run could not be made: the batch's closing lines say which
          if (mState.results[i]->failed) ++p.brokeRuns;
          else p.anglesDeg.push_back(mState.results[i]->alphaDeg);
        }
        points.push_back(p);
      }
      step = search.Next(points);
      CurveSearch& c = mFiles.Curves()[curve];
      c.history = search.History();
      if (step.kind == SearchStep::EKind::Done) c.answer = search.Answer();
      if (step.kind == SearchStep::EKind::Error) c.error = step.error;
      mFiles.Write(mState);
    }
    return true;
  }

  const BatchOutcome& Outcome() const { return mOutcome; }
  const BatchState& State() const { return mState; }
  void SetWhat(std::string what) { mWhat = std::move(what); }

 private:
  StepCases Plan(std::size_t curve, const SearchStep& step) {
    StepCases out;
    const CurveSearch& c = mFiles.Curves()[curve];
    const CalibrateParam& p = mO.params[0];
    const bool cheap = step.fidelity == EFidelity::Cheap;
    const std::vector<std::uint64_t>& seeds = cheap ? mCheap->seeds : mO.seeds;
    for (const double value : step.values) {
      std::vector<std::size_t> indices;
      for (const std::uint64_t seed : seeds) {
        std::vector<std::string> own = cheap ? mCheap->sets : std::vector<std::string>{};
        own.push_back(Override(p.key, value));
        std::string name = std::string(cheap ? "cheap" : "full") + "_" + DirKey(p.key) + "_" + FormatG(value, 6);
        std::string label = ShortKey(p.key) + " " + FormatG(value, 6);
        if (c.secondary) {
          own.push_back(Override(mO.params[1].key, *c.secondary));
          // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "_" + std::string here.
          name.append("_").append(DirKey(mO.params[1].key)).append("_").append(FormatG(*c.secondary, 6));
          label += ", " + ShortKey(mO.params[1].key) + " " + FormatG(*c.secondary, 6);
        }
        own.push_back("simulation.seed=" + std::to_string(seed));
        name += "_s" + std::to_string(seed);
        label += ", seed " + std::to_string(seed) + (cheap ? " (cheap: " + mCheap->name + ")" : "");
        const auto known = mIndex.find(name);
        if (known != mIndex.end()) {
          indices.push_back(known->second);
          continue;
        }
        mIndex[name] = mPlan.size();
        indices.push_back(mPlan.size());
        mPlan.push_back(PlanRunCase(mO.scenePath, CaseOverrides(mO.overrides, own), fs::path(mO.outDir) / "cases", name, label));
        mFiles.Keys().push_back({curve, value, step.fidelity, seed, step.phase});
      }
      out.byValue.push_back(indices);
    }
    return out;
  }

  const CalibrateOptions& mO;
  std::optional<CheapFidelity> mCheap;
  BatchRunner& mRunner;
  CalibrationFiles& mFiles;
  std::vector<BatchCase> mPlan;
  std::map<std::string, std::size_t> mIndex;
  BatchState mState;
  BatchOutcome mOutcome;
  std::string mWhat;
};

std::string AnswerLine(const CalibrateOptions& o, const CurveSearch& c) {
  const CalibrationAnswer& a = *c.answer;
  std::string line = o.params[0].key + " = " + FormatG(a.value, 4) + " (" + FormatG(a.intervalLo, 3) + " to " +
                     FormatG(a.intervalHi, 3) + " consistent with " + Format("%.2f", o.targetDeg) + " deg given the seed scatter)";
  if (!a.confirmed) line += ", not confirmed within the band at the scene's own settings";
  if (!a.converged) line += ", " + a.stopReason;
  return line;
}

}  // namespace

CalibrateParam ParseRange(const std::string& key, const std::string& text, const std::string& option) {
  std::vector<double> numbers;
  const std::string what = " (give LO,HI for --param " + key + ")";
  for (const std::string& item : SplitCommaList(text, option, "0.002,0.05")) {
    numbers.push_back(ParseFiniteNumber(item, option, what.c_str()));
  }
  if (numbers.size() != 2) throw InputError(option + ": give LO,HI (two numbers), got \"" + text + "\"");
  if (!(numbers[0] < numbers[1])) throw InputError(option + ": LO must be below HI, got \"" + text + "\"");
  return {key, numbers[0], numbers[1]};
}

int RunCalibrate(const CalibrateOptions& options) {
  CheckOptions(options);
  const SceneFile reference = ParseBatchScene(options.scenePath, options.overrides);
  if (!reference.repose) {
    throw InputError((options.scenePath.empty() ? std::string("scene") : options.scenePath) +
                     ": has no [repose] table; the calibration matches the repose test's angle");
  }
  // Each parameter must be a scene key that takes both ends of its range (bad keys fail here).
  for (const CalibrateParam& p : options.params) {
    std::vector<std::string> lo = options.overrides, hi = options.overrides;
    lo.push_back(Override(p.key, p.lo));
    hi.push_back(Override(p.key, p.hi));
    if (ParseBatchScene(options.scenePath, lo).effectiveToml == ParseBatchScene(options.scenePath, hi).effectiveToml) {
      throw InputError("--param " + p.key + ": setting it to " + FormatG(p.lo, 6) + " and " + FormatG(p.hi, 6) +
                       " gives the same scene; it is not a parameter of this scene");
    }
  }
  const std::optional<CheapFidelity> cheap = ResolveFidelity(options, reference);
  if (cheap) {
    std::vector<std::string> withCheap = options.overrides;
    withCheap.insert(withCheap.end(), cheap->sets.begin(), cheap->sets.end());
    ParseBatchScene(options.scenePath, withCheap);  // its keys must suit this scene
    SayLine(options.progress, "calibrate: early runs at " + cheap->name + " (" + cheap->source + "), " +
                                  std::to_string(cheap->seeds.size()) + " seed(s); the answer confirmed at the scene's own settings");
  }

  BatchRunner runner(options, "calibration", /*failedRunsCount=*/true);
  CalibrationFiles files(options, cheap, "");
  Calibration calibration(options, cheap, runner, files);

  SearchSettings settings;
  settings.lo = options.params[0].lo, settings.hi = options.params[0].hi;
  settings.targetDeg = options.targetDeg;
  settings.toleranceDeg = options.toleranceDeg;
  settings.gridPoints = options.gridPoints;
  settings.cheap = cheap.has_value();

  std::vector<std::optional<double>> secondaries{std::nullopt};
  if (options.params.size() == 2) {
    // The second parameter's grid, spaced as the search spaces the first.
    const CalibrateParam& q = options.params[1];
    SearchSettings grid;
    grid.lo = q.lo, grid.hi = q.hi;
    const bool log = LogScale(grid);
    const double a = log ? std::log10(q.lo) : q.lo, b = log ? std::log10(q.hi) : q.hi;
    secondaries.clear();
    for (int i = 0; i < options.isoPoints; ++i) {
      const double u = a + (b - a) * i / (options.isoPoints - 1);
      secondaries.push_back(CalibrationSearch::Snap(log ? std::pow(10.0, u) : u));
    }
  }
  for (const std::optional<double>& w : secondaries) files.Curves().push_back({w, {}, std::nullopt, "", options.targetDeg});
  calibration.SetWhat("a search of " + options.params[0].key +
                      (secondaries.size() > 1 ? " at " + std::to_string(secondaries.size()) + " values of " + options.params[1].key : ""));

  bool finished = true;
  for (std::size_t c = 0; c < secondaries.size() && finished; ++c) {
    finished = calibration.Search(c, settings);
  }

  const CurveSearch& first = files.Curves().front();
  if (finished && options.params.size() == 1 && first.answer) {
    std::vector<std::string> set = options.overrides;
    set.push_back(Override(options.params[0].key, first.answer->value));
    files.SetCalibratedToml(ParseBatchScene(options.scenePath, set).effectiveToml);
  }
  files.Write(calibration.State());
  SayLine(options.progress, runner.DoneLine(calibration.Outcome(), calibration.State()));
  const std::string dir = options.outDir + "/";
  if (finished) {
    if (options.params.size() == 1) {
      if (!first.answer) {
        SayLine(options.progress, "wrote  " + dir + "calibration.json, " + dir + "curve.svg, " + dir + "report.md");
        throw InputError("calibrate " + options.params[0].key + ": " + first.error);
      }
      SayLine(options.progress, "calibrate: " + AnswerLine(options, first));
      SayLine(options.progress, "wrote  " + dir + "calibration.json, " + dir + "calibrated.toml, " + dir + "curve.svg, " + dir +
                                    "report.md");
    } else {
      std::size_t found = 0;
      for (const CurveSearch& c : files.Curves()) found += c.answer ? 1 : 0;
      SayLine(options.progress, "calibrate: the " + Format("%.2f", options.targetDeg) + " deg curve has " + std::to_string(found) +
                                    " of " + std::to_string(files.Curves().size()) + " points in range (report.md)");
      SayLine(options.progress, "wrote  " + dir + "calibration.json, " + dir + "curve.svg, " + dir + "iso.svg, " + dir + "report.md");
    }
  }
  return runner.Finish(calibration.Outcome(), calibration.State());
}

}  // namespace repose
