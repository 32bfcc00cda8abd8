// The error figure is honest: each variant's bias (its seed mean less the reference's) comes with
// its standard error, a bias the seeds cannot tell from zero is marked "within seed scatter", and
// the pick goes by the 95% prediction bound of a fresh run's deviation as the variant will be used
// (fidelity_stats.cpp). A variant with a failed run has no error figure: "broke" in every file.
// Signs are kept: negative = the variant's angle is lower. Cost is given two ways: wall seconds of one-thread runs made in
// this map (ratios of runs from other invocations or machines mean little) and sphere-steps, which
// do not depend on the machine; CPU seconds sit beside the wall seconds to show a loaded machine.

#include "fidelity/fidelity_outputs.h"

#include "fidelity/fidelity_measures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

#include <nlohmann/json.hpp>

#include "batch/case_lists.h"
#include "common/files.h"
#include "common/text_format.h"
#include "dem/world.h"
#include "report/machine.h"
#include "report/markdown_table.h"
#include "fidelity/fidelity_pareto.h"
#include "fidelity/fidelity_text.h"

namespace repose {

namespace {

using nlohmann::json;

const auto F = Format;  // short: the report formats many numbers

/// A number, or "broke" for a variant with failed runs (its numbers would mislead).
json NumberOrBroke(bool broke, double value) {
  if (broke) return "broke";
  return std::isfinite(value) ? json(value) : json(nullptr);
}

json StatJson(const std::vector<FidelityVariant>& variants, const FidelityOptions& options, const VariantStats& s) {
  const FidelityVariant& v = variants[s.variant];
  json out;
  out["variant"] = s.Name(variants);
  out["knobs"] = v.knobs;
  out["sets"] = v.sets;
  out["command"] = RunCommand(options, v);
  out["seeds_per_d"] = s.seedsUsed;
  out["complete"] = s.complete;
  out["broke"] = s.broke;
  out["max_abs_error_deg"] = NumberOrBroke(s.broke, s.maxAbsErrorDeg);
  out["max_bound95_deg"] = NumberOrBroke(s.broke, s.maxBoundDeg);
  out["pooled_sd_deg"] = NumberOrBroke(s.broke, s.pooledSdDeg);
  out["pooled_sd_dof"] = s.pooledDof;
  out["d_scale"] = v.dScale;
  out["wall_s_per_evaluation"] = s.wallPerEval;
  out["cpu_s_per_evaluation"] = s.cpuPerEval;
  out["sphere_steps_per_evaluation"] = s.sphereStepsPerEval;
  out["speedup_wall"] = s.speedupWall;
  out["speedup_run"] = s.speedupRun;  // by CPU seconds of the one-thread runs: what the pick goes by
  out["speedup_sphere_steps"] = s.speedupSphereSteps;
  json perD = json::array();
  for (const FidelityPoint& p : s.points) {
    const bool broke = p.Broke() || p.runs == 0;
    perD.push_back({{"d_mm", p.dMm},
                    {"runs", p.runs},
                    {"failed", p.failed},
                    {"mean_deg", NumberOrBroke(broke, p.meanDeg)},
                    {"sd_deg", NumberOrBroke(broke, p.sdDeg)},
                    {"error_deg", NumberOrBroke(broke, p.errorDeg)},
                    {"se_error_deg", NumberOrBroke(broke, p.seErrorDeg)},
                    {"worst_single_run_error_deg", NumberOrBroke(broke, p.worstSingleDeg)},
                    {"prediction_sd_deg", NumberOrBroke(broke, p.predictionSdDeg)},
                    {"dof", NumberOrBroke(broke, p.dof)},
                    {"t", NumberOrBroke(broke, p.tFactor)},
                    {"bound95_deg", NumberOrBroke(broke, p.boundDeg)},
                    {"within_seed_scatter", broke ? json("broke") : json(p.withinScatter)}});
  }
  out["by_d"] = perD;
  return out;
}

/// Per knob, its levels from the mildest to the cheapest: where it stays within the tolerance and
/// where it breaks first.
std::string KnobByKnob(const std::vector<FidelityVariant>& variants, const std::vector<VariantStats>& stats,
                       double tolerance) {
  std::vector<std::string> knobs;
  for (const VariantStats& s : stats) {
    const FidelityVariant& v = variants[s.variant];
    if (v.knobs.size() != 1 || s.oneSeedForm) continue;
    if (std::find(knobs.begin(), knobs.end(), v.knobs.front()) == knobs.end()) knobs.push_back(v.knobs.front());
  }
  if (knobs.empty()) return "";
  std::string md = "Knob by knob (levels by cost, each with its largest 95% bound over d; *within* = the bound within " +
                   F("%.2g", tolerance) + " deg at every d):\n\n";
  for (const std::string& knob : knobs) {
    std::vector<const VariantStats*> levels;
    for (const VariantStats& s : stats) {
      const FidelityVariant& v = variants[s.variant];
      if (v.knobs.size() == 1 && v.knobs.front() == knob && !s.oneSeedForm) levels.push_back(&s);
    }
    std::sort(levels.begin(), levels.end(), [](const VariantStats* a, const VariantStats* b) {
      return a->sphereStepsPerEval != b->sphereStepsPerEval ? a->sphereStepsPerEval > b->sphereStepsPerEval
                                                            : a->RunSeconds() > b->RunSeconds();
    });
    md += "- **" + knob + "**: ";
    for (std::size_t k = 0; k < levels.size(); ++k) {
      const VariantStats& s = *levels[k];
      md += (k > 0 ? "; " : "") + variants[s.variant].name + " " +
            (s.broke ? std::string("broke") : BoundText(s.maxBoundDeg) + " deg") + " at " + F("%.2f", s.speedupRun) +
            "x" + (s.complete ? "" : " (incomplete)") + (s.complete && !s.broke && s.maxBoundDeg <= tolerance ? " *within*" : "");
    }
    md += "\n";
  }
  return md + "\n";
}

/// fidelity.json: the settings, the pick (when the reference is complete), the front and every variant.
json FidelityJson(const FidelityOptions& options, const std::vector<FidelityVariant>& variants, const BatchState& state,
                  const std::vector<VariantStats>& stats, const std::vector<std::size_t>& front,
                  const std::optional<std::size_t>& pick, const std::string& machine) {
  const bool refComplete = !stats.empty() && stats[0].variant == 0 && stats[0].complete;
  json j;
  j["tolerance_deg"] = options.toleranceDeg;
  j["d_mm"] = options.ownGrain ? json::array() : json(options.dMm);
  if (options.ownGrain) j["own_grain"] = true;  // [repose.grain]: the seeds are the one group
  j["seeds"] = options.seeds;
  j["scene"] = options.scenePath.empty() ? json("the paper's scene") : json(options.scenePath);
  j["overrides"] = options.overrides;
  j["runs_done"] = state.Done();
  j["runs_planned"] = state.results.size();
  j["reference_complete"] = refComplete;
  j["pick"] = pick && refComplete ? StatJson(variants, options, stats[*pick]) : json(nullptr);
  json frontJson = json::array();
  for (const std::size_t i : front) frontJson.push_back(stats[i].Name(variants));
  j["front"] = frontJson;
  json all = json::array();
  for (const VariantStats& s : stats) all.push_back(StatJson(variants, options, s));
  j["variants"] = all;
  j["machine"] = machine;
  j["build"] = dem::BuildConfigString();
  j["error_rule"] =
      "error (the bias) = seed-mean alpha_deg of the variant - the reference's, per d, se_error^2 = s_v^2/m_v + "
      "s_ref^2/m_ref with s_v, s_ref each pooled over d; a variant used with n seeds per d (all seeds; x1: 1) passes "
      "at d when bound95 = |error| + t_{0.975,dof} x sqrt(se_error^2 + s_v^2/n) <= tolerance_deg (dof by "
      "Welch-Satterthwaite); the pick: the cheapest that passes at every d. 'within seed scatter': |error| <= "
      "t_{0.975} x se_error. The reference's own forms: bias 0, bound t x s_ref/sqrt(n); its single runs are compared "
      "with the mean of its other seeds. 'broke': a run failed, no figure";
  return j;
}

/// report.md's answer, first: the pick and its speed-up, or why there is none.
std::string ReportAnswer(const FidelityOptions& options, const std::vector<FidelityVariant>& variants,
                         const std::vector<VariantStats>& stats, const std::optional<std::size_t>& pick,
                         bool refComplete) {
  std::string md;
  if (!refComplete) {
    md += "**No answer yet**: the reference (the scene as given) has not finished at every d and seed.\n\n";
  } else if (pick && !(stats[*pick].variant == 0 && !stats[*pick].oneSeedForm)) {
    const VariantStats& s = stats[*pick];
    md += "**The cheapest setting whose fresh run stays within " + F("%.2g", options.toleranceDeg) +
          " deg of the reference at every d (95% prediction bound): `" +
          s.Name(variants) + "`** (" + (variants[s.variant].sets.empty() ? std::string("the scene as given") : "`" + SetsText(variants[s.variant].sets) + "`") +
          "), **" + F("%.1f", s.speedupRun) + "x cheaper in run time** (CPU seconds of one-thread runs; " +
          F("%.1f", s.speedupWall) + "x in wall time) and " + F("%.1f", s.speedupSphereSteps) +
          "x in sphere-steps than the reference; largest bound " + F("%.2f", s.maxBoundDeg) + " deg (bias up to " +
          F("%.2f", s.maxAbsErrorDeg) + " deg).\n\n";
    if (s.speedupRun < 10.0) md += "That is below a 10x saving; the knobs below show where each one breaks.\n\n";
  } else {
    md += "**No cheaper variant's fresh run stays within " + F("%.2g", options.toleranceDeg) +
          " deg of the reference at every d (95% prediction bound)**: run the scene as given.\n\n";
  }
  return md;
}

/// report.md: the runs done, what the reference is, and the rule the error and the pick follow.
std::string ReportRunsAndRule(const FidelityOptions& options, const BatchState& state) {
  std::string md;
  md += "Runs: " + std::to_string(state.Done()) + " of " + std::to_string(state.results.size()) + " done. Reference: " +
        (options.scenePath.empty() ? std::string("the paper's scene") : options.scenePath) +
        (options.overrides.empty() ? std::string() : " with `" + SetsText(options.overrides) + "`") + ", " +
        (options.ownGrain ? "its own grain ([repose.grain]: no d axis)" : "d = " + JoinNumbers(options.dMm) + " mm") +
        ", seeds " + JoinSeeds(options.seeds) + ".\n\n";
  std::size_t reused = 0;
  for (const std::optional<CaseResult>& r : state.results) reused += r && r->reusedFrom ? 1 : 0;
  if (reused > 0) {
    md += std::to_string(reused) + " of the runs were taken from finished runs of the same scene (`--reuse`, their "
          "`reused_from.txt`): the same bits, but their wall seconds were timed where they ran, not beside this "
          "map's.\n\n";
  }
  md += "Error = the variant's bias: its seed-mean angle (alpha_deg) less the reference's at that d, ± its standard "
        "error sqrt(s_v^2/m_v + s_ref^2/m_ref), with each seed sd s pooled over every d (residuals about each d's "
        "mean); *within seed scatter* when |bias| <= t_0.975 standard errors. Negative = the variant's angle is "
        "lower. **The pick's rule**: a variant used with n seeds per d (all seeds; `x1`: one) passes at d when the "
        "95% prediction bound of a fresh n-seed mean's deviation from the reference's true mean, "
        "|bias| + t_{0.975,dof} x sqrt(se^2 + s_v^2/n) (dof by Welch-Satterthwaite), is within the tolerance; "
        "`bound` in the table. The reference's own forms have bias 0 (bound t x s_ref/sqrt(n)); a reference single "
        "run is shown against the mean of its other seeds, never a mean that includes it. `worst run` = the single "
        "run farthest off, signed. *broke* = a run failed: no figure. Cost per evaluation = the runs one angle at "
        "every d takes (all seeds; `x1` = one seed per d), in wall seconds of one-thread runs made side by side in "
        "this map, CPU seconds, and sphere-steps (machine-independent). The front and the pick go by **run time = "
        "the CPU seconds**: on an idle core they are a one-thread run's wall time, while wall seconds on a shared "
        "machine also count the waits, which depend on what ran beside each run. Coarse-grained variants (`cg`) "
        "also scale d and are never the pick: `repose calibrate` applies a pick's overrides at its own d.\n\n";

  return md;
}

/// report.md's table of every variant.
std::string VariantTable(const FidelityOptions& options, const std::vector<FidelityVariant>& variants,
                         const std::vector<VariantStats>& stats, const std::vector<std::size_t>& front,
                         const std::optional<std::size_t>& pick) {
  std::string md;
  std::vector<std::string> header{"variant", "knobs"};
  for (const double d : options.dMm) header.push_back("error at " + GroupText(options, d) + " [deg]");
  header.insert(header.end(), {"max |bias|", "max bound", "pooled sd (dof)", "wall s", "CPU s", "sphere-steps", "speed-up wall", "speed-up run (CPU)", "speed-up sphere-steps",
                               "status"});
  std::vector<std::vector<std::string>> rows;
  for (const VariantStats& s : stats) {
    std::vector<std::string> row{s.Name(variants), Joined(variants[s.variant].knobs, "+")};
    if (row[1].empty()) row[1] = "–";
    for (const FidelityPoint& p : s.points) {
      row.push_back(p.runs + p.failed == 0 ? "–" : s.variant == 0 && !s.oneSeedForm
                                                     ? F("%.2f", p.meanDeg) + " (sd " + F("%.2f", p.sdDeg) + "); bound " + BoundText(p.boundDeg)
                                                     : ErrorText(p, s.oneSeedForm, s.variant == 0));
    }
    row.push_back(s.broke ? "broke" : F("%.2f", s.maxAbsErrorDeg));
    row.push_back(s.broke ? "broke" : BoundText(s.maxBoundDeg));
    row.push_back(s.broke ? "broke" : F("%.2f", s.pooledSdDeg) + " (" + F("%.0f", s.pooledDof) + ")");
    row.push_back(F("%.4g", s.wallPerEval));
    row.push_back(F("%.4g", s.cpuPerEval));
    row.push_back(F("%.3g", s.sphereStepsPerEval));
    row.push_back(F("%.2f", s.speedupWall));
    row.push_back(F("%.2f", s.speedupRun));
    row.push_back(F("%.2f", s.speedupSphereSteps));
    const bool front1 = std::find_if(front.begin(), front.end(), [&](std::size_t i) { return &stats[i] == &s; }) != front.end();
    row.push_back(std::string(s.broke ? "broke" : s.complete ? "complete" : "incomplete") + (front1 ? ", front" : "") +
                  (pick && &stats[*pick] == &s ? ", **pick**" : ""));
    rows.push_back(row);
  }
  md += "## Every variant\n\nThe reference row gives its seed-mean angle (and the seed standard deviation at that d).\n\n";
  md += MarkdownTable(header, rows);
  return md;
}

/// report.md's end: the front with its commands, why each broken variant broke, the runs not done
/// and the machine.
std::string ReportFrontAndGaps(const FidelityOptions& options, const std::vector<FidelityVariant>& variants,
                               const std::vector<FidelityRun>& runs, const std::vector<VariantStats>& stats,
                               const std::vector<std::size_t>& front, const BatchState& state,
                               const std::string& machine) {
  std::string md;
  md += "\n## The Pareto front\n\nCheapest first: no other variant is both cheaper and of a smaller bound.\n\n";
  for (const std::size_t i : front) {
    md += "- `" + stats[i].Name(variants) + "`: bound " + BoundText(stats[i].maxBoundDeg) + " deg (bias up to " +
          F("%.2f", stats[i].maxAbsErrorDeg) + "), " +
          F("%.2f", stats[i].speedupRun) + "x run time, `" + RunCommand(options, variants[stats[i].variant]) + "`\n";
  }
  // Why each broken variant broke: its first failed run.
  std::string broke;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const auto first = std::find_if(runs.begin(), runs.end(), [&](const FidelityRun& r) { return r.variant == v && r.result.failed; });
    if (first == runs.end()) continue;
    broke += "- `" + variants[v].name + "` at " + GroupText(options, first->dMm) + ", seed " + std::to_string(first->seed) +
             ": " + (first->result.refused ? "refused at setup: " : "the run failed: ") + first->result.failure + "\n";
  }
  if (!broke.empty()) md += "\n## Variants that broke\n\n" + broke;
  const std::vector<std::string> unfinished = state.Unfinished();
  if (!unfinished.empty()) {
    md += "\n## Not done (" + std::to_string(unfinished.size()) + ")\n\nRerun the same command to continue.\n\n";
    for (std::size_t k = 0; k < unfinished.size() && k < 40; ++k) md += "- " + unfinished[k] + "\n";
    if (unfinished.size() > 40) md += "- ... and " + std::to_string(unfinished.size() - 40) + " more\n";
  }
  md += "\nMachine: " + machine + "; build: " + dem::BuildConfigString() + "; this invocation " +
        FormatDuration(state.seconds) + ".\n";
  return md;
}

}  // namespace

