// The pick's rule, a 95% prediction bound. A variant used with n seeds per d (n = all the map's
// seeds for its full form, 1 for its "x1" form) gives, at each d, the mean of n fresh runs. Its
// deviation from the reference's true mean there is
//     bias + noise,  noise ~ sigma_v^2 / n,
// and the bias is estimated from the map's runs, m_v of the variant and m_ref of the reference:
//     bias_hat = mean_v - mean_ref,  se_bias^2 = sigma_v^2 / m_v + sigma_ref^2 / m_ref.
// The variant passes at d when
//     |bias_hat| + t_{0.975, dof} x sqrt(se_bias^2 + sigma_v^2 / n) <= tolerance,
// and it is a pick when it passes at every d. sigma_v and sigma_ref are each pooled over every d of
// the map (residuals about each d's own mean, sum over d of (m_d - 1) degrees of freedom: three
// seeds at one d fix an sd too loosely), and dof is Welch-Satterthwaite's for the sum
//     V = (1/m_v + 1/n) s_v^2 + (1/m_ref) s_ref^2,
//     dof = V^2 / ((1/m_v + 1/n)^2 s_v^4 / dof_v + (1/m_ref)^2 s_ref^4 / dof_ref).
// Using |bias_hat| plus a symmetric bound is slightly conservative (the bound on |bias + noise|).
// The reference's own forms have bias 0 by construction: V = s_ref^2 / n with dof_ref. No run is
// judged against a mean that includes it: a reference single run's shown error is against the mean
// of its other seeds (leave one out), whose variance is s_ref^2 (1 + 1/(m_ref - 1)).

#include "fidelity/fidelity_stats.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "stats/sample_stats.h"
#include "stats/student_t.h"

