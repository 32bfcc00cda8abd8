// The report's parts that a sweep of either grain has: its preamble and its tables of runs. A
// scene of its own grain has one case group, so its tables leave out the d columns.

#include "sweep/sweep_report_parts.h"

#include <cmath>
#include <map>
#include <tuple>

#include "common/text_format.h"
#include "report/markdown_table.h"
#include "stats/sample_stats.h"

namespace repose {

namespace {

/// Removes the first `count` columns of a table: the d columns, for a scene of its own grain.
void DropLeadingColumns(std::vector<std::string>& ioHeader, std::vector<std::vector<std::string>>& ioRows, std::size_t count) {
  ioHeader.erase(ioHeader.begin(), ioHeader.begin() + static_cast<std::ptrdiff_t>(count));
  for (std::vector<std::string>& row : ioRows) row.erase(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(count));
}

}  // namespace

std::string OrDash(const std::optional<double>& value, const char* format) {
  return value ? Format(format, *value) : "–";
}

std::int64_t DKey(double dMm) { return std::llround(dMm * 1000.0); }

void Preamble(std::string& md, const ReportInput& input, const std::string& angleNote) {
  double caseSeconds = 0.0;
  for (const Table3Row& row : input.ours) caseSeconds += row.wallSeconds.value_or(0.0);
  md += "Runs finished: " + std::to_string(input.ours.size()) + " of " + std::to_string(input.casesPlanned);
  md += input.ours.size() == static_cast<std::size_t>(input.casesPlanned) ? ".\n\n"
                                                                            : " (a partial sweep: rerun the same "
                                                                              "command to finish it).\n\n";
  md += "- Settings: " + input.settings + "\n";
  md += "- Machine: " + input.machine + "\n";
  md += "- Build: " + input.build + "\n";
  md += "- Wall time: " + FormatDuration(caseSeconds) + " of stepping summed over the finished runs; " +
        FormatDuration(input.sweepSeconds) + " elapsed in this invocation of the sweep\n";
  md += "- Angle: alpha = mean of alpha_x and alpha_z (paper eqs. 4 and 5) over the pile; " + angleNote + "\n\n";
  if (!input.unfinished.empty()) {
    md += "Not finished:\n\n";
    for (const std::string& line : input.unfinished) md += "- " + line + "\n";
    md += "\n";
  }
}

std::string MeanSd(const std::vector<double>& v, const char* format) {
  if (v.empty()) return "–";
  const SampleStats s = Summarise(v);
  const std::string m = Format(format, s.mean);
  return s.n < 2 ? m : m + " ± " + Format(format, s.sd);
}

void MeasurementsSection(std::string& md, const ReportInput& input) {
  struct PerD {
    double dMm = 0.0;
    std::vector<double> alpha, density, height, top, footprint, strays;
  };
  std::map<std::int64_t, PerD> byD;
  for (const Table3Row& row : input.ours) {
    PerD& e = byD[DKey(row.dMm)];
    e.dMm = row.dMm;
    e.alpha.push_back(row.alphaMeanDeg);
    for (const auto& [value, into, scale] : {std::tuple{&row.bulkDensity, &e.density, 1.0}, std::tuple{&row.fillHeight, &e.height, 1000.0},
                                             std::tuple{&row.pileTopHeight, &e.top, 1000.0},
                                             std::tuple{&row.footprintDiameter, &e.footprint, 1000.0},
                                             std::tuple{&row.strayShare, &e.strays, 100.0}}) {
      if (*value) into->push_back(scale * **value);
    }
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& [key, e] : byD) {
    rows.push_back({Format("%g", e.dMm), std::to_string(e.alpha.size()), MeanSd(e.alpha, "%.2f"), MeanSd(e.density, "%.1f"),
                    MeanSd(e.height, "%.1f"), MeanSd(e.top, "%.1f"), MeanSd(e.footprint, "%.1f"), MeanSd(e.strays, "%.2f")});
  }
  std::vector<std::string> header{"d [mm]", "runs", "alpha [deg]", "bulk density [kg/m³]", "fill height [mm]", "pile top [mm]",
                                  "footprint diameter [mm]", "strays [%]"};
  if (input.ownGrain) DropLeadingColumns(header, rows, 1);
  md += MarkdownTable(header, rows, std::string(header.size(), 'r'));
  md += input.ownGrain ? "\nMean ± one run's standard deviation over the seeds (docs/repose-test.md defines each reading).\n"
                       : "\nMean ± one run's standard deviation over the seeds of each d (docs/repose-test.md defines each reading).\n";
}

void RunsSection(std::string& md, const ReportInput& input) {
  std::vector<std::vector<std::string>> rows;
  for (const Table3Row& row : input.ours) {
    rows.push_back({Format("%g", row.dMm), Format("%.3f", row.dOverDmax), std::to_string(row.repetition),
                    Format("%.3f", row.alphaXDeg), Format("%.3f", row.alphaZDeg), Format("%.3f", row.alphaMeanDeg),
                    OrDash(row.alphaFitDeg, "%.3f"),
                    row.excludedGrains ? std::to_string(*row.excludedGrains) : std::string("–"),
                    OrDash(row.wallSeconds, "%.1f")});
  }
  std::vector<std::string> header{"d [mm]", "d/d_max", "seed", "alpha_x [deg]", "alpha_z [deg]", "mean [deg]",
                                  "surface fit [deg]", "excluded grains", "wall [s]"};
  if (input.ownGrain) DropLeadingColumns(header, rows, 2);
  md += MarkdownTable(header, rows, std::string(header.size(), 'r'));
}

}  // namespace repose
