#include "sweep/sweep_outputs.h"

#include <nlohmann/json.hpp>

#include "common/files.h"
#include "dem/world.h"
#include "sweep/sweep_grain.h"
#include "sweep/sweep_paper.h"
#include "sweep/sweep_plot.h"
#include "sweep/sweep_report.h"

namespace repose {

namespace {

using nlohmann::json;

json OrNull(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

json FitJson(const QuadraticFit& fit) {
  json out;
  out["a2"] = OrNull(fit.a2);
  out["a1"] = OrNull(fit.a1);
  out["a0"] = OrNull(fit.a0);
  out["r2"] = OrNull(fit.r2);
  out["n"] = fit.n;
  out["distinct_x"] = fit.distinctX;
  out["reason"] = fit.reason.empty() ? json(nullptr) : json(fit.reason);
  return out;
}

/// The paper's printed quadratic as a fit, to draw.
QuadraticFit PrintedFit() {
  QuadraticFit fit;
  fit.a2 = PaperPrintedFit::a2;
  fit.a1 = PaperPrintedFit::a1;
  fit.a0 = PaperPrintedFit::a0;
  fit.r2 = PaperPrintedFit::r2;
  fit.n = 27;
  fit.distinctX = 9;
  return fit;
}

/// The plot's subtitle: the settings, cut to what fits on one line of the canvas.
std::string Note(const std::string& settings) {
  constexpr std::size_t cMaxChars = 120;
  return settings.size() <= cMaxChars ? settings : settings.substr(0, cMaxChars - 3) + "...";
}

/// What both kinds of report take from the sweep: its runs, the baseline, how it was run, on what.
ReportInput ReportInputOf(const SweepOutputsInput& input, const std::vector<Table3Row>& rows) {
  ReportInput report;
  report.ours = rows;
  report.baseline = input.baseline;
  report.baselineName = input.baselineName;
  report.settings = input.settings;
  report.casesPlanned = input.casesPlanned;
  report.unfinished = input.unfinished;
  report.sweepSeconds = input.sweepSeconds;
  report.machine = input.machine;
  report.build = dem::BuildConfigString();
  report.ownGrain = input.ownGrain;
  return report;
}

/// The four files of a scene of its own grain (sweep_grain.h), from its sorted rows.
void WriteGrainSweepOutputs(const std::filesystem::path& dir, const SweepOutputsInput& input, const std::vector<Table3Row>& rows);

}  // namespace

QuadraticFit FitRows(const std::vector<Table3Row>& rows, EAngleReading reading) {
  std::vector<double> x, y;
  for (const Table3Row& row : rows) {
    const std::optional<double> angle = AngleOf(row, reading);
    if (!angle) continue;
    x.push_back(row.dOverDmax);
    y.push_back(*angle);
  }
  return FitQuadratic(x, y);
}

std::string FitJsonText(const QuadraticFit& ours, const QuadraticFit& oursTop, const QuadraticFit& paper) {
  json out = FitJson(ours);
  out["model"] = "alpha_deg = a2 x^2 + a1 x + a0, x = d / d_max, d_max = 2 x sphere_radius; least squares over all runs";
  out["top_of_grain"] = FitJson(oursTop);
  out["top_of_grain"]["reading"] = "alpha_top_deg: the pile's height to the top of the highest grain (y_max + its radius)";
  out["paper"] = FitJson(paper);
  out["paper_printed"] = {{"a2", PaperPrintedFit::a2}, {"a1", PaperPrintedFit::a1}, {"a0", PaperPrintedFit::a0},
                          {"r2", PaperPrintedFit::r2}, {"n", 27}};
  return out.dump(2) + "\n";
}

void WriteSweepOutputs(const std::filesystem::path& dir, const SweepOutputsInput& input) {
  std::vector<Table3Row> rows = input.rows;
  SortTable3Rows(rows);
  if (input.ownGrain) return WriteGrainSweepOutputs(dir, input, rows);
  const QuadraticFit ours = FitRows(rows);
  const QuadraticFit oursTop = FitRows(rows, EAngleReading::TopOfGrain);
  const QuadraticFit paper = FitRows(PaperTable3Rows());

  WriteFileAtomically(dir / "table3.csv", Table3CsvText(rows));
  WriteFileAtomically(dir / "fit.json", FitJsonText(ours, oursTop, paper));

  PlotInput plot;
  plot.ours = rows;
  plot.ourFit = ours;
  plot.ourTopFit = oursTop;
  plot.paper = PaperTable3Rows();
  plot.paperFit = PrintedFit();
  plot.note = Note(input.settings);
  WriteFileAtomically(dir / "plot.svg", PlotSvgText(plot));

  ReportInput report = ReportInputOf(input, rows);
  report.ourFit = ours;
  report.ourTopFit = oursTop;
  report.paper = PaperTable3Rows();
  report.paperFit = paper;
  WriteFileAtomically(dir / "report.md", ReportMarkdownText(report));
}

namespace {

void WriteGrainSweepOutputs(const std::filesystem::path& dir, const SweepOutputsInput& input, const std::vector<Table3Row>& rows) {
  WriteFileAtomically(dir / "table3.csv", Table3CsvText(rows, /*dAxis=*/false));
  WriteFileAtomically(dir / "fit.json", GrainFitJsonText(rows));
  WriteFileAtomically(dir / "plot.svg", GrainPlotSvgText(rows, Note(input.settings)));
  WriteFileAtomically(dir / "report.md", GrainReportMarkdownText(ReportInputOf(input, rows)));
}

}  // namespace

}  // namespace repose