std::string FidelityCsvText(const std::vector<FidelityVariant>& variants, const std::vector<FidelityRun>& runs) {
  std::string text =
      "variant,knobs,sets,d_mm,seed,alpha_deg,alpha_x_deg,alpha_z_deg,failed,stopped_at_rest,simulated_s,wall_s,cpu_s,"
      "sphere_steps,steps,bulk_density_kg_m3,fill_height_m,fill_mass_kg,pile_top_height_m,pile_footprint_diameter_m,"
      "stray_share\n";
  for (const FidelityRun& r : runs) {
    const FidelityVariant& v = variants[r.variant];
    const CaseResult& c = r.result;
    text += v.name + "," + Joined(v.knobs, "+") + "," + Joined(v.sets, " ") + "," + F("%.6g", r.dMm) + "," +
            std::to_string(r.seed) + ",";
    text += c.failed ? "broke,broke,broke," : F("%.6f", c.alphaDeg) + "," + F("%.6f", c.alphaXDeg) + "," + F("%.6f", c.alphaZDeg) + ",";
    text += std::string(c.failed ? "true" : "false") + "," + (c.stoppedAtRest ? "true" : "false") + "," +
            F("%.6g", c.simulatedSeconds) + "," + (c.wallSeconds ? F("%.3f", *c.wallSeconds) : "") + "," +
            (c.cpuSeconds ? F("%.3f", *c.cpuSeconds) : "") + "," + F("%.0f", c.sphereSteps) + "," + F("%.0f", c.steps);
    // The run's other measurements (docs/repose-test.md); empty for a run without them.
    for (const auto& [value, format] : {std::pair{&c.bulkDensity, "%.1f"}, std::pair{&c.fillHeight, "%.6f"},
                                        std::pair{&c.fillMass, "%.6f"}, std::pair{&c.pileTopHeight, "%.6f"},
                                        std::pair{&c.footprintDiameter, "%.6f"}, std::pair{&c.strayShare, "%.4f"}}) {
      text += ",";
      if (*value) text += F(format, **value);
    }
    text += "\n";
  }
  return text;
}

