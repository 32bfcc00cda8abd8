#pragma once
/// The fidelity map judges every reading of the test, not only the angle: a cheap setting may keep
/// the angle and lose the bulk density. Each reading goes by the angle's rule (fidelity_stats.h:
/// the 95% prediction bound of a fresh run's deviation from the reference, at every d) with a
/// tolerance of its own, in its own unit.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fidelity/fidelity_stats.h"

namespace repose {

/// A reading and how far a cheap setting may move it. The defaults are about 1% of the paper
/// scene's values (2% for the pile's top, whose reading is one grain's size in 80 mm; half a point
/// of strays): near two of one run's standard deviations for the bulk density at full scale
/// (docs/results/measurements/), so a setting within them reads as the lab's own repeat would.
struct MeasureTolerance {
  std::string name;  ///< its result.json key
  double tolerance = 0.0;
  std::string unit;
};

const std::vector<MeasureTolerance>& FidelityMeasures();

struct MeasureJudgement {
  MeasureTolerance measure;
  std::vector<VariantStats> stats;  ///< as SummariseFidelity gives them for this reading
  std::optional<std::size_t> pick;  ///< the cheapest within its tolerance at every d
};

std::vector<MeasureJudgement> JudgeMeasures(const std::vector<FidelityVariant>& variants, const std::vector<FidelityRun>& runs,
                                            const std::vector<double>& dMm, const std::vector<std::uint64_t>& seeds);

/// fidelity.json's "measurements": per reading, its tolerance and every variant's largest bias and
/// bound (null where its runs lack the reading).
nlohmann::json MeasuresJson(const std::vector<FidelityVariant>& variants, const std::vector<MeasureJudgement>& judged);

/// report.md's section: a variant a row, the angle's bound and each reading's, marked within or
/// not, and the cheapest setting within every tolerance.
std::string MeasuresReport(const std::vector<FidelityVariant>& variants, const std::vector<VariantStats>& angle,
                           double angleTolerance, const std::vector<MeasureJudgement>& judged);

}  // namespace repose
