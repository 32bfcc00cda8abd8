// A scene of its own grain has one case group, so what its sweep can say is the group's mean angle
// and how well the seeds pin it down (the standard error), beside each run's own value.

#include "sweep/sweep_grain.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <nlohmann/json.hpp>

#include "common/text_format.h"
#include "report/markdown_table.h"
#include "report/svg_canvas.h"
#include "sweep/sweep_compare.h"
#include "sweep/sweep_report_parts.h"

namespace repose {

namespace {

using nlohmann::json;

constexpr const char* cCentreColour = "#1f5fa8";
constexpr const char* cTopColour = "#2a8a4a";

std::vector<double> Values(const std::vector<Table3Row>& rows, EAngleReading reading) {
  std::vector<double> values;
  for (const Table3Row& row : rows) {
    if (const std::optional<double> angle = AngleOf(row, reading)) values.push_back(*angle);
  }
  return values;
}

json StatsJson(const SampleStats& s) {
  const auto value = [&](double v) { return s.n > 0 ? json(v) : json(nullptr); };
  const auto scatter = [&](double v) { return s.n > 1 ? json(v) : json(nullptr); };
  return {{"n", s.n},         {"mean_deg", value(s.mean)}, {"sd_deg", scatter(s.sd)}, {"se_deg", scatter(s.Se())},
          {"min_deg", value(s.min)}, {"max_deg", value(s.max)}};
}

}  // namespace

SampleStats SeedStats(const std::vector<Table3Row>& rows, EAngleReading reading) {
  return Summarise(Values(rows, reading));
}

std::string GrainFitJsonText(const std::vector<Table3Row>& rows) {
  json out = StatsJson(SeedStats(rows, EAngleReading::Centre));
  out["model"] = "one case group: the scene gives its own grain ([repose.grain]), which has no d axis, so there is no "
                 "quadratic in d/d_max; the mean of alpha_deg over the seeds, se = sd / sqrt(n)";
  out["case"] = "grain";
  out["top_of_grain"] = StatsJson(SeedStats(rows, EAngleReading::TopOfGrain));
  out["top_of_grain"]["reading"] = "alpha_top_deg: the pile's height to the top of the highest grain (y_max + its radius)";
  return out.dump(2) + "\n";
}

std::string GrainReportMarkdownText(const ReportInput& input) {
  std::string md = "# Angle of repose of the scene's own grain: the seeds of one case group\n\n";
  Preamble(md, input, "the scene gives its own grain ([repose.grain]), which has no d axis, so the seeds are one case "
                      "group and there is no quadratic fit in d/d_max");
  md += "## The angle over the seeds\n\n";
  std::vector<std::vector<std::string>> rows;
  const auto row = [&](const char* name, const std::vector<double>& values) {
    const SampleStats s = Summarise(values);
    const auto cell = [&](double v, bool needsTwo) { return s.n > (needsTwo ? 1 : 0) ? Format("%.3f", v) : "–"; };
    rows.push_back({name, std::to_string(s.n), cell(s.mean, false), cell(s.sd, true), cell(s.Se(), true),
                    cell(s.max - s.min, false)});
  };
  row("centres (the paper's rule)", Values(input.ours, EAngleReading::Centre));
  row("top of grain", Values(input.ours, EAngleReading::TopOfGrain));
  std::vector<double> fitted;
  for (const Table3Row& r : input.ours) {
    if (r.alphaFitDeg) fitted.push_back(*r.alphaFitDeg);
  }
  row("surface fit", fitted);
  md += MarkdownTable({"reading", "runs", "mean [deg]", "sd [deg]", "se [deg]", "spread [deg]"}, rows, "lrrrrr");
  md += "\nsd is one run's standard deviation over the seeds, se = sd / sqrt(runs) that of their mean, spread max − min.\n";
  if (!input.baseline.empty()) {
    md += "\n## Against another sweep\n\n";
    BaselineSection(md, input);
  }
  md += "\n## Every measurement, mean and seed scatter\n\n";
  MeasurementsSection(md, input);
  md += "\n## Our runs\n\n";
  RunsSection(md, input);
  md += "\nFiles: table3.csv (these runs; d_mm and d_over_dmax empty: the grain has no d), fit.json (the mean over the "
        "seeds by both readings), plot.svg (each run and the mean), cases/ (one directory per run: result.json, "
        "scene.toml, log.txt).\n";
  return md;
}

std::string GrainPlotSvgText(const std::vector<Table3Row>& rows, const std::string& note) {
  SvgCanvas canvas(820.0, 580.0, 80.0, 30.0, 62.0, 70.0);
  double lo = 0.0, hi = 10.0, seedMax = 1.0;  // 10 deg keeps an empty plot sensible
  for (const Table3Row& row : rows) {
    for (const std::optional<double>& angle : {std::optional<double>(row.alphaMeanDeg), row.alphaTopDeg}) {
      if (angle && std::isfinite(*angle)) lo = std::min(lo, *angle), hi = std::max(hi, *angle);
    }
    seedMax = std::max(seedMax, static_cast<double>(row.repetition));
  }
  const double step = NiceStep(hi - lo, 6.0);
  canvas.SetAxes(SvgCanvas::Axis{-0.5, seedMax + 0.5, false, "seed", std::max(1.0, NiceStep(seedMax, 8.0)), "%g"},
                 SvgCanvas::Axis{std::floor(lo / step) * step, std::ceil(hi * 1.25 / step) * step, false,
                                 "angle of repose [deg]", step, "%g"});
  canvas.DrawFrame("Angle of repose of the scene's own grain, seed by seed", note);
  double ly = canvas.Y(std::ceil(hi * 1.25 / step) * step) + 14;
  const double lx = canvas.X(-0.5) + 14;
  for (const auto& [reading, colour, name] : {std::tuple{EAngleReading::Centre, cCentreColour, "centres (the paper's rule)"},
                                              std::tuple{EAngleReading::TopOfGrain, cTopColour, "top of grain"}}) {
    const SampleStats s = SeedStats(rows, reading);
    if (s.n == 0) continue;
    const std::string stroke = "stroke=\"" + std::string(colour) + "\"";
    canvas.Rect(canvas.X(-0.5), canvas.Y(s.mean + s.Se()), canvas.X(seedMax + 0.5) - canvas.X(-0.5),
                canvas.Y(s.mean - s.Se()) - canvas.Y(s.mean + s.Se()), "fill=\"" + std::string(colour) + "\" fill-opacity=\"0.15\"");
    canvas.Line(canvas.X(-0.5), canvas.Y(s.mean), canvas.X(seedMax + 0.5), canvas.Y(s.mean), stroke + " stroke-width=\"2\"");
    for (const Table3Row& row : rows) {
      if (const std::optional<double> angle = AngleOf(row, reading)) {
        canvas.Circle(canvas.X(static_cast<double>(row.repetition)), canvas.Y(*angle), 4.0,
                      reading == EAngleReading::Centre ? "fill=\"" + std::string(colour) + "\"" : "fill=\"none\" " + stroke);
      }
    }
    canvas.Text(lx, ly, std::string(name) + ": mean " + Format("%.3f", s.mean) + " deg" +
                            (s.n > 1 ? " ± " + Format("%.3f", s.Se()) + " (se, band)" : "") + " over " + std::to_string(s.n) +
                            (s.n == 1 ? " run" : " runs"),
                "start", " fill=\"" + std::string(colour) + "\"");
    ly += 21;
  }
  return canvas.Finish();
}

}  // namespace repose