FidelityFiles::FidelityFiles(const FidelityOptions& options, const std::vector<FidelityVariant>& variants,
                             std::vector<FidelityCaseKey> keys)
    : mOptions(options), mVariants(variants), mKeys(std::move(keys)), mMachine(MachineDescription()) {}

std::vector<FidelityRun> FidelityFiles::Runs(const BatchState& state) const {
  std::vector<FidelityRun> runs;
  for (std::size_t i = 0; i < mKeys.size() && i < state.results.size(); ++i) {
    if (state.results[i]) runs.push_back({mKeys[i].variant, mKeys[i].dMm, mKeys[i].seed, *state.results[i]});
  }
  std::stable_sort(runs.begin(), runs.end(), [](const FidelityRun& a, const FidelityRun& b) {
    return a.variant != b.variant ? a.variant < b.variant : a.dMm != b.dMm ? a.dMm < b.dMm : a.seed < b.seed;
  });
  return runs;
}

std::string FidelityFiles::Headline(const BatchState& state) const {
  const std::vector<VariantStats> stats = SummariseFidelity(mVariants, Runs(state), mOptions.dMm, mOptions.seeds);
  const std::optional<std::size_t> pick = CheapestWithin(stats, mOptions.toleranceDeg);
  if (stats.empty() || stats[0].variant != 0 || !stats[0].complete) {
    return "pick:  none yet: the reference is not complete (" + std::to_string(state.Done()) + " of " +
           std::to_string(state.results.size()) + " runs done)";
  }
  if (!pick && stats[0].pooledDof == 0.0) {
    return "pick:  none: one seed per d measures no seed scatter, so no run's error can be bounded; give two seeds or more";
  }
  if (!pick) {
    return "pick:  no variant's 95% bound is within " + F("%.2g", mOptions.toleranceDeg) + " deg at every d yet";
  }
  const VariantStats& s = stats[*pick];
  if (s.variant == 0 && !s.oneSeedForm) {
    return "pick:  none cheaper: no variant is within " + F("%.2g", mOptions.toleranceDeg) +
           " deg of the reference at every d; run the scene as given";
  }
  return "pick:  " + s.Name(mVariants) + " (" + (mVariants[s.variant].sets.empty() ? "the scene as given" : SetsText(mVariants[s.variant].sets)) +
         "): 95% bound of a fresh run's error within " + F("%.2g", mOptions.toleranceDeg) + " deg at every d (largest " +
         F("%.2f", s.maxBoundDeg) + " deg, bias up to " + F("%.2f", s.maxAbsErrorDeg) + " deg), " + F("%.1f", s.speedupRun) + "x cheaper in run time (CPU s), " + F("%.1f", s.speedupSphereSteps) +
         "x in sphere-steps";
}

