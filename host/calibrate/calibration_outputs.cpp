#include "calibrate/calibration_outputs.h"

#include <algorithm>
#include <cmath>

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

namespace fs = std::filesystem;

const char* const cCheapColour = "#e08a1e";
const char* const cFullColour = "#1f5fa8";
const char* const cAnswerColour = "#2a9d4b";

const char* FidelityName(EFidelity f) { return f == EFidelity::Cheap ? "cheap" : "full"; }

SearchSettings SettingsOf(const CalibrateParam& p) {
  SearchSettings s;
  s.lo = p.lo, s.hi = p.hi;
  return s;
}


/// The totals of the runs done, and what a plain grid of full runs at the answer's resolution costs.
struct Cost {
  std::size_t runs = 0, cheapRuns = 0, fullRuns = 0;
  std::size_t reusedRuns = 0;  ///< taken from finished runs of the same scene: not in the sums
  double wallS = 0.0, cpuS = 0.0, sphereSteps = 0.0;
  double fullWallS = 0.0, fullSphereSteps = 0.0;  ///< sums over the full runs made
  std::size_t fullMade = 0;                       ///< full runs made (not reused)
  std::size_t gridValues = 0;                     ///< a plain grid's values at the answer's resolution (0: no answer)
};

Cost CostOf(const std::vector<CalibrationRunKey>& keys, const BatchState& state, const CalibrateOptions& o,
            const std::vector<CurveSearch>& curves) {
  Cost c;
  for (std::size_t i = 0; i < keys.size() && i < state.results.size(); ++i) {
    if (!state.results[i]) continue;
    const CaseResult& r = *state.results[i];
    ++c.runs;
    (keys[i].fidelity == EFidelity::Cheap ? c.cheapRuns : c.fullRuns)++;
    if (r.reusedFrom) {
      ++c.reusedRuns;
      continue;
    }
    c.wallS += r.wallSeconds.value_or(0.0);
    c.cpuS += r.cpuSeconds.value_or(0.0);
    c.sphereSteps += r.sphereSteps;
    if (keys[i].fidelity == EFidelity::Full) {
      c.fullWallS += r.wallSeconds.value_or(0.0), c.fullSphereSteps += r.sphereSteps;
      ++c.fullMade;
    }
  }
  // The grid a user would run without the search: spaced at the width of the answer's interval
  // (in the search's coordinate), every value at every seed, at the scene's own settings.
  const SearchSettings s = SettingsOf(o.params[0]);
  const auto u = [&](double v) { return LogScale(s) ? std::log10(v) : v; };
  for (const CurveSearch& curve : curves) {
    if (!curve.answer) continue;
    const double width = std::fabs(u(curve.answer->hi95) - u(curve.answer->lo95));
    if (!(width > 0.0)) continue;
    c.gridValues += static_cast<std::size_t>(std::ceil((u(s.hi) - u(s.lo)) / width)) + 1;
  }
  return c;
}

double OwnMean(const CalibrationAnswer& a) {
  double sum = 0.0;
  for (const double v : a.ownAnglesDeg) sum += v;
  return a.ownAnglesDeg.empty() ? NAN : sum / static_cast<double>(a.ownAnglesDeg.size());
}

