// The error figure is honest: each variant's bias (its seed mean less the reference's) comes with
// its standard error, a bias the seeds cannot tell from zero is marked "within seed scatter", and
// the pick goes by the 95% prediction bound of a fresh run's deviation as the variant will be used
// (fidelity_stats.cpp). A variant with a failed run has no error figure: "broke" in every file.
// Signs are kept: negative = the variant's angle is lower. Cost is given two ways: wall seconds of one-thread runs made in
// this map (ratios of runs from other invocations or machines mean little) and sphere-steps, which
// do not depend on the machine; CPU seconds sit beside the wall seconds to show a loaded machine.

#include "fidelity/fidelity_outputs.h"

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
#include "report/svg_canvas.h"

namespace repose {

namespace {

using nlohmann::json;

const auto F = Format;  // short: the report formats many numbers

std::string Joined(const std::vector<std::string>& items, const char* sep) {
  std::string text;
  for (const std::string& item : items) {
    if (!text.empty()) text += sep;
    text += item;
  }
  return text;
}

std::string RunCommand(const FidelityOptions& options, const FidelityVariant& v) {
  std::string command = "repose run";
  if (!options.scenePath.empty()) command += " " + options.scenePath;
  // The variant's own value of a key replaces the user's (it was derived from it).
  std::vector<std::string> sets;
  for (const std::string& user : options.overrides) {
    const std::string key = user.substr(0, user.find('=') + 1);
    if (std::none_of(v.sets.begin(), v.sets.end(), [&](const std::string& own) { return own.rfind(key, 0) == 0; })) {
      sets.push_back(user);
    }
  }
  sets.insert(sets.end(), v.sets.begin(), v.sets.end());
  if (!sets.empty()) command += " " + SetsText(sets);
  if (v.dScale != 1.0) command += " --set repose.d=<" + FormatG(v.dScale, 6) + " x d>";
  return command;
}

/// "0.42" for a finite bound, "none" when no seed scatter was measured (one seed).
std::string BoundText(double bound) { return std::isfinite(bound) ? F("%.2f", bound) : std::string("none"); }

std::string ErrorText(const FidelityPoint& p, bool oneSeedForm, bool reference) {
  if (p.Broke()) return "broke (" + std::to_string(p.failed) + " failed)";
  std::string text;
  if (!reference) {
    text = F("%+.2f", p.errorDeg) + " ± " + F("%.2f", p.seErrorDeg);
    if (p.withinScatter) text += " (within seed scatter)";
    if (oneSeedForm) text += ", worst run " + F("%+.2f", p.worstSingleDeg);
  } else {
    text = "worst run " + F("%+.2f", p.worstSingleDeg) + " against its other seeds";
  }
  return text + "; bound " + BoundText(p.boundDeg);
}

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

/// The markers' colour by the knobs a variant turns.
const char* Colour(const FidelityVariant& v) {
  if (v.name == "reference") return "#000000";
  if (v.combination) return "#7b3294";
  const std::string& k = v.knobs.front();
  if (k == "dt") return "#1f5fa8";
  if (k == "precision") return "#666666";
  if (k == "scale") return "#d0611a";
  if (k == "G") return "#2a9d4b";
  if (k == "coarse") return "#17a2b8";
  return "#b8860b";  // rest
}

std::string ParetoSvg(const std::vector<FidelityVariant>& variants, const std::vector<VariantStats>& stats,
                      const std::vector<std::size_t>& front, double tolerance, const std::string& note) {
  SvgCanvas canvas(900.0, 620.0, 80.0, 200.0, 62.0, 70.0);
  double tMin = INFINITY, tMax = 0.0, eMax = tolerance * 2.0;
  for (const VariantStats& s : stats) {
    if (s.RunSeconds() <= 0.0) continue;
    tMin = std::min(tMin, s.RunSeconds());
    tMax = std::max(tMax, s.RunSeconds());
    if (s.broke || !std::isfinite(s.maxBoundDeg)) continue;  // drawn at the top edge: it would squash every other
    eMax = std::max(eMax, s.maxBoundDeg);
  }
  if (!(tMax > 0.0)) {
    tMin = 1.0;
    tMax = 10.0;
  }
  SvgCanvas::Axis x{std::pow(10.0, std::floor(std::log10(tMin))), std::pow(10.0, std::ceil(std::log10(tMax * 1.0001))),
                    true, "run time of one angle at every d: CPU s of one-thread runs (log scale)"};
  if (x.max <= x.min) x.max = x.min * 10.0;
  const double eStep = NiceStep(eMax, 6.0);
  SvgCanvas::Axis y{0.0, std::ceil(eMax * 1.1 / eStep) * eStep, false,
                    "95% bound of a fresh run's |angle error|, largest over d [deg]"};
  canvas.SetAxes(x, y);
  canvas.DrawFrame("Fidelity map: angle error against run time", note);

  canvas.Line(canvas.X(x.min), canvas.Y(tolerance), canvas.X(x.max), canvas.Y(tolerance),
              "stroke=\"#c00\" stroke-dasharray=\"6,4\"");
  canvas.Text(canvas.X(x.max) - 4, canvas.Y(tolerance) - 5, "tolerance " + F("%.2g", tolerance) + " deg", "end",
              " fill=\"#c00\" font-size=\"12\"");
  // The front as a staircase: from each point, level to the next cheaper-and-better one.
  std::vector<std::pair<double, double>> stairs;
  for (std::size_t k = 0; k < front.size(); ++k) {
    const VariantStats& s = stats[front[k]];
    if (k > 0) stairs.push_back({canvas.X(s.RunSeconds()), stairs.back().second});
    stairs.push_back({canvas.X(s.RunSeconds()), canvas.Y(s.maxBoundDeg)});
  }
  if (stairs.size() > 1) canvas.Polyline(stairs, "stroke=\"#7b3294\" stroke-width=\"1.5\" stroke-opacity=\"0.6\"");

  for (const VariantStats& s : stats) {
    if (s.RunSeconds() <= 0.0) continue;
    const FidelityVariant& v = variants[s.variant];
    const double cx = canvas.X(s.RunSeconds());
    const bool top = s.broke || !std::isfinite(s.maxBoundDeg);
    const double cy = canvas.Y(top ? y.max : std::min(y.max, s.maxBoundDeg));
    if (!top) {  // down to |bias| at the d of the largest bound: the rest of the bound is scatter
      double bias = 0.0;
      for (const FidelityPoint& p : s.points) {
        if (p.boundDeg == s.maxBoundDeg) bias = std::fabs(p.errorDeg);
      }
      canvas.Line(cx, canvas.Y(std::min(y.max, bias)), cx, cy, std::string("stroke=\"") + Colour(v) + "\"");
    }
    const bool onFront = std::find_if(front.begin(), front.end(), [&](std::size_t i) { return &stats[i] == &s; }) != front.end();
    const std::string fill = s.oneSeedForm ? "fill=\"white\"" : std::string("fill=\"") + Colour(v) + "\"";
    canvas.Circle(cx, cy, onFront ? 5.5 : 4.0,
                  fill + " stroke=\"" + Colour(v) + "\" stroke-width=\"" + (onFront ? "2" : "1") + "\"" +
                      (s.complete && !s.broke ? "" : " stroke-dasharray=\"2,2\""));
    // Names for the front and the broken only: the rest crowd each other (report.md lists all).
    if (onFront) canvas.Text(cx + 7, cy - 6, s.Name(variants), "start", " font-size=\"10\" fill=\"#333\"");
    if (s.broke) canvas.Text(cx + 7, cy + 14, s.Name(variants) + ": broke", "start", " font-size=\"10\" fill=\"#c00\"");
  }
  const double lx = 900.0 - 190.0;
  const char* entries[][2] = {{"#000000", "reference"}, {"#1f5fa8", "step (dt)"},   {"#666666", "float law"},
                              {"#d0611a", "rig scale"}, {"#2a9d4b", "shear modulus"}, {"#b8860b", "rest stop"}, {"#17a2b8", "coarse grains"},
                              {"#7b3294", "combination / front"}};
  double ly = 80.0;
  for (const auto& entry : entries) {
    canvas.Circle(lx + 8, ly - 4, 4.0, std::string("fill=\"") + entry[0] + "\"");
    canvas.Text(lx + 20, ly, entry[1], "start", " font-size=\"12\"");
    ly += 20.0;
  }
  canvas.Circle(lx + 8, ly - 4, 4.0, "fill=\"white\" stroke=\"#000\"");
  canvas.Text(lx + 20, ly, "one seed per d (x1)", "start", " font-size=\"12\"");
  ly += 20.0;
  canvas.Text(lx, ly + 6, "bars: from |bias| up to the bound", "start", " font-size=\"11\" fill=\"#555\"");
  canvas.Text(lx, ly + 22, "dashed: incomplete or broke", "start", " font-size=\"11\" fill=\"#555\"");
  canvas.Text(lx, ly + 38, "broke: on the top edge", "start", " font-size=\"11\" fill=\"#555\"");
  canvas.Text(lx, ly + 54, "named: the Pareto front", "start", " font-size=\"11\" fill=\"#555\"");
  // Broken variants with no run time to place them by (refused at setup): named under the legend.
  double by = ly + 78;
  for (const VariantStats& s : stats) {
    if (!s.broke || s.oneSeedForm || s.RunSeconds() > 0.0) continue;
    canvas.Text(lx, by, s.Name(variants) + ": broke (no run time)", "start", " font-size=\"10\" fill=\"#c00\"");
    by += 14.0;
  }
  return canvas.Finish();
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

  // fidelity.json
  json j;
  j["tolerance_deg"] = mOptions.toleranceDeg;
  j["d_mm"] = mOptions.dMm;
  j["seeds"] = mOptions.seeds;
  j["scene"] = mOptions.scenePath.empty() ? json("the paper's scene") : json(mOptions.scenePath);
  j["overrides"] = mOptions.overrides;
  j["runs_done"] = state.Done();
  j["runs_planned"] = state.results.size();
  j["reference_complete"] = refComplete;
  j["pick"] = pick && refComplete ? StatJson(mVariants, mOptions, stats[*pick]) : json(nullptr);
  json frontJson = json::array();
  for (const std::size_t i : front) frontJson.push_back(stats[i].Name(mVariants));
  j["front"] = frontJson;
  json all = json::array();
  for (const VariantStats& s : stats) all.push_back(StatJson(mVariants, mOptions, s));
  j["variants"] = all;
  j["machine"] = mMachine;
  j["build"] = dem::BuildConfigString();
  j["error_rule"] =
      "error (the bias) = seed-mean alpha_deg of the variant - the reference's, per d, se_error^2 = s_v^2/m_v + "
      "s_ref^2/m_ref with s_v, s_ref each pooled over d; a variant used with n seeds per d (all seeds; x1: 1) passes "
      "at d when bound95 = |error| + t_{0.975,dof} x sqrt(se_error^2 + s_v^2/n) <= tolerance_deg (dof by "
      "Welch-Satterthwaite); the pick: the cheapest that passes at every d. 'within seed scatter': |error| <= "
      "t_{0.975} x se_error. The reference's own forms: bias 0, bound t x s_ref/sqrt(n); its single runs are compared "
      "with the mean of its other seeds. 'broke': a run failed, no figure";
  WriteFileAtomically(dir / "fidelity.json", j.dump(2) + "\n");

  std::string settings = "repose fidelity" + (mOptions.scenePath.empty() ? std::string() : " " + mOptions.scenePath) +
                         " --d " + JoinNumbers(mOptions.dMm) + " --seeds " + JoinSeeds(mOptions.seeds);
  for (const std::string& s : mOptions.overrides) settings += " --set " + s;
  WriteFileAtomically(dir / "pareto.svg", ParetoSvg(mVariants, stats, front, mOptions.toleranceDeg,
                                                    settings.size() <= 120 ? settings : settings.substr(0, 117) + "..."));

  // report.md: the answer first.
  std::string md = "# Fidelity map: angle error against run time\n\n";
  if (!refComplete) {
    md += "**No answer yet**: the reference (the scene as given) has not finished at every d and seed.\n\n";
  } else if (pick && !(stats[*pick].variant == 0 && !stats[*pick].oneSeedForm)) {
    const VariantStats& s = stats[*pick];
    md += "**The cheapest setting whose fresh run stays within " + F("%.2g", mOptions.toleranceDeg) +
          " deg of the reference at every d (95% prediction bound): `" +
          s.Name(mVariants) + "`** (" + (mVariants[s.variant].sets.empty() ? std::string("the scene as given") : "`" + SetsText(mVariants[s.variant].sets) + "`") +
          "), **" + F("%.1f", s.speedupRun) + "x cheaper in run time** (CPU seconds of one-thread runs; " +
          F("%.1f", s.speedupWall) + "x in wall time) and " + F("%.1f", s.speedupSphereSteps) +
          "x in sphere-steps than the reference; largest bound " + F("%.2f", s.maxBoundDeg) + " deg (bias up to " +
          F("%.2f", s.maxAbsErrorDeg) + " deg).\n\n";
    if (s.speedupRun < 10.0) md += "That is below a 10x saving; the knobs below show where each one breaks.\n\n";
  } else {
    md += "**No cheaper variant's fresh run stays within " + F("%.2g", mOptions.toleranceDeg) +
          " deg of the reference at every d (95% prediction bound)**: run the scene as given.\n\n";
  }
  md += KnobByKnob(mVariants, stats, mOptions.toleranceDeg);
  md += "Runs: " + std::to_string(state.Done()) + " of " + std::to_string(state.results.size()) + " done. Reference: " +
        (mOptions.scenePath.empty() ? std::string("the paper's scene") : mOptions.scenePath) +
        (mOptions.overrides.empty() ? std::string() : " with `" + SetsText(mOptions.overrides) + "`") + ", d = " +
        JoinNumbers(mOptions.dMm) + " mm, seeds " + JoinSeeds(mOptions.seeds) + ".\n\n";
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

  std::vector<std::string> header{"variant", "knobs"};
  for (const double d : mOptions.dMm) header.push_back("error at d = " + FormatG(d, 6) + " mm [deg]");
  header.insert(header.end(), {"max |bias|", "max bound", "pooled sd (dof)", "wall s", "CPU s", "sphere-steps", "speed-up wall", "speed-up run (CPU)", "speed-up sphere-steps",
                               "status"});
  std::vector<std::vector<std::string>> rows;
  for (const VariantStats& s : stats) {
    std::vector<std::string> row{s.Name(mVariants), Joined(mVariants[s.variant].knobs, "+")};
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
  md += "\n## The Pareto front\n\nCheapest first: no other variant is both cheaper and of a smaller bound.\n\n";
  for (const std::size_t i : front) {
    md += "- `" + stats[i].Name(mVariants) + "`: bound " + BoundText(stats[i].maxBoundDeg) + " deg (bias up to " +
          F("%.2f", stats[i].maxAbsErrorDeg) + "), " +
          F("%.2f", stats[i].speedupRun) + "x run time, `" + RunCommand(mOptions, mVariants[stats[i].variant]) + "`\n";
  }
  // Why each broken variant broke: its first failed run.
  std::string broke;
  for (std::size_t v = 0; v < mVariants.size(); ++v) {
    const auto first = std::find_if(runs.begin(), runs.end(), [&](const FidelityRun& r) { return r.variant == v && r.result.failed; });
    if (first == runs.end()) continue;
    broke += "- `" + mVariants[v].name + "` at d = " + FormatG(first->dMm, 6) + " mm, seed " + std::to_string(first->seed) +
             ": " + (first->result.refused ? "refused at setup: " : "the run failed: ") + first->result.failure + "\n";
  }
  if (!broke.empty()) md += "\n## Variants that broke\n\n" + broke;
  const std::vector<std::string> unfinished = state.Unfinished();
  if (!unfinished.empty()) {
    md += "\n## Not done (" + std::to_string(unfinished.size()) + ")\n\nRerun the same command to continue.\n\n";
    for (std::size_t k = 0; k < unfinished.size() && k < 40; ++k) md += "- " + unfinished[k] + "\n";
    if (unfinished.size() > 40) md += "- ... and " + std::to_string(unfinished.size() - 40) + " more\n";
  }
  md += "\nMachine: " + mMachine + "; build: " + dem::BuildConfigString() + "; this invocation " +
        FormatDuration(state.seconds) + ".\n";
  WriteFileAtomically(dir / "report.md", md);
}

}  // namespace repose
