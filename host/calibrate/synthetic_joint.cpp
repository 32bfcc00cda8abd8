#include "calibrate/synthetic_joint.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace repose {

JointTally RunJointCoverage(const SyntheticJoint& response, int trials, std::uint64_t seed) {
  JointTally tally;
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::size_t k = response.gradient.size();
  const JointSearch coordinates(response.settings);
  const Point2 uStar = coordinates.U(response.truth);
  const auto measure = [&](const Point2& value, bool cheap) {
    const Point2 u = coordinates.U(value);
    const double scatter = cheap ? response.cheapSigmaScale : 1.0;
    const double d1 = u[0] - uStar[0], d2 = u[1] - uStar[1];
    const double z0 = normal(random), z1 = normal(random);
    std::vector<double> m(k);
    for (std::size_t i = 0; i < k; ++i) {
      const std::array<double, 2>& g = response.gradient[i];
      const std::array<double, 3>& c = response.curvature[i];
      double z = i == 0 ? z0 : (i == 1 ? response.rho * z0 + std::sqrt(1.0 - response.rho * response.rho) * z1 : normal(random));
      m[i] = response.settings.targets[i].value + g[0] * d1 + g[1] * d2 + c[0] * d1 * d1 + c[1] * d1 * d2 + c[2] * d2 * d2 +
             scatter * response.sigma[i] * z;
      if (i < response.cubic.size()) m[i] += response.cubic[i][0] * d1 * d1 * d1 + response.cubic[i][1] * d2 * d2 * d2;
      if (cheap && i < response.cheapOffset.size()) m[i] += response.cheapOffset[i];
    }
    return m;
  };
  for (int trial = 0; trial < trials; ++trial) {
    ++tally.trials;
    JointSettings settings = response.settings;
    for (std::size_t i = 0; i < k; ++i) {
      const double lab = i < response.labSd.size() ? response.labSd[i] : 0.0;
      settings.targets[i].sd = lab;
      settings.targets[i].value += lab * normal(random);
    }
    JointSearch search(settings);
    JointStep step = search.Start();
    int runs = 0;
    for (int guard = 0; guard < 1000 && step.kind == JointStep::EKind::Evaluate; ++guard) {
      std::vector<JointRun> made;
      for (const JointStep::Run& r : step.runs) made.push_back({r.value, r.seed, measure(r.value, r.cheap), step.phase, r.cheap}), ++runs;
      step = search.Next(made);
    }
    tally.runs += runs;
    if (!search.Answer() || step.kind != JointStep::EKind::Done) {
      if (tally.firstError.empty()) tally.firstError = step.error;
      continue;
    }
    const JointAnswer& a = *search.Answer();
    ++tally.answered;
    tally.converged += a.converged;
    tally.bands += a.region.band;
    bool tested = false;
    for (const LackOfFit& l : a.lackOfFit) tested = tested || l.tested;
    tally.lackOfFitTested += tested;
    tally.fitDoubted += !a.fitHolds;
    const JointModel model(a.fit, settings.targets, a.region.boxLo, a.region.boxHi);
    const bool inBox = uStar[0] >= a.region.boxLo[0] && uStar[0] <= a.region.boxHi[0] && uStar[1] >= a.region.boxLo[1] &&
                       uStar[1] <= a.region.boxHi[1];
    const double t = inBox ? model.Statistic(uStar) : INFINITY;
    tally.covered95 += t <= a.region.critical95;
    tally.coveredTrusted95 += a.fitHolds && t <= a.region.critical95;
    tally.covered68 += t <= a.region.critical68;
  }
  tally.runs /= std::max(1, tally.trials);
  return tally;
}

