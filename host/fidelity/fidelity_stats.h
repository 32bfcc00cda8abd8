#pragma once
/// The fidelity map's numbers: each variant's seed-mean angle at each d against the reference's,
/// its cost (wall and CPU seconds, sphere-steps per run), the Pareto front of error against cost,
/// and the pick: the cheapest variant within the tolerance at every d.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "batch/batch_case.h"
#include "fidelity/fidelity_plan.h"

namespace repose {

/// Which variant, d and seed a case of the map is.
struct FidelityCaseKey {
  std::size_t variant = 0;  ///< index into the variants
  double dMm = 0.0;
  std::uint64_t seed = 0;
};

/// One finished run of the map.
struct FidelityRun {
  std::size_t variant = 0;  ///< index into the variants
  double dMm = 0.0;
  std::uint64_t seed = 0;
  CaseResult result;
};

/// A variant's angle at one d.
struct FidelityPoint {
  double dMm = 0.0;
  std::int64_t runs = 0;      ///< finished runs whose physics held
  std::int64_t failed = 0;    ///< runs that ended "failed"
  double meanDeg = 0.0;       ///< seed mean of alpha_deg (unit: deg)
  double sdDeg = 0.0;         ///< sample standard deviation over the seeds (0 for one run) (unit: deg)
  double errorDeg = 0.0;      ///< meanDeg - the reference's (unit: deg)
  double seErrorDeg = 0.0;    ///< standard error of that difference, sqrt(se_v^2 + se_ref^2) (unit: deg)
  double worstSingleDeg = 0.0;  ///< largest |alpha - reference mean| of one run (unit: deg)
  bool withinScatter = false;   ///< |error| <= 2 seErrorDeg: not told apart from the reference by these seeds
};

struct VariantStats {
  std::size_t variant = 0;
  int seedsUsed = 0;                  ///< seeds per d it is judged on: all of them, or 1 (oneSeedForm)
  bool oneSeedForm = false;           ///< derived "x1": one run per d, judged by its worst seed
  std::vector<FidelityPoint> points;  ///< one per d of the map, in order
  bool complete = false;              ///< every (d, seed) finished and the reference too
  bool broke = false;                 ///< some run failed
  double maxAbsErrorDeg = 0.0;        ///< over d (seed means; worst single run for oneSeedForm) (unit: deg)
  double wallPerEval = 0.0;           ///< wall seconds of the runs one angle at every d costs (unit: s)
  double cpuPerEval = 0.0;            ///< (unit: s)
  double sphereStepsPerEval = 0.0;
  double speedupWall = 0.0;           ///< the reference's wallPerEval / this one's
  double speedupRun = 0.0;            ///< the reference's RunSeconds() / this one's
  double speedupSphereSteps = 0.0;
  /// The cost the front and the pick go by: CPU seconds of the one-thread runs (wall seconds when
  /// none are known). On an idle core that is their wall time; on a shared machine wall time also
  /// counts the waits, which depend on what else ran beside each run, CPU time much less.
  double RunSeconds() const { return cpuPerEval > 0.0 ? cpuPerEval : wallPerEval; }
  std::string Name(const std::vector<FidelityVariant>& variants) const;
};

/// Stats of every variant with runs (their 3-seed form), then the one-seed form of each complete
/// one ("x1": one run per d instead of all seeds; judged on its worst single run). The reference is
/// variants[0].
std::vector<VariantStats> SummariseFidelity(const std::vector<FidelityVariant>& variants,
                                            const std::vector<FidelityRun>& runs, const std::vector<double>& dMm,
                                            const std::vector<std::uint64_t>& seeds);

/// Indices into `stats` of the complete, unbroken ones that no other beats in both cost (RunSeconds
/// per evaluation) and error, cheapest first.
std::vector<std::size_t> ParetoFront(const std::vector<VariantStats>& stats);

/// Index of the cheapest complete, unbroken stat whose |error| <= toleranceDeg at every d, if any.
std::optional<std::size_t> CheapestWithin(const std::vector<VariantStats>& stats, double toleranceDeg);

}  // namespace repose
