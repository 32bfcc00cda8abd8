// The joint calibration on the batch engine: the search (joint_search.h) asks for points of the
// two parameters, each becomes one case per seed, the runner runs the cases not done yet and the
// search reads their measurements. The plan only grows and the search is deterministic in the
// measurements, so a resumed calibration replays the same points and finds their runs done.

#include "calibrate/joint_calibrate.h"

#include <algorithm>
#include <cmath>

#include "batch/batch_case.h"
#include "batch/batch_runner.h"
#include "batch/finished_runs.h"
#include "batch/growing_plan.h"
#include "calibrate/calibrate_params.h"
#include "calibrate/cheap_fidelity.h"
#include "calibrate/joint_outputs.h"
#include "calibrate/joint_search.h"
#include "calibrate/response_model.h"
#include "common/input_error.h"
#include "common/text_format.h"
#include "report/result_json.h"
#include "scene/scene_file.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

/// Each target's measurement from a run's result.json; none when the run broke or lacks one.
std::optional<std::vector<double>> MeasuresOf(const CaseResult& r, const std::vector<JointTarget>& targets) {
  if (r.failed) return std::nullopt;
  std::vector<double> m;
  for (const JointTarget& t : targets) {
    const auto found = r.numbers.find(t.name);
    if (found == r.numbers.end() || !std::isfinite(found->second)) return std::nullopt;
    m.push_back(found->second);
  }
  return m;
}

void CheckJointOptions(const CalibrateOptions& o) {
  if (o.params.size() != 2) {
    throw InputError("--param: a calibration to " + std::to_string(o.targets.size()) + " targets takes two parameters, got " +
                     std::to_string(o.params.size()));
  }
  if (o.params[0].key == o.params[1].key) throw InputError("--param: the two parameters are the same key");
  const std::vector<std::string>& known = ResultMeasurementKeys();
  for (std::size_t i = 0; i < o.targets.size(); ++i) {
    const JointTarget& t = o.targets[i];
    if (std::find(known.begin(), known.end(), t.name) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--target " + t.name + ": not a measurement result.json reports; it reports " + list);
    }
    for (std::size_t j = 0; j < i; ++j)
      if (o.targets[j].name == t.name) throw InputError("--target " + t.name + ": given twice");
  }
  if (!(o.toleranceShare > 0.0 && o.toleranceShare < 1.0)) {
    throw InputError("--tolerance: the share of each range must be in (0%, 100%), got " + FormatG(100.0 * o.toleranceShare, 4) + "%");
  }
  if (o.maxRuns < 12) throw InputError("--max-runs: a joint calibration needs >= 12, got " + std::to_string(o.maxRuns));
  CheckRunOptions(o);
}

/// The overrides of one run at `value` of the two parameters: the cheap setting's first (a
/// coarse-grained one scales the grain's d with its radius, whether d is a parameter or the
/// scene's), then the two values and the seed.
std::vector<std::string> JointOverrides(const CalibrateOptions& o, const Point2& value, std::uint64_t seed, const CheapFidelity* cheap,
                                        double sceneD) {
  std::vector<std::string> own = cheap ? cheap->sets : std::vector<std::string>{};
  const double scale = cheap ? cheap->dScale : 1.0;
  const bool dIsParam = o.params[0].key == "repose.d" || o.params[1].key == "repose.d";
  if (scale != 1.0 && !dIsParam) own.push_back(Override("repose.d", sceneD * scale));
  for (int a = 0; a < 2; ++a) own.push_back(Override(o.params[a].key, o.params[a].key == "repose.d" ? value[a] * scale : value[a]));
  own.push_back("simulation.seed=" + std::to_string(seed));
  return CaseOverrides(o.overrides, own);
}

