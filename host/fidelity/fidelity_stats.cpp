#include "fidelity/fidelity_stats.h"

#include <algorithm>
#include <cmath>
#include <map>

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

}  // namespace

std::string VariantStats::Name(const std::vector<FidelityVariant>& variants) const {
  return variants[variant].name + (oneSeedForm ? " x1" : "");
}

std::vector<VariantStats> SummariseFidelity(const std::vector<FidelityVariant>& variants,
                                            const std::vector<FidelityRun>& runs, const std::vector<double>& dMm,
                                            const std::vector<std::uint64_t>& seeds) {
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
    } else {
      angles[run.variant][DKey(run.dMm)].push_back(run.result.alphaDeg);
    }
    Cost& c = cost[run.variant];
    c.wall += run.result.wallSeconds.value_or(0.0);
    c.cpu += run.result.cpuSeconds.value_or(0.0);
    c.sphereSteps += run.result.sphereSteps;
    ++c.n;
  }
  const auto refAt = [&](double d) { return Moments(angles[0][DKey(d)]); };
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
      std::int64_t finished = 0;
      for (const double d : dMm) {
        FidelityPoint p;
        p.dMm = d;
        const std::vector<double>& values = angles[v][DKey(d)];
        const MeanSd m = Moments(values), ref = refAt(d);
        p.runs = m.n;
        p.failed = failed[v][DKey(d)];
        finished += p.runs + p.failed;
        p.meanDeg = m.mean;
        p.sdDeg = m.sd;
        p.errorDeg = m.mean - ref.mean;
        const double seV = m.n > 0 ? m.sd / std::sqrt(static_cast<double>(m.n)) : 0.0;
        const double seRef = ref.n > 0 ? ref.sd / std::sqrt(static_cast<double>(ref.n)) : 0.0;
        p.seErrorDeg = std::hypot(seV, seRef);
        for (const double a : values) p.worstSingleDeg = std::max(p.worstSingleDeg, std::fabs(a - ref.mean));
        if (derived) {
          // One run per d: judged by its worst seed, and its scatter is the spread of single runs.
          p.seErrorDeg = std::hypot(m.sd, seRef);
        }
        p.withinScatter = std::fabs(derived ? p.worstSingleDeg : p.errorDeg) <= 2.0 * p.seErrorDeg;
        s.broke = s.broke || p.failed > 0;
        s.maxAbsErrorDeg = std::max(s.maxAbsErrorDeg, derived ? p.worstSingleDeg : std::fabs(p.errorDeg));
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
                                                          : stats[a].maxAbsErrorDeg < stats[b].maxAbsErrorDeg;
  });
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (const std::size_t i : usable) {
    if (stats[i].maxAbsErrorDeg < best) {
      front.push_back(i);
      best = stats[i].maxAbsErrorDeg;
    }
  }
  return front;
}

std::optional<std::size_t> CheapestWithin(const std::vector<VariantStats>& stats, double toleranceDeg) {
  std::optional<std::size_t> pick;
  for (std::size_t i = 0; i < stats.size(); ++i) {
    if (!Usable(stats[i]) || stats[i].maxAbsErrorDeg > toleranceDeg) continue;
    if (!pick || stats[i].RunSeconds() < stats[*pick].RunSeconds()) pick = i;
  }
  return pick;
}

}  // namespace repose
