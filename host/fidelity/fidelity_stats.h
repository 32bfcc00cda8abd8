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

/// The 95% level of the pick's prediction bound.
constexpr double cFidelityLevel = 0.95;

/// A variant's angle at one d.
///
/// The rule the pick goes by (fidelity_stats.cpp): a variant used with n seeds per d (all of the
/// map's seeds for its full form, 1 for "x1") passes at d when the 95% prediction bound of a fresh
/// n-seed mean's deviation from the reference's true mean is within the tolerance:
///   |bias| + t_{0.975, dof} x sqrt(se_bias^2 + sigma_v^2 / n) <= tolerance,
///   bias = mean_v - mean_ref,  se_bias^2 = sigma_v^2 / m_v + sigma_ref^2 / m_ref,
/// sigma_v and sigma_ref each pooled over every d of the map (residuals about each d's mean),
/// dof by Welch-Satterthwaite from the pooled estimates' degrees of freedom.
struct FidelityPoint {
  double dMm = 0.0;
  std::int64_t runs = 0;      ///< finished runs whose physics held
  std::int64_t failed = 0;    ///< runs that ended "failed"
  double meanDeg = 0.0;       ///< seed mean of alpha_deg (unit: deg)
  double sdDeg = 0.0;         ///< sample standard deviation over the seeds at this d (0 for one run) (unit: deg)
  double errorDeg = 0.0;      ///< the bias estimate: meanDeg - the reference's (0 for the reference) (unit: deg)
  double seErrorDeg = 0.0;    ///< standard error of the bias, sqrt(sigma_v^2/m_v + sigma_ref^2/m_ref), pooled sds (unit: deg)
  /// The single run farthest from the reference's mean, signed (alpha - mean: negative = lower);
  /// for the reference itself, against the mean of its other seeds (leave one out) (unit: deg)
  double worstSingleDeg = 0.0;
  double predictionSdDeg = 0.0;  ///< sqrt(se_bias^2 + sigma_v^2/n): a fresh n-seed mean's deviation about the bias (unit: deg)
  double dof = 0.0;              ///< Welch-Satterthwaite degrees of freedom of predictionSdDeg (0: no scatter estimate)
  double tFactor = 0.0;          ///< t_{0.975, dof}
  double boundDeg = 0.0;         ///< |errorDeg| + tFactor x predictionSdDeg; infinite without a scatter estimate (unit: deg)
  bool withinScatter = false;    ///< |errorDeg| <= t_{0.975} x seErrorDeg: the bias is not told apart from 0
  bool Broke() const { return failed > 0; }
};

struct VariantStats {
  std::size_t variant = 0;
  int seedsUsed = 0;                  ///< seeds per d it is judged on: all of them, or 1 (oneSeedForm)
  bool oneSeedForm = false;           ///< derived "x1": one run per d, judged by the bound for one seed
  std::vector<FidelityPoint> points;  ///< one per d of the map, in order
  bool complete = false;              ///< every (d, seed) finished and the reference too
  bool broke = false;                 ///< some run failed: no error figure, "broke"
  bool scalesD = false;               ///< its d is scaled per case (coarse graining): no pick (CheapestWithin)
  double pooledSdDeg = 0.0;           ///< seed sd pooled over d (residuals about each d's mean) (unit: deg)
  double pooledDof = 0.0;             ///< its degrees of freedom, sum over d of (runs - 1)
  double maxAbsErrorDeg = 0.0;        ///< largest |bias estimate| over d (unit: deg)
  double maxBoundDeg = 0.0;           ///< largest prediction bound over d: what the pick and the front go by (unit: deg)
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

/// The prediction bound of one d (the rule above): the bias estimate, the variant's pooled sd with
/// its degrees of freedom and its runs at d, the reference's likewise, and n, the seeds the variant
/// is used with. sameAsReference: the variant is the reference itself (its bias is 0 by
/// construction and no estimate of it adds variance). Fills predictionSdDeg, dof, tFactor, boundDeg
/// and withinScatter of ioPoint from ioPoint.errorDeg.
void PredictionBound(double sdV, double dofV, double runsV, double sdRef, double dofRef, double runsRef, double n,
                     bool sameAsReference, FidelityPoint& ioPoint);

/// Stats of every variant with runs (their full form, all seeds), then the one-seed form of each
/// complete one ("x1": one run per d instead of all seeds; judged by the bound for n = 1). The
/// reference is variants[0]. `measure` is the result.json reading judged: the angle by default, or
/// another (fidelity_measures.h), whose figures the "Deg" fields then hold in its own unit; a run
/// without that reading leaves its variant incomplete.
std::vector<VariantStats> SummariseFidelity(const std::vector<FidelityVariant>& variants,
                                            const std::vector<FidelityRun>& runs, const std::vector<double>& dMm,
                                            const std::vector<std::uint64_t>& seeds, const std::string& measure = "alpha_deg");

/// Indices into `stats` of the complete, unbroken ones that no other beats in both cost (RunSeconds
/// per evaluation) and error (maxBoundDeg), cheapest first.
std::vector<std::size_t> ParetoFront(const std::vector<VariantStats>& stats);

/// Index of the cheapest complete, unbroken stat whose prediction bound <= toleranceDeg at every d
/// (maxBoundDeg), if any. A variant that scales d (coarse graining) is no pick: the pick is a list
/// of --set overrides that `repose calibrate` applies at its own d, unscaled.
std::optional<std::size_t> CheapestWithin(const std::vector<VariantStats>& stats, double toleranceDeg);

}  // namespace repose