/// Finished runs under --reuse whose scene is this calibration's at some point of the two ranges
/// and some seed (the same scene text, byte for byte): draws of the same measurements, so every fit
/// takes them (phase "known").
std::vector<JointRun> KnownJointRuns(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap, double sceneD) {
  std::vector<JointRun> known;
  if (o.reuse.empty()) return known;
  const FinishedRuns finished(std::vector<fs::path>(o.reuse.begin(), o.reuse.end()));
  for (const auto& [text, dir] : finished.Runs()) {
    const std::optional<ReusedPoint> point = ReadReusedPoint(text, o.params);
    if (!point) continue;
    for (const bool atCheap : {false, true}) {
      if (atCheap && !cheap) continue;
      Point2 value{point->values[0], point->values[1]};
      for (int a = 0; a < 2; ++a)
        if (atCheap && o.params[a].key == "repose.d") value[a] /= cheap->dScale;
      value = {SnapValue(value[0]), SnapValue(value[1])};
      const CheapFidelity* level = atCheap ? &*cheap : nullptr;
      if (ParseBatchScene(o.scenePath, JointOverrides(o, value, point->seed, level, sceneD)).effectiveToml != text) continue;
      BatchCase c;
      c.dir = dir;
      std::string why;
      const std::optional<CaseResult> r = ReadCaseResult(c, /*failedRunsCount=*/true, why);
      if (r) known.push_back({value, point->seed, MeasuresOf(*r, o.targets), "known", atCheap});
      break;
    }
  }
  return known;
}

class JointCalibration {
 public:
  JointCalibration(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap, double sceneD, BatchRunner& runner,
                   JointFiles& files)
      : mO(o), mCheap(cheap), mSceneD(sceneD), mRunner(runner), mFiles(files) {}

  /// Runs the search to its end; false when stopped by a signal or when runs could not be made.
  bool Search(JointSearch& search) {
    JointStep step = search.Start();
    bool budgetSaid = false;
    while (step.kind == JointStep::EKind::Evaluate) {
      const std::vector<std::size_t> cases = Plan(step);
      mOutcome = mRunner.Run(mPlan.Cases(), mWhat, mFiles, mState);
      if (mOutcome.stopSignal != 0) return false;
      std::vector<JointRun> made;
      for (std::size_t k = 0; k < step.runs.size(); ++k) {
        const std::optional<CaseResult>& r = mState.results[cases[k]];
        if (!r) return false;  // a run could not be made: the batch's closing lines say which
        made.push_back({step.runs[k].value, step.runs[k].seed, MeasuresOf(*r, mO.targets), step.phase, step.runs[k].cheap});
      }
      step = search.Next(made);
      if (step.kind == JointStep::EKind::Evaluate && step.phase != "answer" && mO.maxCpuHours > 0.0 && !budgetSaid &&
          mState.CpuSecondsMade() > 3600.0 * mO.maxCpuHours) {
        budgetSaid = true;
        step = search.Stop("the CPU budget (" + FormatG(mO.maxCpuHours, 3) + " h) ended before the 95% region reached the tolerance");
      }
      mFiles.Update(search, step.kind == JointStep::EKind::Error ? step.error : "");
      mFiles.Write(mState);
    }
    return true;
  }

  const BatchOutcome& Outcome() const { return mOutcome; }
  const BatchState& State() const { return mState; }

 private:
  std::vector<std::size_t> Plan(const JointStep& step) {
    std::vector<std::size_t> out;
    const CalibrateParam &p = mO.params[0], &q = mO.params[1];
    for (const JointStep::Run& run : step.runs) {
      const CheapFidelity* level = run.cheap ? &*mCheap : nullptr;
      std::string name = std::string(run.cheap ? "cheap_" : "joint_") + DirKey(p.key) + "_" + FormatG(run.value[0], 6);
      // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "_" + std::string here.
      name.append("_").append(DirKey(q.key)).append("_").append(FormatG(run.value[1], 6)).append("_s").append(std::to_string(run.seed));
      const std::string label = ShortKey(p.key) + " " + FormatG(run.value[0], 6) + ", " + ShortKey(q.key) + " " +
                                FormatG(run.value[1], 6) + ", seed " + std::to_string(run.seed) + ", " + step.phase +
                                (run.cheap ? " at " + mCheap->name : std::string());
      out.push_back(mPlan.Add(mO.scenePath, JointOverrides(mO, run.value, run.seed, level, mSceneD), fs::path(mO.outDir) / "cases", name,
                              label));
    }
    mWhat = "a joint search of " + p.key + " and " + q.key;
    return out;
  }

