// The report compares per d rather than per run: the paper's repetitions and ours use different
// fills, so run 1 of the paper has nothing to do with our seed 1; means and spreads are what can
// be compared.

#include "sweep/sweep_report.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <tuple>

#include "report/markdown_table.h"
#include "sweep/sweep_compare.h"
#include "sweep/sweep_report_parts.h"
#include "stats/sample_stats.h"
#include "sweep/sweep_paper.h"
#include "common/text_format.h"

namespace repose {

namespace {

void PointByPoint(std::string& md, const ReportInput& input) {
  struct PerD {
    double dMm = 0.0, dOverDmax = 0.0;
    std::vector<double> ours, paper;
  };
  std::map<std::int64_t, PerD> byD;
  for (const Table3Row& row : input.ours) {
    PerD& entry = byD[DKey(row.dMm)];
    entry.dMm = row.dMm;
    entry.dOverDmax = row.dOverDmax;
    entry.ours.push_back(row.alphaMeanDeg);
  }
  for (const Table3Row& row : input.paper) {
    PerD& entry = byD[DKey(row.dMm)];
    if (entry.ours.empty()) {
      entry.dMm = row.dMm;
      entry.dOverDmax = row.dOverDmax;
    }
    entry.paper.push_back(row.alphaMeanDeg);
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& [key, entry] : byD) {
    const SampleStats ours = Summarise(entry.ours);
    const SampleStats paper = Summarise(entry.paper);
    rows.push_back({Format("%g", entry.dMm), Format("%.3f", entry.dOverDmax), std::to_string(ours.n),
                    ours.n ? Format("%.3f", ours.mean) : "–", ours.n ? Format("%.3f", ours.max - ours.min) : "–",
                    paper.n ? Format("%.3f", paper.mean) : "–", paper.n ? Format("%.3f", paper.max - paper.min) : "–",
                    ours.n && paper.n ? Format("%+.3f", ours.mean - paper.mean) : "–"});
  }
  md += MarkdownTable({"d [mm]", "d/d_max", "our runs", "our mean [deg]", "our spread [deg]", "paper mean [deg]",
                       "paper spread [deg]", "ours − paper [deg]"},
                      rows, "rrrrrrrr");
  md += "\nSpread is max − min over the repetitions of one d; the paper's is the scatter its own "
        "three fills give, a yardstick for how close two codes can be expected to agree.\n";
}

void Coefficients(std::string& md, const ReportInput& input) {
  std::vector<std::vector<std::string>> rows;
  const auto row = [&](const char* name, const std::optional<double>& ours, const std::optional<double>& oursTop,
                       const std::optional<double>& paper, double printed, const char* format) {
    rows.push_back({name, OrDash(ours, format), OrDash(oursTop, format), OrDash(paper, format), Format(format, printed)});
  };
  row("a2 [deg]", input.ourFit.a2, input.ourTopFit.a2, input.paperFit.a2, PaperPrintedFit::a2, "%.4f");
  row("a1 [deg]", input.ourFit.a1, input.ourTopFit.a1, input.paperFit.a1, PaperPrintedFit::a1, "%.4f");
  row("a0 [deg]", input.ourFit.a0, input.ourTopFit.a0, input.paperFit.a0, PaperPrintedFit::a0, "%.4f");
  row("R²", input.ourFit.r2, input.ourTopFit.r2, input.paperFit.r2, PaperPrintedFit::r2, "%.5f");
  rows.push_back({"runs fitted", std::to_string(input.ourFit.n), std::to_string(input.ourTopFit.n),
                  std::to_string(input.paperFit.n), "27"});
  md += MarkdownTable({"", "this sweep", "this sweep, top of grain", "paper (refitted here)", "paper (printed)"}, rows,
                      "lrrrr");
  if (!input.ourFit.reason.empty()) md += "\nOur fit: " + input.ourFit.reason + ".\n";
  if (input.ourFit.HasCurve()) {
    md += "\nOur fit at x = 0, 0.5, 1: " + Format("%.3f", input.ourFit.At(0.0)) + ", " +
          Format("%.3f", input.ourFit.At(0.5)) + ", " + Format("%.3f", input.ourFit.At(1.0)) +
          " deg; the paper's printed fit: " + Format("%.3f", PaperPrintedFit::a0) + ", " +
          Format("%.3f", PaperPrintedFit::a2 * 0.25 + PaperPrintedFit::a1 * 0.5 + PaperPrintedFit::a0) + ", " +
          Format("%.3f", PaperPrintedFit::a2 + PaperPrintedFit::a1 + PaperPrintedFit::a0) + " deg.\n";
  }
}

}  // namespace

std::string ReportMarkdownText(const ReportInput& input) {
  std::string md = "# Angle of repose against grain shape: the Table 3 sweep\n\n";
  Preamble(md, input, "x = d/d_max with d_max = 2 x sphere radius");
  md += "## Point by point\n\n";
  PointByPoint(md, input);
  md += "\n## Two readings beside the paper\n\n";
  TwoReadingsSection(md, input);
  if (!input.baseline.empty()) {
    md += "\n## Against another sweep\n\n";
    BaselineSection(md, input);
  }
  md += "\n## Quadratic fit, alpha = a2 x² + a1 x + a0\n\n";
  Coefficients(md, input);
  md += "\n## Every measurement, mean and seed scatter\n\n";
  MeasurementsSection(md, input);
  md += "\n## Our runs\n\n";
  RunsSection(md, input);
  md += "\nFiles: table3.csv (these runs), fit.json (both fits), plot.svg (both, drawn), cases/ (one directory "
        "per run: result.json, scene.toml, log.txt).\n";
  return md;
}

}  // namespace repose
