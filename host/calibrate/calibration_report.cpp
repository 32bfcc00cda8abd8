#include "calibrate/calibration_report.h"

#include <algorithm>

#include "batch/case_lists.h"
#include "calibrate/calibration_cost.h"
#include "common/text_format.h"
#include "dem/world.h"
#include "report/markdown_table.h"

namespace repose {

namespace {

/// The heading and what is asked: the scene, the seeds, the stop, the range and the cheap level.
std::string AskedText(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap) {
  const CalibrateParam& p = o.params[0];
  std::string md = "# Calibration of `" + p.key + "` to " + Format("%.2f", o.targetDeg) + " deg\n\n";
  md += "Scene: " + (o.scenePath.empty() ? std::string("the paper's scene") : "`" + o.scenePath + "`");
  for (const std::string& s : o.overrides) md += ", `--set " + s + "`";
  md += "; seeds " + JoinSeeds(o.seeds) + "; the stop: the 95% interval's half-width within " +
        (o.toleranceDeg > 0.0 ? Format("%.2f", o.toleranceDeg) + " deg of angle" : std::string()) +
        (o.toleranceDeg > 0.0 && o.toleranceValue > 0.0 ? " and " : "") +
        (o.toleranceValue > 0.0 ? FormatG(o.toleranceValue, 3) + " of the parameter" : std::string()) + ", or " +
        std::to_string(o.maxRuns) + " runs" + (o.maxCpuHours > 0.0 ? " or " + FormatG(o.maxCpuHours, 3) + " CPU hours" : "") +
        "; range " + FormatG(p.lo, 6) + " to " + FormatG(p.hi, 6) + (SearchedInLog(p) ? " (searched in log10)" : "") + ".";
  if (o.targetSdDeg > 0.0) md += " The target's own standard uncertainty: " + Format("%.2f", o.targetSdDeg) + " deg.";
  md += "\n";
  md += cheap ? "Early runs at **" + cheap->name + "** (" + cheap->source + ", " + std::to_string(cheap->seeds.size()) +
                    " seed(s)) place the runs; the answer rests on the runs at the scene's own settings alone.\n\n"
              : "Every run at the scene's own settings.\n\n";
  md += "The model (docs/calibration-statistics.md): every run is a draw around a smooth response, a line or a parabola in the "
        "parameter near the answer, with one run's scatter pooled from the residuals; the value's interval inverts that fit "
        "(Fieller's interval for a line) with Student's t for the scatter's degrees of freedom.\n\n";
  return md;
}

/// One search's answer: its value and intervals, its prediction, its own runs and its command.
std::string AnswerText(const CalibrateOptions& o, const CalibrationAnswer& a, const std::optional<double>& secondary) {
  const CalibrateParam& p = o.params[0];
  std::string md = "**" + p.key + " = " + FormatG(a.value, 4) + "**, 95% interval " + FormatG(a.lo95, 3) +
                   (a.lo95Bounded ? "" : " (the range's end)") + " to " + FormatG(a.hi95, 3) + (a.hi95Bounded ? "" : " (the range's end)") +
                   " (68%: " + FormatG(a.lo68, 3) + " to " + FormatG(a.hi68, 3) + "). In angle the 95% half-width is " +
                   Format("%.2f", a.halfWidthDeg) + " deg, against one run's scatter of " + Format("%.2f", a.sdRunDeg) + " deg (" +
                   FormatG(a.dof, 3) + " degrees of freedom; " + Format("%.2f", a.sdAllRunsDeg) + " deg over all " +
                   std::to_string(a.fullRuns) + " full runs of the fit, a " + (a.degree == 2 ? "parabola" : "line") + ", slope " +
                   FormatG(a.slopeDegPerUnit, 3) + " deg per unit). " +
                   (a.converged ? "Stopped: " : "**The tolerance was not reached**: ") + a.stopReason + ".\n\n";
  md += "At the answer the model predicts " + Format("%.2f", a.predictedDeg) + " deg: one new run " + Format("%.2f", a.oneRunLo) +
        " to " + Format("%.2f", a.oneRunHi) + " deg, a " + std::to_string(a.meanSeeds) + "-seed mean " + Format("%.2f", a.meanLo) +
        " to " + Format("%.2f", a.meanHi) + " deg (95%). ";
  if (!a.ownAnglesDeg.empty()) {
    std::string each;
    for (const double v : a.ownAnglesDeg) each += (each.empty() ? "" : ", ") + Format("%.2f", v);
    const bool inside = a.meanLo <= OwnMean(a) && OwnMean(a) <= a.meanHi;
    md += "**Its own runs** at seeds " + JoinSeeds(o.seeds) + ": " + each + " deg, mean " + Format("%.2f", OwnMean(a)) + " deg, " +
          (inside ? "inside" : "**outside**") + " the prediction.";
  } else {
    md += "Its own runs: not made yet.";
  }
  if (a.cheapOffsetDeg) {
    md += " The cheap level reads " + Format("%+.2f", *a.cheapOffsetDeg) + " deg (SE " + Format("%.2f", a.cheapOffsetSeDeg) +
          ") against the scene's own settings there.";
  }
  md += "\n\n";
  md += "Run it: `" + AnswerCommand(o, a, secondary) + "`" +
        (secondary ? std::string() : " (or `repose run calibrated.toml`, the same scene)") + "\n\n";
  return md;
}

/// One search: its answer (or why none), then the table of its values.
std::string CurveText(const CalibrateOptions& o, const CurveSearch& curve) {
  std::string md;
  if (curve.secondary) md += "## At " + o.params[1].key + " = " + FormatG(*curve.secondary, 6) + "\n\n";
  if (curve.answer) {
    md += AnswerText(o, *curve.answer, curve.secondary);
  } else if (!curve.error.empty()) {
    md += "**No value:** " + curve.error + "\n\n";
  } else {
    md += "Running.\n\n";
  }
  std::vector<std::vector<std::string>> rows;
  for (const CalibrationPoint& pt : curve.history) {
    rows.push_back({FormatG(pt.value, 6), FidelityName(pt.fidelity), pt.phase, std::to_string(pt.anglesDeg.size()),
                    pt.anglesDeg.empty() ? "-" : Format("%.2f", pt.MeanDeg()), Format("%.2f", pt.SdDeg()),
                    std::to_string(pt.brokeRuns)});
  }
  if (!rows.empty()) {
    md += MarkdownTable({o.params[0].key, "fidelity", "phase", "runs", "mean [deg]", "sd [deg]", "broke"}, rows, "rllrrrr") + "\n";
    md += "Phases: known (runs of the same scenes made before, taken by --reuse), grid, locate (cheap runs at the cheap fit's root), "
          "round (runs at the scene's own settings about the root, at new seeds), answer (the answer's own runs).\n\n";
  }
  return md;
}

/// The runs made and taken, their time and sphere-steps, against a plain grid at the answer's resolution.
std::string CostText(const CalibrateOptions& o, const CalibrationCost& cost) {
  std::string md = "## Cost\n\n" + std::to_string(cost.runs) + " runs (" + std::to_string(cost.cheapRuns) + " cheap, " +
                   std::to_string(cost.fullRuns) + " at the scene's own settings" +
                   (cost.reusedRuns > 0 ? "; " + std::to_string(cost.reusedRuns) + " of them taken from finished runs of the same scene, at no cost" : "") +
                   "), " + FormatDuration(cost.wallS) + " of run time (" + FormatDuration(cost.cpuS) + " CPU), " +
                   FormatG(cost.sphereSteps, 3) + " sphere-steps.";
  if (cost.gridValues > 0 && cost.fullMade > 0) {
    const double perRunSteps = cost.fullSphereSteps / static_cast<double>(cost.fullMade);
    const double perRunWall = cost.fullWallS / static_cast<double>(cost.fullMade);
    const double gridRuns = static_cast<double>(cost.gridValues * o.seeds.size());
    md += " A plain grid of full runs at the answer's resolution (the width of its 95% interval) would need " +
          std::to_string(cost.gridValues) + " values x " + std::to_string(o.seeds.size()) + " seeds = " +
          FormatG(gridRuns, 4) + " runs, about " + FormatG(gridRuns * perRunSteps, 3) + " sphere-steps (" +
          Format("%.1f", gridRuns * perRunSteps / std::max(cost.sphereSteps, 1.0)) + " x this calibration) and " +
          FormatDuration(gridRuns * perRunWall) + ".";
  }
  return md;
}

}  // namespace

std::string CalibrationReport(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap,
                              const std::vector<CalibrationRunKey>& keys, const std::vector<CurveSearch>& curves,
                              const BatchState& state, const std::string& machine) {
  std::string md = AskedText(o, cheap);
  for (const CurveSearch& curve : curves) md += CurveText(o, curve);
  md += CostText(o, CostOf(keys, state, o, curves));
  md += "\n\nMachine: " + machine + ", build `" + dem::BuildConfigString() + "`. Every run: `cases/<name>/`.\n";
  return md;
}

}  // namespace repose
