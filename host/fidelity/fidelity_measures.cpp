#include "fidelity/fidelity_measures.h"

#include <cmath>

#include "common/text_format.h"
#include "report/markdown_table.h"

namespace repose {

namespace {

/// The entry of `stats` for the same variant and form as `s`, if any.
const VariantStats* Same(const std::vector<VariantStats>& stats, const VariantStats& s) {
  for (const VariantStats& t : stats)
    if (t.variant == s.variant && t.oneSeedForm == s.oneSeedForm) return &t;
  return nullptr;
}

bool Judged(const VariantStats* s) { return s && s->complete && !s->broke; }

}  // namespace

const std::vector<MeasureTolerance>& FidelityMeasures() {
  static const std::vector<MeasureTolerance> measures{{"bulk_density_kg_m3", 7.0, "kg/m^3"},
                                                      {"pile_top_height_m", 0.002, "m"},
                                                      {"pile_footprint_diameter_m", 0.01, "m"},
                                                      {"stray_share", 0.005, "1"}};
  return measures;
}

std::vector<MeasureJudgement> JudgeMeasures(const std::vector<FidelityVariant>& variants, const std::vector<FidelityRun>& runs,
                                            const std::vector<double>& dMm, const std::vector<std::uint64_t>& seeds) {
  std::vector<MeasureJudgement> out;
  for (const MeasureTolerance& m : FidelityMeasures()) {
    MeasureJudgement j{m, SummariseFidelity(variants, runs, dMm, seeds, m.name), std::nullopt};
    j.pick = CheapestWithin(j.stats, m.tolerance);
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json MeasuresJson(const std::vector<FidelityVariant>& variants, const std::vector<MeasureJudgement>& judged) {
  nlohmann::json all = nlohmann::json::object();
  for (const MeasureJudgement& j : judged) {
    nlohmann::json rows = nlohmann::json::array();
    for (const VariantStats& s : j.stats) {
      const bool ok = Judged(&s);
      rows.push_back({{"variant", s.Name(variants)},
                      {"max_abs_error", ok ? nlohmann::json(s.maxAbsErrorDeg) : nlohmann::json(nullptr)},
                      {"max_bound95", ok && std::isfinite(s.maxBoundDeg) ? nlohmann::json(s.maxBoundDeg) : nlohmann::json(nullptr)},
                      {"pooled_sd", ok ? nlohmann::json(s.pooledSdDeg) : nlohmann::json(nullptr)},
                      {"within", ok && s.maxBoundDeg <= j.measure.tolerance}});
    }
    all[j.measure.name] = {{"tolerance", j.measure.tolerance}, {"unit", j.measure.unit}, {"variants", rows},
                           {"pick", j.pick ? nlohmann::json(j.stats[*j.pick].Name(variants)) : nlohmann::json(nullptr)}};
  }
  return all;
}

std::string MeasuresReport(const std::vector<FidelityVariant>& variants, const std::vector<VariantStats>& angle,
                           double angleTolerance, const std::vector<MeasureJudgement>& judged) {
  std::vector<std::string> header{"variant", "alpha bound [deg] (" + FormatG(angleTolerance, 3) + ")"};
  for (const MeasureJudgement& j : judged) header.push_back(j.measure.name + " (" + FormatG(j.measure.tolerance, 3) + " " + j.measure.unit + ")");
  std::vector<std::vector<std::string>> rows;
  std::optional<std::size_t> cheapest;
  bool anyMeasured = false;
  for (std::size_t a = 0; a < angle.size(); ++a) {
    const VariantStats& s = angle[a];
    const auto cell = [](const VariantStats* t, double tolerance) {
      if (!t || !t->complete) return std::string("not measured");
      if (t->broke) return std::string("broke");
      return FormatG(t->maxBoundDeg, 3) + (t->maxBoundDeg <= tolerance ? " within" : " over");
    };
    std::vector<std::string> row{s.Name(variants), cell(&s, angleTolerance)};
    bool allWithin = Judged(&s) && s.maxBoundDeg <= angleTolerance && !s.scalesD;
    for (const MeasureJudgement& j : judged) {
      const VariantStats* t = Same(j.stats, s);
      row.push_back(cell(t, j.measure.tolerance));
      anyMeasured = anyMeasured || Judged(t);
      allWithin = allWithin && Judged(t) && t->maxBoundDeg <= j.measure.tolerance;
    }
    if (allWithin && (!cheapest || s.RunSeconds() < angle[*cheapest].RunSeconds())) cheapest = a;
    rows.push_back(row);
  }
  std::string md = "\n## Every reading, not only the angle\n\n";
  md += "Each reading of the test goes by the angle's rule (the 95% prediction bound of a fresh run's deviation from the "
        "reference at every d, in the reading's unit) with the tolerance in its column's header; \"not measured\": some run "
        "of the variant was made before the program read it (run the variant again to judge it).\n\n";
  md += MarkdownTable(header, rows, "l" + std::string(header.size() - 1, 'r'));
  md += "\n" + std::string(cheapest ? "The cheapest setting within every tolerance at every d: **" + angle[*cheapest].Name(variants) + "**."
                                    : anyMeasured ? "No setting is within every tolerance at every d."
                                                  : "No variant's runs carry the other readings yet.") +
        "\n";
  return md;
}

}  // namespace repose
