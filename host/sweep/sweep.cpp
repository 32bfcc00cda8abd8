// The sweep: its plan of (d, seed) cases and its files; the batch engine runs, resumes and collects.

#include "sweep/sweep.h"

#include <cmath>

#include "common/files.h"
#include "common/input_error.h"
#include "common/text_format.h"
#include "scene/scene_file.h"
#include "stats/sample_stats.h"
#include "sweep/sweep_grain.h"
#include "sweep/sweep_outputs.h"
#include "sweep/sweep_report.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

/// One (d, seed) of the sweep, beside its batch case.
struct SweepPoint {
  CaseGroup dMm;  ///< empty: the scene's own grain
  std::uint64_t seed = 1;
  double dOverDmax = 0.0;  ///< as the case's scene has it: d / (2 sphere_radius)
};

const char* Plural(std::size_t n, const char* one, const char* many) { return n == 1 ? one : many; }

/// The command that reproduces the sweep's table (--jobs and --out do not change it).
std::string SettingsLine(const SweepOptions& options, bool ownGrain) {
  std::string line = "repose sweep";
  line += options.scenePath.empty() ? "" : " " + options.scenePath;
  line += (ownGrain ? "" : " --d " + JoinNumbers(options.dMm)) + " --seeds " + JoinSeeds(options.seeds);
  for (const std::string& setting : options.overrides) line += " --set " + setting;
  if (options.scenePath.empty()) line += " (the paper's scene)";
  return line;
}

Table3Row RowOf(const SweepPoint& point, const CaseResult& r) {
  Table3Row row;
  row.dMm = point.dMm.value_or(0.0);
  row.dOverDmax = point.dOverDmax;
  row.alphaXDeg = r.alphaXDeg;
  row.alphaZDeg = r.alphaZDeg;
  row.alphaMeanDeg = r.alphaDeg;
  row.repetition = static_cast<std::int64_t>(point.seed);
  row.alphaFitDeg = r.alphaFitDeg;
  row.excludedGrains = r.excludedGrains;
  row.wallSeconds = r.wallSeconds;
  row.bulkDensity = r.bulkDensity;
  row.fillHeight = r.fillHeight;
  row.fillMass = r.fillMass;
  row.pileTopHeight = r.pileTopHeight;
  row.footprintDiameter = r.footprintDiameter;
  row.strayShare = r.strayShare;
  if (const auto top = r.numbers.find("alpha_top_deg"); top != r.numbers.end()) row.alphaTopDeg = top->second;
  return row;
}

/// The sweep's four files, from the engine's state.
class SweepFiles final : public BatchReport {
 public:
  SweepFiles(const SweepOptions& options, const std::vector<SweepPoint>& points, bool ownGrain, fs::path dir)
      : mPoints(points), mDir(std::move(dir)), mSettings(SettingsLine(options, ownGrain)), mMachine(MachineDescription()),
        mBaselineName(options.comparePath), mOwnGrain(ownGrain) {
    if (options.comparePath.empty()) return;
    std::error_code error;
    if (!fs::is_regular_file(options.comparePath, error)) throw InputError("--compare " + options.comparePath + ": no such file");
    mBaseline = ParseTable3Csv(ReadWholeFile(options.comparePath), "--compare " + options.comparePath, /*dAxis=*/!ownGrain);
  }

  std::vector<Table3Row> Rows(const BatchState& state) const {
    std::vector<Table3Row> rows;
    for (std::size_t i = 0; i < mPoints.size(); ++i) {
      if (state.results[i]) rows.push_back(RowOf(mPoints[i], *state.results[i]));
    }
    return rows;
  }

  void Write(const BatchState& state) override {
    SweepOutputsInput input;
    input.settings = mSettings;
    input.casesPlanned = static_cast<std::int64_t>(mPoints.size());
    input.sweepSeconds = state.seconds;
    input.machine = mMachine;
    input.rows = Rows(state);
    input.unfinished = state.Unfinished();
    input.baseline = mBaseline;
    input.baselineName = mBaselineName;
    input.ownGrain = mOwnGrain;
    WriteSweepOutputs(mDir, input);
  }

 private:
  const std::vector<SweepPoint>& mPoints;
  const fs::path mDir;
  const std::string mSettings;
  const std::string mMachine;
  const std::string mBaselineName;
  const bool mOwnGrain;
  std::vector<Table3Row> mBaseline;
};