nlohmann::json AnswerJson(const CalibrateOptions& o, const CalibrationAnswer& a, const std::optional<double>& secondary) {
  // The scene as calibrated: the user's overrides, then the value(s).
  std::string set;
  for (const std::string& s : o.overrides) set += " --set " + s;
  set += " --set " + o.params[0].key + "=" + FormatG(a.value, 6);
  if (secondary) set += " --set " + o.params[1].key + "=" + FormatG(*secondary, 6);
  return {{"value", a.value},
          {"interval_95", {a.lo95, a.hi95}},
          {"interval_95_bounded", {a.lo95Bounded, a.hi95Bounded}},
          {"interval_68", {a.lo68, a.hi68}},
          {"half_width_95", a.halfWidthValue},
          {"half_width_95_deg", a.halfWidthDeg},
          {"slope_deg_per_unit", a.slopeDegPerUnit},
          {"response", a.degree == 2 ? "parabola" : "line"},
          {"full_runs_in_fit", a.fullRuns},
          {"sd_run_deg", a.sdRunDeg},
          {"sd_dof", a.dof},
          {"sd_all_runs_deg", a.sdAllRunsDeg},
          {"sd_all_runs_dof", a.dofAllRuns},
          {"predicted_deg", a.predictedDeg},
          {"one_run_95_deg", {a.oneRunLo, a.oneRunHi}},
          {"mean_seeds", a.meanSeeds},
          {"mean_95_deg", {a.meanLo, a.meanHi}},
          {"cheap_offset_deg", a.cheapOffsetDeg ? nlohmann::json(*a.cheapOffsetDeg) : nlohmann::json(nullptr)},
          {"cheap_offset_se_deg", a.cheapOffsetDeg ? nlohmann::json(a.cheapOffsetSeDeg) : nlohmann::json(nullptr)},
          {"own_runs_deg", a.ownAnglesDeg},
          {"own_runs_broke", a.ownBroke},
          {"own_mean_deg", a.ownAnglesDeg.empty() ? nlohmann::json(nullptr) : nlohmann::json(OwnMean(a))},
          {"own_mean_within_prediction", !a.ownAnglesDeg.empty() && a.meanLo <= OwnMean(a) && OwnMean(a) <= a.meanHi},
          {"converged", a.converged},
          {"stop_reason", a.stopReason},
          {"command", "repose run" + std::string(o.scenePath.empty() ? "" : " " + o.scenePath) + set}};
}

std::string JsonText(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap,
                     const std::vector<CalibrationRunKey>& keys, const std::vector<CurveSearch>& curves,
                     const BatchState& state, const std::string& machine) {
  nlohmann::json j;
  j["scene"] = o.scenePath.empty() ? "the paper's scene" : o.scenePath;
  j["overrides"] = o.overrides;
  j["target_deg"] = o.targetDeg;
  j["target_sd_deg"] = o.targetSdDeg;
  j["tolerance_deg"] = o.toleranceDeg;
  j["tolerance_value"] = o.toleranceValue;
  j["max_runs"] = o.maxRuns;
  j["max_cpu_hours"] = o.maxCpuHours;
  j["seeds"] = o.seeds;
  nlohmann::json params = nlohmann::json::array();
  for (const CalibrateParam& p : o.params) params.push_back({{"key", p.key}, {"range", {p.lo, p.hi}}, {"log_scale", LogScale(SettingsOf(p))}});
  j["params"] = params;
  j["fidelity"] = cheap ? nlohmann::json{{"name", cheap->name}, {"sets", cheap->sets}, {"seeds", cheap->seeds}, {"source", cheap->source}}
                        : nlohmann::json(nullptr);
  bool done = true, failed = false;
  nlohmann::json jc = nlohmann::json::array();
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const CurveSearch& curve = curves[c];
    done = done && (curve.answer || !curve.error.empty());
    failed = failed || !curve.error.empty();
    nlohmann::json values = nlohmann::json::array();
    for (const CalibrationPoint& p : curve.history) {
      values.push_back({{"value", p.value},
                        {"fidelity", FidelityName(p.fidelity)},
                        {"phase", p.phase},
                        {"angles_deg", p.anglesDeg},
                        {"mean_deg", p.anglesDeg.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.MeanDeg())},
                        {"sd_deg", p.SdDeg()},
                        {"broke_runs", p.brokeRuns}});
    }
    jc.push_back({{"secondary", curve.secondary ? nlohmann::json(*curve.secondary) : nlohmann::json(nullptr)},
                  {"answer", curve.answer ? AnswerJson(o, *curve.answer, curve.secondary) : nlohmann::json(nullptr)},
                  {"error", curve.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(curve.error)},
                  {"values", values}});
  }
  j["status"] = !done ? "running" : (o.params.size() == 1 && failed ? "error" : "done");
  if (o.params.size() == 1) j["answer"] = jc[0]["answer"];
  j["curves"] = jc;
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < keys.size() && i < state.results.size(); ++i) {
    const CalibrationRunKey& k = keys[i];
    nlohmann::json run{{"case", (*state.plan)[i].name}, {"value", k.value}, {"fidelity", FidelityName(k.fidelity)},
                       {"phase", k.phase}, {"seed", k.seed}};
    if (curves[k.curve].secondary) run["secondary"] = *curves[k.curve].secondary;
    if (const std::optional<CaseResult>& r = state.results[i]) {
      run["alpha_deg"] = r->failed ? nlohmann::json(nullptr) : nlohmann::json(r->alphaDeg);
      run["failed"] = r->failed;
      run["wall_s"] = r->wallSeconds ? nlohmann::json(*r->wallSeconds) : nlohmann::json(nullptr);
      run["cpu_s"] = r->cpuSeconds ? nlohmann::json(*r->cpuSeconds) : nlohmann::json(nullptr);
      run["sphere_steps"] = r->sphereSteps;
      run["reused_from"] = r->reusedFrom ? nlohmann::json(*r->reusedFrom) : nlohmann::json(nullptr);
    } else {
      run["alpha_deg"] = nullptr;
      run["not_done"] = true;
    }
    runs.push_back(run);
  }
  j["runs"] = runs;
  const Cost cost = CostOf(keys, state, o, curves);
  j["cost"] = {{"runs", cost.runs},
               {"cheap_runs", cost.cheapRuns},
               {"full_runs", cost.fullRuns},
               {"reused_runs", cost.reusedRuns},
               {"wall_s", cost.wallS},
               {"cpu_s", cost.cpuS},
               {"sphere_steps", cost.sphereSteps},
               {"plain_grid_values", cost.gridValues},
               {"plain_grid_runs", cost.gridValues * o.seeds.size()}};
  j["build"] = dem::BuildConfigString();
  j["machine"] = machine;
  return j.dump(2) + "\n";
}