void FidelityFiles::Write(const BatchState& state) {
  namespace fs = std::filesystem;
  const fs::path dir = mOptions.outDir;
  const std::vector<FidelityRun> runs = Runs(state);
  const std::vector<VariantStats> stats = SummariseFidelity(mVariants, runs, mOptions.dMm, mOptions.seeds);
  const std::vector<std::size_t> front = ParetoFront(stats);
  const std::optional<std::size_t> pick = CheapestWithin(stats, mOptions.toleranceDeg);
  const bool refComplete = !stats.empty() && stats[0].variant == 0 && stats[0].complete;

  WriteFileAtomically(dir / "fidelity.csv", FidelityCsvText(mVariants, runs));

  const std::vector<MeasureJudgement> judged = JudgeMeasures(mVariants, runs, mOptions.dMm, mOptions.seeds);
  json j = FidelityJson(mOptions, mVariants, state, stats, front, pick, mMachine);
  j["measurements"] = MeasuresJson(mVariants, judged);
  WriteFileAtomically(dir / "fidelity.json", j.dump(2) + "\n");

  std::string settings = "repose fidelity" + (mOptions.scenePath.empty() ? std::string() : " " + mOptions.scenePath) +
                         " --d " + JoinNumbers(mOptions.dMm) + " --seeds " + JoinSeeds(mOptions.seeds);
  for (const std::string& s : mOptions.overrides) settings += " --set " + s;
  WriteFileAtomically(dir / "pareto.svg", ParetoSvg(mVariants, stats, front, mOptions.toleranceDeg,
                                                    settings.size() <= 120 ? settings : settings.substr(0, 117) + "..."));

  // report.md: the answer first.
  std::string md = "# Fidelity map: angle error against run time\n\n";
  md += ReportAnswer(mOptions, mVariants, stats, pick, refComplete);
  md += KnobByKnob(mVariants, stats, mOptions.toleranceDeg);
  md += ReportRunsAndRule(mOptions, state);
  md += VariantTable(mOptions, mVariants, stats, front, pick);
  md += MeasuresReport(mVariants, stats, mOptions.toleranceDeg, judged);
  md += ReportFrontAndGaps(mOptions, mVariants, runs, stats, front, state, mMachine);
  WriteFileAtomically(dir / "report.md", md);
}

}  // namespace repose