/// The sweep's cases, seed by seed, all d for each: a sweep stopped half way already has a whole
/// curve to plot. Every case's scene is parsed here, so bad input fails before DIR exists.
void PlanSweep(const SweepOptions& options, const std::vector<CaseGroup>& groups, std::vector<BatchCase>& outPlan,
               std::vector<SweepPoint>& outPoints) {
  const fs::path casesDir = fs::path(options.outDir) / "cases";
  for (const std::uint64_t seed : options.seeds) {
    for (const CaseGroup& dMm : groups) {
      SceneFile file;
      std::vector<std::string> own = GroupOverrides(dMm);
      own.push_back("simulation.seed=" + std::to_string(seed));
      outPlan.push_back(PlanRunCase(options.scenePath, CaseOverrides(options.overrides, own), casesDir,
                                    CaseDirName(dMm, seed), DSeedLabel(dMm, seed), &file));
      outPoints.push_back({dMm, seed, file.repose->d / (2.0 * file.repose->sphereRadius)});
    }
  }
}

/// The console's line of the result: the quadratic in d/d_max, or an own grain's mean over the seeds.
std::string ResultLine(const std::vector<Table3Row>& rows, bool ownGrain) {
  if (ownGrain) {
    const SampleStats s = SeedStats(rows, EAngleReading::Centre);
    if (s.n == 0) return "angle: none yet";
    return "angle: " + FormatG(s.mean, 5) + " deg" + (s.n > 1 ? " +- " + FormatG(s.Se(), 3) + " (se)" : "") +
           " over " + std::to_string(s.n) + " " + Plural(static_cast<std::size_t>(s.n), "seed", "seeds");
  }
  const QuadraticFit fit = FitRows(rows);
  if (!fit.HasCurve()) return "fit:   none: " + fit.reason;
  const auto term = [](double coefficient, const char* suffix) {
    return (coefficient < 0.0 ? " - " : " + ") + FormatG(std::fabs(coefficient), 5) + suffix;
  };
  return "fit:   alpha = " + FormatG(*fit.a2, 5) + " x^2" + term(*fit.a1, " x") + term(*fit.a0, "") +
         (fit.r2 ? ", R^2 = " + FormatG(*fit.r2, 4) : "") + " (paper: -12.214 x^2 + 28.052 x + 5.7117, R^2 = 0.9928)";
}

}  // namespace

std::vector<double> PaperDValuesMm() { return {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 7.6}; }

int RunSweep(const SweepOptions& options) {
  if (options.dMm.empty()) throw InputError("--d: no d values");
  if (options.seeds.empty()) throw InputError("--seeds: no seeds");
  if (options.jobs < 1) throw InputError("--jobs: must be >= 1, got " + std::to_string(options.jobs));
  // Parsed first: a scene of its own grain refuses repose.d with its own message (it has no d).
  const SceneFile scene = ParseBatchScene(options.scenePath, options.overrides);
  RejectBatchKeys(options.overrides, "sweep");
  if (!scene.repose) {
    throw InputError((options.scenePath.empty() ? std::string("scene") : options.scenePath) +
                     ": has no [repose] table; the sweep runs the repose test");
  }
  const bool ownGrain = !scene.repose->grainSpheres.empty();
  const std::vector<CaseGroup> groups = CaseGroups(options.dMm, options.dGiven, ownGrain, options.scenePath);
  std::vector<BatchCase> plan;
  std::vector<SweepPoint> points;
  PlanSweep(options, groups, plan, points);

  SweepFiles files(options, points, ownGrain, options.outDir);  // reads --compare's table before anything runs
  BatchRunner runner(options, "sweep");
  BatchState state;
  const std::string what = (ownGrain ? std::string("own grain") : std::to_string(options.dMm.size()) + " d") + " x " +
                           std::to_string(options.seeds.size()) + " " + Plural(options.seeds.size(), "seed", "seeds");
  const BatchOutcome outcome = runner.Run(plan, what, files, state);

  SayLine(options.progress, runner.DoneLine(outcome, state));
  SayLine(options.progress, ResultLine(files.Rows(state), ownGrain));
  const std::string dir = options.outDir + "/";
  SayLine(options.progress, "wrote  " + dir + "table3.csv, " + dir + "fit.json, " + dir + "plot.svg, " + dir + "report.md");
  return runner.Finish(outcome, state);
}

}  // namespace repose
