// The paper's three fills and our seeds are independent samples of one d, so a difference of
// means is judged with both samples' scatter; the reading's own effect (top - centre) is paired,
// since both readings come from the same runs, and its scatter is that of the per-run differences.

#include "sweep/sweep_compare.h"

#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include "common/text_format.h"
#include "report/markdown_table.h"
#include "stats/sample_stats.h"

namespace repose {

namespace {

/// Each d's values of `value` over `rows` (rows without it are left out).
std::map<std::int64_t, std::vector<double>> ByD(const std::vector<Table3Row>& rows,
                                                const std::function<std::optional<double>(const Table3Row&)>& value) {
  std::map<std::int64_t, std::vector<double>> byD;
  for (const Table3Row& row : rows) {
    if (const std::optional<double> v = value(row)) byD[DKey(row.dMm)].push_back(*v);
  }
  return byD;
}

std::function<std::optional<double>(const Table3Row&)> Reading(EAngleReading reading) {
  return [reading](const Table3Row& row) { return AngleOf(row, reading); };
}

SampleStats At(const std::map<std::int64_t, std::vector<double>>& byD, std::int64_t key) {
  const auto found = byD.find(key);
  return found == byD.end() ? SampleStats{} : Summarise(found->second);
}

std::string MeanSe(const SampleStats& s) {
  if (s.n == 0) return "–";
  return s.n < 2 ? Format("%.3f", s.mean) : Format("%.3f", s.mean) + " ± " + Format("%.3f", s.Se());
}

/// MeanSe, with its count when it has fewer runs than the row (runs without that reading).
std::string MeanSeOf(const SampleStats& s, std::int64_t rowRuns) {
  return s.n > 0 && s.n != rowRuns ? MeanSe(s) + " (" + std::to_string(s.n) + (s.n == 1 ? " run)" : " runs)") : MeanSe(s);
}

/// "+0.550 ± 0.410 (se 0.095)": the difference, its 95% half-width and its standard error; without
/// scatter on either side, the number alone.
std::string DiffCell(const SampleStats& a, const SampleStats& b) {
  if (a.n == 0 || b.n == 0) return "–";
  const MeanDifference d = Difference(a, b);
  if (!d.HasInterval()) return Format("%+.3f", d.value);
  return Format("%+.3f", d.value) + " ± " + Format("%.3f", d.HalfWidth95()) + " (se " + Format("%.3f", d.se) + ")";
}

/// Whether `ours`' mean lies inside the range of the paper's repetitions.
bool InsideRange(const SampleStats& ours, const SampleStats& paper) {
  return ours.n > 0 && paper.n > 0 && ours.mean >= paper.min && ours.mean <= paper.max;
}

std::string YesNo(bool inside, const SampleStats& ours) { return ours.n == 0 ? "–" : inside ? "yes" : "no"; }

}  // namespace

void TwoReadingsSection(std::string& md, const ReportInput& input) {
  const auto centre = ByD(input.ours, Reading(EAngleReading::Centre));
  const auto top = ByD(input.ours, Reading(EAngleReading::TopOfGrain));
  const auto paper = ByD(input.paper, Reading(EAngleReading::Centre));
  const auto paired = ByD(input.ours, [](const Table3Row& row) -> std::optional<double> {
    if (!row.alphaTopDeg) return std::nullopt;
    return *row.alphaTopDeg - row.alphaMeanDeg;
  });
  std::map<std::int64_t, double> dOf;
  for (const Table3Row& row : input.ours) dOf[DKey(row.dMm)] = row.dMm;

  std::vector<std::vector<std::string>> rows;
  std::int64_t withPaper = 0, centreInside = 0, topInside = 0;
  for (const auto& [key, dMm] : dOf) {
    const SampleStats c = At(centre, key), t = At(top, key), p = At(paper, key);
    const bool ci = InsideRange(c, p), ti = InsideRange(t, p);
    if (p.n > 0) ++withPaper;
    centreInside += ci ? 1 : 0;
    topInside += ti ? 1 : 0;
    rows.push_back({Format("%g", dMm), std::to_string(c.n), MeanSe(c), MeanSeOf(t, c.n),
                    p.n ? Format("%.3f", p.mean) + " (" + Format("%.3f", p.min) + "–" + Format("%.3f", p.max) + ")" : "–", DiffCell(c, p), DiffCell(t, p),
                    YesNo(ci, c) + " / " + YesNo(ti, t), MeanSeOf(At(paired, key), c.n)});
  }
  md += MarkdownTable({"d [mm]", "runs", "paper's rule [deg]", "top of grain [deg]", "paper mean (range of its fills)",
                       "rule − paper", "top − paper", "inside the paper's range (rule / top)", "top − rule, same runs"},
                      rows, "rrrrrrrlr");
  md += "\nMeans ± their standard error over the seeds; a difference ± the half-width of its 95% interval "
        "(Student's t, Welch-Satterthwaite degrees of freedom from our runs and the paper's three fills), "
        "then its standard error. "
        "The paper's rule takes the pile's height from the sphere centres (docs/repose-test.md), the top of "
        "grain to the top of the highest grain (result.json alpha_top_deg), both from the same runs.\n\n";
  md += "Inside the range of the paper's fills: " + std::to_string(centreInside) + " of " + std::to_string(withPaper) +
        " d by the paper's rule, " + std::to_string(topInside) + " of " + std::to_string(withPaper) +
        " by the top of grain.\n";
}

void BaselineSection(std::string& md, const ReportInput& input) {
  if (input.baseline.empty()) return;
  const auto centre = ByD(input.ours, Reading(EAngleReading::Centre));
  const auto top = ByD(input.ours, Reading(EAngleReading::TopOfGrain));
  const auto baseCentre = ByD(input.baseline, Reading(EAngleReading::Centre));
  const auto baseTop = ByD(input.baseline, Reading(EAngleReading::TopOfGrain));
  std::map<std::int64_t, double> dOf;
  for (const Table3Row& row : input.ours) dOf[DKey(row.dMm)] = row.dMm;

  std::vector<std::vector<std::string>> rows;
  for (const auto& [key, dMm] : dOf) {
    const SampleStats c = At(centre, key), bc = At(baseCentre, key);
    const SampleStats t = At(top, key), bt = At(baseTop, key);
    rows.push_back({input.ownGrain ? std::string("own grain") : Format("%g", dMm), std::to_string(c.n) + " / " + std::to_string(bc.n),
                    MeanSe(bc), DiffCell(c, bc), MeanSeOf(bt, bc.n), DiffCell(t, bt), DiffCell(t, bc)});
  }
  md += "This sweep against " + input.baselineName + ":\n\n";
  md += MarkdownTable({input.ownGrain ? "case" : "d [mm]", "runs (here / there)", "there, paper's rule [deg]", "rule: here − there", "there, top of grain [deg]",
                       "top: here − there", "here top − there rule"},
                      rows, "rrrrrrr");
  md += "\nA difference ± the half-width of its 95% interval (Welch), then its standard error. \"here top − there rule\" is the "
        "change of setting and of reading together.\n";
}

}  // namespace repose