/// The y range over every angle, with a margin; the target inside.
SvgCanvas::Axis AngleAxis(const std::vector<CurveSearch>& curves, double target) {
  double lo = target, hi = target;
  for (const CurveSearch& c : curves)
    for (const CalibrationPoint& p : c.history)
      for (const double a : p.anglesDeg) lo = std::min(lo, a), hi = std::max(hi, a);
  const double step = NiceStep(std::max(hi - lo, 1.0), 6.0);
  return SvgCanvas::Axis{std::floor(lo / step) * step - step, std::ceil(hi / step) * step + step, false, "angle of repose [deg]",
                         step, "%g"};
}

SvgCanvas::Axis ParamAxis(const CalibrateParam& p) {
  const bool log = LogScale(SettingsOf(p));
  return SvgCanvas::Axis{log ? p.lo / 1.15 : p.lo - 0.05 * (p.hi - p.lo), log ? p.hi * 1.15 : p.hi + 0.05 * (p.hi - p.lo), log,
                         p.key, 0.0, "%g"};
}

std::string CurveSvg(const CalibrateOptions& o, const std::vector<CurveSearch>& curves) {
  SvgCanvas canvas(900, 560, 80, 30, 60, 70);
  canvas.SetAxes(ParamAxis(o.params[0]), AngleAxis(curves, o.targetDeg));
  canvas.DrawFrame("Calibration of " + o.params[0].key + " to " + Format("%.2f", o.targetDeg) + " deg",
                   "dots: each run; rings: means of a value, bars +-1 sd; band: target +- tolerance; green: the answer, its 95% interval and its own runs");
  // The target band.
  const double x0 = canvas.X(ParamAxis(o.params[0]).min), x1 = canvas.X(ParamAxis(o.params[0]).max);
  const double yTop = canvas.Y(o.targetDeg + o.toleranceDeg), yBottom = canvas.Y(o.targetDeg - o.toleranceDeg);
  canvas.Rect(x0, yTop, x1 - x0, yBottom - yTop, "fill=\"#2a9d4b\" fill-opacity=\"0.12\"");
  canvas.Line(x0, canvas.Y(o.targetDeg), x1, canvas.Y(o.targetDeg), "stroke=\"#2a9d4b\" stroke-dasharray=\"6,4\"");
  for (const CurveSearch& c : curves) {
    if (c.answer) {
      // The interval and the value.
      const double a = canvas.X(c.answer->lo95), b = canvas.X(c.answer->hi95);
      canvas.Rect(a, canvas.Y(AngleAxis(curves, o.targetDeg).max), std::max(b - a, 1.0),
                  canvas.Y(AngleAxis(curves, o.targetDeg).min) - canvas.Y(AngleAxis(curves, o.targetDeg).max),
                  "fill=\"#2a9d4b\" fill-opacity=\"0.10\"");
      canvas.Line(canvas.X(c.answer->value), canvas.Y(AngleAxis(curves, o.targetDeg).min), canvas.X(c.answer->value),
                  canvas.Y(AngleAxis(curves, o.targetDeg).max), std::string("stroke=\"") + cAnswerColour + "\" stroke-width=\"1.5\"");
      for (const double own : c.answer->ownAnglesDeg) {
        canvas.Circle(canvas.X(c.answer->value), canvas.Y(own), 3.5, std::string("fill=\"") + cAnswerColour + "\"");
      }
    }
    std::vector<const CalibrationPoint*> sorted;
    for (const CalibrationPoint& p : c.history)
      if (!p.anglesDeg.empty() && p.fidelity == EFidelity::Full) sorted.push_back(&p);
    std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->value < b->value; });
    std::vector<std::pair<double, double>> line;
    for (const CalibrationPoint* p : sorted) line.emplace_back(canvas.X(p->value), canvas.Y(p->MeanDeg()));
    if (line.size() > 1) canvas.Polyline(line, std::string("stroke=\"") + cFullColour + "\" stroke-opacity=\"0.5\"");
    for (const CalibrationPoint& p : c.history) {
      if (p.anglesDeg.empty()) continue;
      const char* colour = p.fidelity == EFidelity::Cheap ? cCheapColour : cFullColour;
      const double x = canvas.X(p.value);
      for (const double a : p.anglesDeg) canvas.Circle(x, canvas.Y(a), 2.5, std::string("fill=\"") + colour + "\" fill-opacity=\"0.6\"");
      const double m = p.MeanDeg(), sd = p.SdDeg();
      canvas.Line(x, canvas.Y(m - sd), x, canvas.Y(m + sd), std::string("stroke=\"") + colour + "\"");
      canvas.Circle(x, canvas.Y(m), 5.0, std::string("fill=\"none\" stroke=\"") + colour + "\" stroke-width=\"1.5\"");
    }
  }
  // The legend: a row for the cheap runs only when there are some.
  bool anyCheap = false;
  for (const CurveSearch& c : curves)
    for (const CalibrationPoint& p : c.history) anyCheap = anyCheap || p.fidelity == EFidelity::Cheap;
  const double lx = canvas.X(ParamAxis(o.params[0]).min) + 14, ly = canvas.Y(AngleAxis(curves, o.targetDeg).max) + 14;
  const int rows = anyCheap ? 3 : 2;
  canvas.Rect(lx - 8, ly - 8, 330, rows * 20 + 8, "fill=\"white\" fill-opacity=\"0.9\" stroke=\"#999\"");
  canvas.Circle(lx + 6, ly + 6, 5.0, std::string("fill=\"none\" stroke=\"") + cFullColour + "\" stroke-width=\"1.5\"");
  canvas.Text(lx + 20, ly + 10, "at the scene's own settings", "start");
  double row = ly + 20;
  if (anyCheap) {
    canvas.Circle(lx + 6, row + 6, 5.0, std::string("fill=\"none\" stroke=\"") + cCheapColour + "\" stroke-width=\"1.5\"");
    canvas.Text(lx + 20, row + 10, "cheap runs (the early search)", "start");
    row += 20;
  }
  canvas.Line(lx, row + 6, lx + 12, row + 6, std::string("stroke=\"") + cAnswerColour + "\" stroke-width=\"1.5\"");
  canvas.Text(lx + 20, row + 10, "the answer and its interval", "start");
  return canvas.Finish();
}

