#pragma once
/// pareto.svg of the fidelity map: the largest 95% bound over d against run time (CPU s of
/// one-thread runs, log axis), a marker per variant, the front drawn and named.

#include <cstddef>
#include <string>
#include <vector>

#include "fidelity/fidelity_plan.h"
#include "fidelity/fidelity_stats.h"

namespace repose {

/// The SVG text; `front`: indices into `stats` (ParetoFront); `note`: one line under the title.
std::string ParetoSvg(const std::vector<FidelityVariant>& variants, const std::vector<VariantStats>& stats,
                      const std::vector<std::size_t>& front, double tolerance, const std::string& note);

}  // namespace repose
