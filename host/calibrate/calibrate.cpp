// `repose calibrate` on the batch engine: a search (calibration_search.h) asks for values, each
// value becomes one case per seed, the runner runs the cases not done yet and the search reads their
// angles. The plan only grows, and the search is deterministic in the angles, so a resumed
// calibration replays the same values and finds their runs done.

#include "calibrate/calibrate.h"

#include <cmath>
#include <filesystem>

#include "batch/batch_case.h"
#include "batch/batch_runner.h"
#include "batch/growing_plan.h"
#include "calibrate/calibrate_params.h"
#include "calibrate/calibration_outputs.h"
#include "calibrate/calibration_runs.h"
#include "calibrate/cheap_fidelity.h"
#include "calibrate/joint_calibrate.h"
#include "common/input_error.h"
#include "common/text_format.h"
#include "scene/scene_file.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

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

/// The settings of every search of the calibration.
SearchSettings SearchSettingsOf(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap, const SceneFile& reference) {
  SearchSettings settings;
  settings.lo = o.params[0].lo, settings.hi = o.params[0].hi;
  settings.targetDeg = o.targetDeg;
  settings.targetSdDeg = o.targetSdDeg;
  settings.toleranceDeg = o.toleranceDeg;
  settings.toleranceValue = o.toleranceValue;
  settings.gridPoints = o.gridPoints;
  settings.seeds = o.seeds;
  settings.maxRuns = o.maxRuns;
  // A cheap setting that only takes fewer seeds ("reference x1") is the scene's own: its runs are
  // full runs, one a grid value.
  settings.cheap = cheap && !cheap->sets.empty();
  settings.gridSeeds = o.gridSeeds > 0 ? o.gridSeeds : (cheap ? static_cast<int>(cheap->seeds.size()) : 1);
  settings.priorFull = MapScatter(o, reference);
  if (settings.priorFull.dof > 0.0) {
    SayLine(o.progress, "calibrate: one run's scatter at the scene's own settings from " + o.fidelityMap + ": " +
                            Format("%.2f", settings.priorFull.sd) + " deg (" + FormatG(settings.priorFull.dof, 2) +
                            " degrees of freedom), pooled with the calibration's own");
  }
  return settings;
}

/// The second parameter's values, one a search, spaced as the search spaces the first; one search
/// (no value) with one parameter.
std::vector<std::optional<double>> SecondaryValues(const CalibrateOptions& o) {
  if (o.params.size() != 2) return {std::nullopt};
  const CalibrateParam& q = o.params[1];
  SearchSettings grid;
  grid.lo = q.lo, grid.hi = q.hi;
  const bool log = LogScale(grid);
  const double a = log ? std::log10(q.lo) : q.lo, b = log ? std::log10(q.hi) : q.hi;
  std::vector<std::optional<double>> secondaries;
  for (int i = 0; i < o.isoPoints; ++i) {
    const double u = a + (b - a) * i / (o.isoPoints - 1);
    secondaries.push_back(CalibrationSearch::Snap(log ? std::pow(10.0, u) : u));
  }
  return secondaries;
}

/// The closing lines of a calibration that ran to its end: the answer, or the iso curve's count,
/// and the files written. Throws InputError when the one parameter gave no value.
void SayFinished(const CalibrateOptions& o, const std::vector<CurveSearch>& curves) {
  const std::string dir = o.outDir + "/";
  if (o.params.size() == 1) {
    const CurveSearch& first = curves.front();
    if (!first.answer) {
      SayLine(o.progress, "wrote  " + dir + "calibration.json, " + dir + "curve.svg, " + dir + "report.md");
      throw InputError("calibrate " + o.params[0].key + ": " + first.error);
    }
    SayLine(o.progress, "calibrate: " + AnswerLine(o, first));
    SayLine(o.progress, "wrote  " + dir + "calibration.json, " + dir + "calibrated.toml, " + dir + "curve.svg, " + dir + "report.md");
    return;
  }
  std::size_t found = 0;
  for (const CurveSearch& c : curves) found += c.answer ? 1 : 0;
  SayLine(o.progress, "calibrate: the " + Format("%.2f", o.targetDeg) + " deg curve has " + std::to_string(found) + " of " +
                          std::to_string(curves.size()) + " points in range (report.md)");
  SayLine(o.progress, "wrote  " + dir + "calibration.json, " + dir + "curve.svg, " + dir + "iso.svg, " + dir + "report.md");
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
  if (cheap) CheckCheap(options, *cheap);

  BatchRunner runner(options, "calibration", /*failedRunsCount=*/true);
  const std::optional<CheapFidelity> cheapLevel = cheap && !cheap->sets.empty() ? cheap : std::nullopt;
  CalibrationFiles files(options, cheapLevel, "");
  const double sceneD = reference.repose->d;
  Calibration calibration(options, cheapLevel, sceneD, runner, files);
  const SearchSettings settings = SearchSettingsOf(options, cheap, reference);

  const std::vector<std::optional<double>> secondaries = SecondaryValues(options);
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
  if (finished) SayFinished(options, files.Curves());
  return runner.Finish(calibration.Outcome(), calibration.State());
}

}  // namespace repose