std::string IsoSvg(const CalibrateOptions& o, const std::vector<CurveSearch>& curves) {
  SvgCanvas canvas(900, 560, 80, 30, 60, 70);
  const CalibrateParam& p = o.params[0];
  canvas.SetAxes(ParamAxis(o.params[1]), ParamAxis(p));
  canvas.DrawFrame("Values that give " + Format("%.2f", o.targetDeg) + " deg: " + p.key + " against " + o.params[1].key,
                   "each point a calibration of the first parameter, bars its 95% interval; crosses: no value in range");
  std::vector<std::pair<double, double>> line;
  for (const CurveSearch& c : curves) {
    const double x = canvas.X(*c.secondary);
    if (!c.answer) {
      if (c.error.empty()) continue;
      const double y = canvas.Y(ParamAxis(p).min) - 10;
      canvas.Line(x - 5, y - 5, x + 5, y + 5, "stroke=\"#c0392b\" stroke-width=\"2\"");
      canvas.Line(x - 5, y + 5, x + 5, y - 5, "stroke=\"#c0392b\" stroke-width=\"2\"");
      continue;
    }
    const CalibrationAnswer& a = *c.answer;
    canvas.Line(x, canvas.Y(std::max(a.lo95, ParamAxis(p).min)), x, canvas.Y(std::min(a.hi95, ParamAxis(p).max)),
                std::string("stroke=\"") + cFullColour + "\" stroke-width=\"1.5\"");
    canvas.Circle(x, canvas.Y(a.value), 5.0, std::string("fill=\"") + cFullColour + "\"");
    line.emplace_back(x, canvas.Y(a.value));
  }
  if (line.size() > 1) canvas.Polyline(line, std::string("stroke=\"") + cFullColour + "\" stroke-opacity=\"0.6\"");
  return canvas.Finish();
}

