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

#include "batch/batch_case.h"
#include "batch/batch_runner.h"
#include "batch/finished_runs.h"
#include "batch/growing_plan.h"
#include "calibrate/calibrate_params.h"
#include "calibrate/calibration_outputs.h"
#include "calibrate/joint_calibrate.h"
#include "common/files.h"
#include "common/input_error.h"
#include "common/text_format.h"
#include "fidelity/fidelity_plan.h"
#include "scene/scene_file.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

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
    cheap.dScale *= found->dScale;
  }
  cheap.seeds = o.seeds;
  if (oneSeed) cheap.seeds.resize(1);
  cheap.source = "--fidelity " + o.fidelity;
  if (cheap.sets.empty() && cheap.seeds.size() == o.seeds.size()) return std::nullopt;
  return cheap;
}

/// The overrides of one run at `value` of the parameter: the cheap setting's (a coarse-grained
/// one scales the grain's d with its radius, whether d is the parameter or the scene's), then the
/// value.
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

/// Finished runs under --reuse whose scene is this calibration's at some value of the parameter
/// and some seed (the same scene text, byte for byte, at either level): every such run is a draw
/// of the same response, so the fits take it (phase "known"; a grid or round run of the very same
/// scene replaces it).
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

/// The fidelity map's scatter of one run at the scene's own settings, as a prior, where the map
/// ran this very scene (its overrides but d) at this d: the reference's sd at that d with its
/// degrees of freedom. None when the parameter is d itself, or the map is elsewhere.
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

void CheckOptions(const CalibrateOptions& o) {
  if (o.params.empty()) throw InputError("--param: give the scene key to calibrate (e.g. --param interactions.0.rolling_friction)");
  if (o.params.size() > 2) throw InputError("--param: at most two (the second traces the iso-angle curve)");
  if (!std::isfinite(o.targetDeg) || o.targetDeg <= 0.0 || o.targetDeg >= 90.0) {
    throw InputError("--target: must be an angle in (0, 90) deg, got " + FormatG(o.targetDeg, 6));
  }
  if (o.toleranceDeg < 0.0 || o.toleranceValue < 0.0 || !(o.toleranceDeg > 0.0 || o.toleranceValue > 0.0)) {
    throw InputError("--tolerance: give a half-width > 0, in deg or in the parameter's unit (0.25deg, 0.0002value)");
  }
  if (o.maxRuns < 6) throw InputError("--max-runs: must be >= 6, got " + std::to_string(o.maxRuns));
  if (o.targetSdDeg >= 30.0) throw InputError("--target: the standard uncertainty " + FormatG(o.targetSdDeg, 6) + " deg is not a measurement's");
  if (o.gridPoints < 3) throw InputError("--grid: must be >= 3, got " + std::to_string(o.gridPoints));
  if (o.isoPoints < 2) throw InputError("--iso-points: must be >= 2, got " + std::to_string(o.isoPoints));
  CheckRunOptions(o);
  if (o.params.size() == 2 && o.params[0].key == o.params[1].key) throw InputError("--param: the two parameters are the same key");
}

class Calibration {
 public:
  Calibration(const CalibrateOptions& o, std::optional<CheapFidelity> cheap, double sceneD, BatchRunner& runner, CalibrationFiles& files)
      : mO(o), mCheap(std::move(cheap)), mSceneD(sceneD), mRunner(runner), mFiles(files) {}

  /// Runs one search to its end; false when stopped by a signal or when runs could not be made.
  bool Search(std::size_t curve, const SearchSettings& settings, const std::vector<SearchRun>& known) {
    CalibrationSearch search(settings);
    search.AddKnownRuns(known);
    SearchStep step = search.Start();
    bool budgetSaid = false;
    while (step.kind == SearchStep::EKind::Evaluate) {
      const std::vector<std::size_t> cases = Plan(curve, step);
      mOutcome = mRunner.Run(mPlan.Cases(), mWhat, mFiles, mState);
      if (mOutcome.stopSignal != 0) return false;
      std::vector<SearchRun> made;
      for (std::size_t k = 0; k < step.runs.size(); ++k) {
        const std::optional<CaseResult>& r = mState.results[cases[k]];
        if (!r) return false;  // a run could not be made: the batch's closing lines say which
        made.push_back({step.runs[k].value, step.fidelity, step.runs[k].seed,
                        r->failed ? std::nullopt : std::optional<double>(r->alphaDeg), step.phase});
      }
      step = search.Next(made);
      if (step.kind == SearchStep::EKind::Evaluate && step.phase != "answer" && mO.maxCpuHours > 0.0 && !budgetSaid &&
          mState.CpuSecondsMade() > 3600.0 * mO.maxCpuHours) {
        budgetSaid = true;
        step = search.Stop("the CPU budget (" + FormatG(mO.maxCpuHours, 3) + " h) ended before the 95% interval reached the tolerance");
      }
      CurveSearch& c = mFiles.Curves()[curve];
      c.history = GroupRuns(search.History());
      c.answer = search.Answer();
      if (step.kind == SearchStep::EKind::Error) c.error = step.error;
      mFiles.Write(mState);
    }
    return true;
  }

  const BatchOutcome& Outcome() const { return mOutcome; }
  const BatchState& State() const { return mState; }
  void SetWhat(std::string what) { mWhat = std::move(what); }