  const CalibrateOptions& mO;
  const std::optional<CheapFidelity>& mCheap;
  double mSceneD;
  BatchRunner& mRunner;
  JointFiles& mFiles;
  GrowingPlan mPlan;
  BatchState mState;
  BatchOutcome mOutcome;
  std::string mWhat;
};

JointSettings SettingsOf(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap) {
  JointSettings s;
  for (int a = 0; a < 2; ++a) s.lo[a] = o.params[a].lo, s.hi[a] = o.params[a].hi;
  s.targets = o.targets;
  s.toleranceShare = o.toleranceShare;
  s.gridPoints = o.jointGrid;
  s.gridSeeds = o.gridSeeds > 0 ? o.gridSeeds : (cheap ? static_cast<int>(cheap->seeds.size()) : 1);
  s.cheapGrid = cheap.has_value();
  s.seeds = o.seeds;
  s.maxRuns = o.maxRuns;
  return s;
}

}  // namespace

int RunJointCalibrate(const CalibrateOptions& options) {
  CheckJointOptions(options);
  const SceneFile reference = ParseBatchScene(options.scenePath, options.overrides);
  if (!reference.repose) {
    throw InputError((options.scenePath.empty() ? std::string("scene") : options.scenePath) +
                     ": has no [repose] table; the calibration matches the repose test's measurements");
  }
  CheckParamKeys(options);
  // A cheap setting that only takes fewer seeds ("reference x1") is the scene's own.
  std::optional<CheapFidelity> cheap = ResolveFidelity(options, reference);
  if (cheap && cheap->sets.empty() && cheap->dScale == 1.0) cheap.reset();
  if (cheap) CheckCheap(options, *cheap);
  const double sceneD = reference.repose->d;
  BatchRunner runner(options, "calibration", /*failedRunsCount=*/true);
  JointFiles files(options);
  JointCalibration calibration(options, cheap, sceneD, runner, files);
  JointSearch search(SettingsOf(options, cheap));
  const std::vector<JointRun> known = KnownJointRuns(options, cheap, sceneD);
  search.AddKnownRuns(known);
  if (!known.empty()) SayLine(options.progress, "calibrate: " + std::to_string(known.size()) + " finished runs of this scene taken from --reuse");
  const bool finished = calibration.Search(search);
  files.Update(search, files.Error());
  if (finished && search.Answer()) {
    std::vector<std::string> set = options.overrides;
    set.push_back(Override(options.params[0].key, search.Answer()->value[0]));
    set.push_back(Override(options.params[1].key, search.Answer()->value[1]));
    files.SetCalibratedToml(ParseBatchScene(options.scenePath, set).effectiveToml);
  }
  files.Write(calibration.State());
  SayLine(options.progress, runner.DoneLine(calibration.Outcome(), calibration.State()));
  const std::string dir = options.outDir + "/";
  if (finished) {
    if (!search.Answer()) {
      SayLine(options.progress, "wrote  " + dir + "calibration.json, " + dir + "region.svg, " + dir + "maps.svg, " + dir + "report.md");
      throw InputError("calibrate " + options.params[0].key + " and " + options.params[1].key + ": " + files.Error());
    }
    SayLine(options.progress, "calibrate: " + JointAnswerLine(options, *search.Answer()));
    SayLine(options.progress, "wrote  " + dir + "calibration.json, " + dir + "calibrated.toml, " + dir + "region.svg, " + dir +
                                  "maps.svg, " + dir + "report.md");
  }
  return runner.Finish(calibration.Outcome(), calibration.State());
}

}  // namespace repose