namespace repose {

namespace {

/// Rows of one d. Keyed by d rounded to 1 um.
std::int64_t DKey(double dMm) { return std::llround(dMm * 1000.0); }

struct MeanSd {
  double mean = 0.0, sd = 0.0;
  std::int64_t n = 0;
};

MeanSd Moments(const std::vector<double>& values) {
  MeanSd m;
  m.n = static_cast<std::int64_t>(values.size());
  if (values.empty()) return m;
  for (const double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  if (values.size() > 1) {
    double ss = 0.0;
    for (const double v : values) ss += (v - m.mean) * (v - m.mean);
    m.sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
  }
  return m;
}

bool Usable(const VariantStats& s) { return s.complete && !s.broke; }

/// Pooled over d: the residuals of each d's runs about that d's mean.
struct Pooled {
  double sd = 0.0, dof = 0.0;
};

Pooled PooledSd(const std::map<std::int64_t, std::vector<double>>& byD) {
  double ss = 0.0, dof = 0.0;
  for (const auto& [d, values] : byD) {
    if (values.size() < 2) continue;
    const MeanSd m = Moments(values);
    for (const double v : values) ss += (v - m.mean) * (v - m.mean);
    dof += static_cast<double>(values.size() - 1);
  }
  return {dof > 0.0 ? std::sqrt(ss / dof) : 0.0, dof};
}

}  // namespace

std::string VariantStats::Name(const std::vector<FidelityVariant>& variants) const {
  return variants[variant].name + (oneSeedForm ? " x1" : "");
}

void PredictionBound(double sdV, double dofV, double runsV, double sdRef, double dofRef, double runsRef, double n,
                     bool sameAsReference, FidelityPoint& ioPoint) {
  FidelityPoint& p = ioPoint;
  const double vRef = sdRef * sdRef;
  if (sameAsReference) {
    p.errorDeg = 0.0;
    p.seErrorDeg = 0.0;
    p.withinScatter = true;
    p.predictionSdDeg = std::sqrt(vRef / n);
    p.dof = dofRef;
  } else {
    const double vV = sdV * sdV;
    p.seErrorDeg = std::sqrt(vV / runsV + vRef / runsRef);
    const double biasDof = SatterthwaiteDof({{vV / runsV, dofV}, {vRef / runsRef, dofRef}});
    p.withinScatter =
        dofV > 0.0 && dofRef > 0.0 && std::fabs(p.errorDeg) <= StudentTTwoSided(cFidelityLevel, biasDof) * p.seErrorDeg;
    const double a = 1.0 / runsV + 1.0 / n;
    p.predictionSdDeg = std::sqrt(a * vV + vRef / runsRef);
    p.dof = dofV > 0.0 && dofRef > 0.0 ? SatterthwaiteDof({{a * vV, dofV}, {vRef / runsRef, dofRef}}) : 0.0;
  }
  if (!(p.dof > 0.0)) {  // no seed scatter measured (one seed): nothing bounds a fresh run
    p.dof = 0.0;
    p.tFactor = INFINITY;
    p.boundDeg = INFINITY;
    return;
  }
  p.tFactor = StudentTTwoSided(cFidelityLevel, p.dof);
  p.boundDeg = std::fabs(p.errorDeg) + p.tFactor * p.predictionSdDeg;
}

namespace {

/// A variant's figures at one d: its `values` (the finished runs' angles) and `failedRuns` against
/// the reference's moments `ref` there, with the pooled seed sds of both.
FidelityPoint PointAt(double d, const std::vector<double>& values, std::int64_t failedRuns, const MeanSd& ref,
                      const Pooled& pooled, const Pooled& refPooled, int seedsUsed, bool isReference) {
  FidelityPoint p;
  p.dMm = d;
  const MeanSd m = Moments(values);
  p.runs = m.n;
  p.failed = failedRuns;
  p.meanDeg = m.mean;
  p.sdDeg = m.sd;
  p.errorDeg = m.mean - ref.mean;
  // The single run farthest off, signed; the reference's against the mean of its other seeds.
  for (const double a : values) {
    double e = a - ref.mean;
    if (isReference) {
      if (ref.n < 2) continue;
      e = (a - ref.mean) * static_cast<double>(ref.n) / static_cast<double>(ref.n - 1);  // a - mean of the others
    }
    if (std::fabs(e) > std::fabs(p.worstSingleDeg)) p.worstSingleDeg = e;
  }
  if (p.Broke() || p.runs == 0 || ref.n == 0) {
    p.boundDeg = INFINITY;
    p.tFactor = INFINITY;
  } else {
    PredictionBound(pooled.sd, pooled.dof, static_cast<double>(p.runs), refPooled.sd, refPooled.dof,
                    static_cast<double>(ref.n), seedsUsed, isReference, p);
  }
  return p;
}

}  // namespace

std::vector<VariantStats> SummariseFidelity(const std::vector<FidelityVariant>& variants,
                                            const std::vector<FidelityRun>& runs, const std::vector<double>& dMm,
                                            const std::vector<std::uint64_t>& seeds, const std::string& measure) {
  // angles[variant][d] and costs per variant.
  std::vector<std::map<std::int64_t, std::vector<double>>> angles(variants.size());
  std::vector<std::map<std::int64_t, std::int64_t>> failed(variants.size());
  struct Cost {
    double wall = 0.0, cpu = 0.0, sphereSteps = 0.0;
    std::int64_t n = 0;
  };
  std::vector<Cost> cost(variants.size());
  for (const FidelityRun& run : runs) {
    if (run.result.failed) {
      ++failed[run.variant][DKey(run.dMm)];
    } else if (measure == "alpha_deg") {
      angles[run.variant][DKey(run.dMm)].push_back(run.result.alphaDeg);
    } else if (const auto found = run.result.numbers.find(measure); found != run.result.numbers.end()) {
      angles[run.variant][DKey(run.dMm)].push_back(found->second);  // a run made before the reading existed has none
    }
    Cost& c = cost[run.variant];
    c.wall += run.result.wallSeconds.value_or(0.0);
    c.cpu += run.result.cpuSeconds.value_or(0.0);
    c.sphereSteps += run.result.sphereSteps;
    ++c.n;
  }
  const auto refAt = [&](double d) { return Moments(angles[0][DKey(d)]); };
  const Pooled refPooled = PooledSd(angles[0]);
  const double expected = static_cast<double>(dMm.size() * seeds.size());

  std::vector<VariantStats> out;
  for (const bool derived : {false, true}) {
    if (derived && seeds.size() == 1) break;  // the one-seed form is the variant itself
    const int seedsUsed = derived ? 1 : static_cast<int>(seeds.size());
    for (std::size_t v = 0; v < variants.size(); ++v) {
      if (cost[v].n == 0) continue;
      VariantStats s;
      s.variant = v;
      s.seedsUsed = seedsUsed;
      s.oneSeedForm = derived;
      s.scalesD = variants[v].dScale != 1.0;
      const Pooled pooled = PooledSd(angles[v]);
      s.pooledSdDeg = pooled.sd;
      s.pooledDof = pooled.dof;
      const bool isReference = v == 0;
      std::int64_t finished = 0;
      for (const double d : dMm) {
        const FidelityPoint p = PointAt(d, angles[v][DKey(d)], failed[v][DKey(d)], refAt(d), pooled, refPooled,
                                        seedsUsed, isReference);
        finished += p.runs + p.failed;
        s.broke = s.broke || p.Broke();
        s.maxAbsErrorDeg = std::max(s.maxAbsErrorDeg, std::fabs(p.errorDeg));
        s.maxBoundDeg = std::max(s.maxBoundDeg, p.boundDeg);
        s.points.push_back(p);
      }
      const bool refComplete = cost[0].n == static_cast<std::int64_t>(expected);
      s.complete = static_cast<double>(finished) == expected && refComplete;
      if (derived && !s.complete) continue;
      const double perRun = 1.0 / static_cast<double>(cost[v].n);
      const double runsPerEval = static_cast<double>(dMm.size()) * seedsUsed;
      s.wallPerEval = cost[v].wall * perRun * runsPerEval;
      s.cpuPerEval = cost[v].cpu * perRun * runsPerEval;
      s.sphereStepsPerEval = cost[v].sphereSteps * perRun * runsPerEval;
      out.push_back(s);
    }
  }
  // Speed-ups against the reference's full form (the first entry, when it has runs).
  if (!out.empty() && out[0].variant == 0) {
    const VariantStats ref = out[0];
    for (VariantStats& s : out) {
      s.speedupWall = s.wallPerEval > 0.0 ? ref.wallPerEval / s.wallPerEval : 0.0;
      s.speedupRun = s.RunSeconds() > 0.0 ? ref.RunSeconds() / s.RunSeconds() : 0.0;
      s.speedupSphereSteps = s.sphereStepsPerEval > 0.0 ? ref.sphereStepsPerEval / s.sphereStepsPerEval : 0.0;
    }
  }
  return out;
}

std::vector<std::size_t> ParetoFront(const std::vector<VariantStats>& stats) {
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < stats.size(); ++i) {
    if (Usable(stats[i])) usable.push_back(i);
  }
  // Cheapest first (ties: smaller error first); a point joins the front when its error is below
  // every cheaper one's.
  std::sort(usable.begin(), usable.end(), [&](std::size_t a, std::size_t b) {
    return stats[a].RunSeconds() != stats[b].RunSeconds() ? stats[a].RunSeconds() < stats[b].RunSeconds()
                                                          : stats[a].maxBoundDeg < stats[b].maxBoundDeg;
  });
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (const std::size_t i : usable) {
    if (stats[i].maxBoundDeg < best) {
      front.push_back(i);
      best = stats[i].maxBoundDeg;
    }
  }
  return front;
}

std::optional<std::size_t> CheapestWithin(const std::vector<VariantStats>& stats, double toleranceDeg) {
  std::optional<std::size_t> pick;
  for (std::size_t i = 0; i < stats.size(); ++i) {
    if (!Usable(stats[i]) || stats[i].scalesD || !(stats[i].maxBoundDeg <= toleranceDeg)) continue;
    if (!pick || stats[i].RunSeconds() < stats[*pick].RunSeconds()) pick = i;
  }
  return pick;
}

}  // namespace repose