 private:
  /// The plan indices of a step's runs, planning those not planned yet.
  std::vector<std::size_t> Plan(std::size_t curve, const SearchStep& step) {
    std::vector<std::size_t> out;
    const CurveSearch& c = mFiles.Curves()[curve];
    const CalibrateParam& p = mO.params[0];
    const bool cheap = step.fidelity == EFidelity::Cheap;
    for (const PlannedRun& run : step.runs) {
      std::vector<std::string> own = RunOverrides(p, run.value, cheap ? &*mCheap : nullptr, mSceneD);
      std::string name = std::string(cheap ? "cheap" : "full") + "_" + DirKey(p.key) + "_" + FormatG(run.value, 6);
      std::string label = ShortKey(p.key) + " " + FormatG(run.value, 6);
      if (c.secondary) {
        own.push_back(Override(mO.params[1].key, *c.secondary));
        // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "_" + std::string here.
        name.append("_").append(DirKey(mO.params[1].key)).append("_").append(FormatG(*c.secondary, 6));
        label += ", " + ShortKey(mO.params[1].key) + " " + FormatG(*c.secondary, 6);
      }
      own.push_back("simulation.seed=" + std::to_string(run.seed));
      name += "_s" + std::to_string(run.seed);
      label += ", seed " + std::to_string(run.seed) + (cheap ? " (cheap: " + mCheap->name + ")" : "") + ", " + step.phase;
      const std::size_t planned = mPlan.Cases().size();
      out.push_back(mPlan.Add(mO.scenePath, CaseOverrides(mO.overrides, own), fs::path(mO.outDir) / "cases", name, label));
      if (mPlan.Cases().size() > planned) mFiles.Keys().push_back({curve, run.value, step.fidelity, run.seed, step.phase});
    }
    return out;
  }

  const CalibrateOptions& mO;
  std::optional<CheapFidelity> mCheap;
  double mSceneD = 0.0;  ///< the scene's repose.d (m)
  BatchRunner& mRunner;
  CalibrationFiles& mFiles;
  GrowingPlan mPlan;
  BatchState mState;
  BatchOutcome mOutcome;
  std::string mWhat;
};

std::string AnswerLine(const CalibrateOptions& o, const CurveSearch& c) {
  const CalibrationAnswer& a = *c.answer;
  std::string line = o.params[0].key + " = " + FormatG(a.value, 4) + ", 95% interval " + FormatG(a.lo95, 3) + " to " +
                     FormatG(a.hi95, 3) + " (+-" + Format("%.2f", a.halfWidthDeg) + " deg of angle; one run's scatter " +
                     Format("%.2f", a.sdRunDeg) + " deg)";
  if (!a.ownAnglesDeg.empty()) {
    double mean = 0.0;
    for (const double v : a.ownAnglesDeg) mean += v / static_cast<double>(a.ownAnglesDeg.size());
    line += "; its own runs " + Format("%.2f", mean) + " deg against " + Format("%.2f", a.meanLo) + " to " + Format("%.2f", a.meanHi) +
            " predicted";
  }
  if (!a.converged) line += "; " + a.stopReason;
  return line;
}

}  // namespace

int RunCalibrate(const CalibrateOptions& options) {
  if (options.targets.size() > 1) return RunJointCalibrate(options);
  CheckOptions(options);
  const SceneFile reference = ParseBatchScene(options.scenePath, options.overrides);
  if (!reference.repose) {
    throw InputError((options.scenePath.empty() ? std::string("scene") : options.scenePath) +
                     ": has no [repose] table; the calibration matches the repose test's angle");
  }
  CheckParamKeys(options);  // bad keys fail here, before any run
  const std::optional<CheapFidelity> cheap = ResolveFidelity(options, reference);
  if (cheap) {
    std::vector<std::string> withCheap = options.overrides;
    withCheap.insert(withCheap.end(), cheap->sets.begin(), cheap->sets.end());
    ParseBatchScene(options.scenePath, withCheap);  // its keys must suit this scene
    SayLine(options.progress, "calibrate: early runs at " + cheap->name + " (" + cheap->source + "), " +
                                  std::to_string(cheap->seeds.size()) + " seed(s) a grid value; the answer rests on runs at the scene's own settings");
  }

  BatchRunner runner(options, "calibration", /*failedRunsCount=*/true);
  const std::optional<CheapFidelity> cheapLevel = cheap && !cheap->sets.empty() ? cheap : std::nullopt;
  CalibrationFiles files(options, cheapLevel, "");
  const double sceneD = reference.repose->d;
  Calibration calibration(options, cheapLevel, sceneD, runner, files);

  SearchSettings settings;
  settings.lo = options.params[0].lo, settings.hi = options.params[0].hi;
  settings.targetDeg = options.targetDeg;
  settings.targetSdDeg = options.targetSdDeg;
  settings.toleranceDeg = options.toleranceDeg;
  settings.toleranceValue = options.toleranceValue;
  settings.gridPoints = options.gridPoints;
  settings.seeds = options.seeds;
  settings.maxRuns = options.maxRuns;
  // A cheap setting that only takes fewer seeds ("reference x1") is the scene's own: its runs are
  // full runs, one a grid value.
  settings.cheap = cheap && !cheap->sets.empty();
  settings.gridSeeds = options.gridSeeds > 0 ? options.gridSeeds : (cheap ? static_cast<int>(cheap->seeds.size()) : 1);
  settings.priorFull = MapScatter(options, reference);
  if (settings.priorFull.dof > 0.0) {
    SayLine(options.progress, "calibrate: one run's scatter at the scene's own settings from " + options.fidelityMap + ": " +
                                  Format("%.2f", settings.priorFull.sd) + " deg (" + FormatG(settings.priorFull.dof, 2) +
                                  " degrees of freedom), pooled with the calibration's own");
  }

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
    finished = calibration.Search(c, settings, KnownRuns(options, settings.cheap ? cheap : std::nullopt, secondaries[c], sceneD));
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