std::vector<SyntheticJoint> JointCoverageCases() {
  // The paper's test at full scale, roughly: d over 0-7.6 mm, mu_r 0.0025-0.04 (searched in
  // log10); the angle (deg) moves about 2 deg a mm and 4 deg a decade of mu_r with a run's sd of
  // 0.2 deg, the bulk density (kg/m^3) a few kg/m^3 with an sd of 4.
  JointSettings base;
  base.lo = {0.0, 0.0025}, base.hi = {7.6, 0.04};
  base.targets = {{"alpha_deg", 17.0, 0.0}, {"bulk_density_kg_m3", 720.0, 0.0}};
  base.gridPoints = {4, 4};
  base.toleranceShare = 0.05;
  base.maxRuns = 60;
  const Point2 truth{4.3, 0.013};
  const auto make = [&](std::string name, std::vector<std::array<double, 2>> g, std::vector<std::array<double, 3>> c,
                        std::vector<double> sigma, double rho, std::vector<double> lab, bool band) {
    return SyntheticJoint{std::move(name), truth, std::move(g), std::move(c), {}, std::move(sigma), rho, std::move(lab), band, base, {}, 1.0};
  };
  const std::array<double, 3> flat{0.0, 0.0, 0.0};
  std::vector<SyntheticJoint> cases{
      make("planes, separated", {{2.0, 4.0}, {-10.0, 15.0}}, {flat, flat}, {0.2, 4.0}, 0.0, {}, false),
      make("planes, nearly parallel", {{2.0, 4.0}, {-10.0, -12.0}}, {flat, flat}, {0.2, 4.0}, 0.0, {}, false),
      make("quadratics", {{2.0, 4.0}, {-4.0, 15.0}}, {{{0.1, 0.3, 1.0}}, {{-3.0, 0.0, 4.0}}}, {0.2, 4.0}, 0.0, {}, false),
      make("planes, correlated scatter", {{2.0, 4.0}, {-10.0, 15.0}}, {flat, flat}, {0.2, 4.0}, 0.6, {}, false),
      make("planes, lab uncertainty", {{2.0, 4.0}, {-10.0, 15.0}}, {flat, flat}, {0.2, 4.0}, 0.0, {0.3, 3.0}, false),
      make("planes, more scatter", {{2.0, 4.0}, {-10.0, 15.0}}, {flat, flat}, {0.5, 8.0}, 0.0, {}, false),
      make("band: density flat", {{2.0, 4.0}, {0.0, 0.0}}, {flat, flat}, {0.2, 4.0}, 0.0, {}, true),
      make("band: density parallel", {{2.0, 4.0}, {-10.0, -20.0}}, {flat, flat}, {0.2, 4.0}, 0.0, {}, true),
  };
  // The grid at a cheap setting off the scene's by 0.5 deg and 10 kg/m^3 (the fidelity map's bound
  // is 0.5 deg), with 1.5 x its scatter: it only places the rounds.
  for (const char* name : {"planes, separated", "quadratics"}) {
    SyntheticJoint c = *std::find_if(cases.begin(), cases.end(), [&](const SyntheticJoint& s) { return s.name == name; });
    c.name += ", a cheap grid";
    c.settings.cheapGrid = true;
    c.cheapOffset = {0.5, 10.0};
    c.cheapSigmaScale = 1.5;
    cases.push_back(c);
  }
  return cases;
}

std::vector<SyntheticJoint> LackOfFitCases() {
  std::vector<SyntheticJoint> cases;
  for (const SyntheticJoint& c : JointCoverageCases()) {
    if (c.name == "quadratics" || c.name == "planes, separated" || c.name == "band: density flat") cases.push_back(c);
  }
  // The density of the paper's grains rises and falls again over d (703, 739, 665 kg/m^3 at d =
  // 0, 3.8, 7.6 mm): here a cubic in d of 0.4 kg/m^3 per mm^3, 17 kg/m^3 at the range's far end
  // from the truth, against a run's 4.
  SyntheticJoint turning = cases.front();
  turning.name = "quadratics, a cubic density";
  turning.cubic = {{0.0, 0.0}, {0.4, 0.0}};
  cases.push_back(turning);
  // A band judged by the fit of every run, with an angle that steepens as a cubic in d (0.05 deg
  // per mm^3, 1.8 deg at the far end against a run's 0.2): the quadratic's misfit over the whole
  // grid moves the band off the truth.
  SyntheticJoint bent = cases[2];
  bent.name = "band: density flat, a cubic angle";
  bent.cubic = {{0.05, 0.0}, {0.0, 0.0}};
  cases.push_back(bent);
  for (SyntheticJoint& c : cases) {
    c.name += ", grid twice";
    c.settings.gridSeeds = 2;
  }
  return cases;
}

}  // namespace repose