std::string ReportText(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap,
                       const std::vector<CalibrationRunKey>& keys, const std::vector<CurveSearch>& curves,
                       const BatchState& state, const std::string& machine) {
  const CalibrateParam& p = o.params[0];
  std::string md = "# Calibration of `" + p.key + "` to " + Format("%.2f", o.targetDeg) + " deg\n\n";
  md += "Scene: " + (o.scenePath.empty() ? std::string("the paper's scene") : "`" + o.scenePath + "`");
  for (const std::string& s : o.overrides) md += ", `--set " + s + "`";
  md += "; seeds " + JoinSeeds(o.seeds) + "; the stop: the 95% interval's half-width within " +
        (o.toleranceDeg > 0.0 ? Format("%.2f", o.toleranceDeg) + " deg of angle" : std::string()) +
        (o.toleranceDeg > 0.0 && o.toleranceValue > 0.0 ? " and " : "") +
        (o.toleranceValue > 0.0 ? FormatG(o.toleranceValue, 3) + " of the parameter" : std::string()) + ", or " +
        std::to_string(o.maxRuns) + " runs" + (o.maxCpuHours > 0.0 ? " or " + FormatG(o.maxCpuHours, 3) + " CPU hours" : "") +
        "; range " + FormatG(p.lo, 6) + " to " + FormatG(p.hi, 6) + (LogScale(SettingsOf(p)) ? " (searched in log10)" : "") + ".";
  if (o.targetSdDeg > 0.0) md += " The target's own standard uncertainty: " + Format("%.2f", o.targetSdDeg) + " deg.";
  md += "\n";
  md += cheap ? "Early runs at **" + cheap->name + "** (" + cheap->source + ", " + std::to_string(cheap->seeds.size()) +
                    " seed(s)) place the runs; the answer rests on the runs at the scene's own settings alone.\n\n"
              : "Every run at the scene's own settings.\n\n";
  md += "The model (docs/calibration-statistics.md): every run is a draw around a smooth response, a line or a parabola in the "
        "parameter near the answer, with one run's scatter pooled from the residuals; the value's interval inverts that fit "
        "(Fieller's interval for a line) with Student's t for the scatter's degrees of freedom.\n\n";
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const CurveSearch& curve = curves[c];
    if (curve.secondary) md += "## At " + o.params[1].key + " = " + FormatG(*curve.secondary, 6) + "\n\n";
    if (curve.answer) {
      const CalibrationAnswer& a = *curve.answer;
      md += "**" + p.key + " = " + FormatG(a.value, 4) + "**, 95% interval " + FormatG(a.lo95, 3) + (a.lo95Bounded ? "" : " (the range's end)") +
            " to " + FormatG(a.hi95, 3) + (a.hi95Bounded ? "" : " (the range's end)") + " (68%: " + FormatG(a.lo68, 3) + " to " +
            FormatG(a.hi68, 3) + "). In angle the 95% half-width is " + Format("%.2f", a.halfWidthDeg) + " deg, against one run's scatter of " +
            Format("%.2f", a.sdRunDeg) + " deg (" + FormatG(a.dof, 3) + " degrees of freedom; " + Format("%.2f", a.sdAllRunsDeg) +
            " deg over all " + std::to_string(a.fullRuns) + " full runs of the fit, a " + (a.degree == 2 ? "parabola" : "line") +
            ", slope " + FormatG(a.slopeDegPerUnit, 3) + " deg per unit). " +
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
      md += "Run it: `" + AnswerJson(o, a, curve.secondary)["command"].get<std::string>() + "`" +
            (curve.secondary ? std::string() : " (or `repose run calibrated.toml`, the same scene)") + "\n\n";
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
      md += MarkdownTable({p.key, "fidelity", "phase", "runs", "mean [deg]", "sd [deg]", "broke"}, rows, "rllrrrr") + "\n";
      md += "Phases: known (runs of the same scenes made before, taken by --reuse), grid, locate (cheap runs at the cheap fit's root), "
            "round (runs at the scene's own settings about the root, at new seeds), answer (the answer's own runs).\n\n";
    }
  }
  const Cost cost = CostOf(keys, state, o, curves);
  md += "## Cost\n\n" + std::to_string(cost.runs) + " runs (" + std::to_string(cost.cheapRuns) + " cheap, " +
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
  md += "\n\nMachine: " + machine + ", build `" + dem::BuildConfigString() + "`. Every run: `cases/<name>/`.\n";
  return md;
}

}  // namespace

CalibrationFiles::CalibrationFiles(const CalibrateOptions& options, std::optional<CheapFidelity> cheap, std::string calibratedToml)
    : mOptions(options), mCheap(std::move(cheap)), mCalibratedToml(std::move(calibratedToml)), mMachine(MachineDescription()) {}

std::string CalibrationFiles::Describe(const CaseResult& result) const {
  return result.failed ? "broke (" + result.failure + ")" : Format("alpha %.3f deg", result.alphaDeg);
}

void CalibrationFiles::Write(const BatchState& state) {
  const fs::path dir(mOptions.outDir);
  WriteFileAtomically(dir / "calibration.json", JsonText(mOptions, mCheap, mKeys, mCurves, state, mMachine));
  WriteFileAtomically(dir / "curve.svg", CurveSvg(mOptions, mCurves));
  if (mOptions.params.size() == 2) WriteFileAtomically(dir / "iso.svg", IsoSvg(mOptions, mCurves));
  WriteFileAtomically(dir / "report.md", ReportText(mOptions, mCheap, mKeys, mCurves, state, mMachine));
  if (!mCalibratedToml.empty()) WriteFileAtomically(dir / "calibrated.toml", mCalibratedToml);
}

}  // namespace repose
