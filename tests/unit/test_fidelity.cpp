// The fidelity map's pieces that need no processes: the ladder of variants, the error statistics,
// the Pareto front and the tolerance pick.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "fidelity/fidelity_plan.h"
#include "fidelity/fidelity_stats.h"
#include "scene/scene_file.h"
#include "stats/student_t.h"

using namespace repose;

namespace {

/// A stat that is complete and unbroken, with a cost and an error.
VariantStats Stat(std::size_t variant, double wall, double error) {
  VariantStats s;
  s.variant = variant;
  s.seedsUsed = 3;
  s.complete = true;
  s.wallPerEval = wall;
  s.maxAbsErrorDeg = error;
  s.maxBoundDeg = error;  // what the front and the pick go by
  return s;
}

FidelityRun Run(std::size_t variant, double d, std::uint64_t seed, double alpha, double wall) {
  FidelityRun r;
  r.variant = variant;
  r.dMm = d;
  r.seed = seed;
  r.result.alphaDeg = alpha;
  r.result.wallSeconds = wall;
  r.result.cpuSeconds = wall;
  r.result.sphereSteps = wall * 1.0e6;
  return r;
}

bool HasVariant(const std::vector<FidelityVariant>& variants, const std::string& name) {
  for (const FidelityVariant& v : variants) {
    if (v.name == name) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("the ladder of the paper's scene: every knob, the reference first", "[host][fidelity]") {
  const SceneFile paper = ParseSceneText(DefaultSceneText(), "paper");
  const std::vector<FidelityVariant> ladder = SingleKnobVariants(paper);
  REQUIRE(ladder.front().name == "reference");
  CHECK(ladder.front().sets.empty());
  for (const char* name : {"dt0.1", "dt0.4", "dt0.6", "dt0.8", "float", "scale0.4", "scale0.6", "scale0.8", "G1e7",
                           "G3e6", "G1e6", "rest0.05"}) {
    CHECK(HasVariant(ladder, name));
  }
  CHECK_FALSE(HasVariant(ladder, "dt0.25"));  // the reference's own step is no variant
  for (const FidelityVariant& v : ladder) {
    if (v.name == "G1e6") CHECK(v.sets == std::vector<std::string>{"materials.grain.shear_modulus=1e+06"});
    if (v.name == "scale0.6") CHECK(v.sets == std::vector<std::string>{"repose.scale=0.6"});
  }
}

TEST_CASE("the ladder follows the reference: its scale, an explicit dt, a softer grain", "[host][fidelity]") {
  const SceneFile scene = ParseSceneText(DefaultSceneText(), "paper",
                                         {"repose.scale=0.5", "simulation.dt=1e-5", "materials.grain.shear_modulus=2e6"});
  const std::vector<FidelityVariant> ladder = SingleKnobVariants(scene);
  CHECK_FALSE(HasVariant(ladder, "dt0.4"));  // an explicit step has no Rayleigh fraction to vary
  CHECK_FALSE(HasVariant(ladder, "G1e7"));   // stiffer than the reference: not cheaper
  CHECK_FALSE(HasVariant(ladder, "G3e6"));
  CHECK(HasVariant(ladder, "G1e6"));
  for (const FidelityVariant& v : ladder) {
    if (v.name == "scale0.4") CHECK(v.sets == std::vector<std::string>{"repose.scale=0.2"});
  }
}

TEST_CASE("variants are chosen by name; an unknown one is an error listing the known", "[host][fidelity]") {
  const std::vector<FidelityVariant> ladder = SingleKnobVariants(ParseSceneText(DefaultSceneText(), "paper"));
  const std::vector<FidelityVariant> chosen = SelectVariants(ladder, {"G1e6", "dt0.4", "G1e6"});
  REQUIRE(chosen.size() == 3);
  CHECK(chosen[0].name == "reference");
  CHECK(chosen[1].name == "G1e6");
  CHECK(chosen[2].name == "dt0.4");
  CHECK_THROWS_WITH(SelectVariants(ladder, {"dt9"}), Catch::Contains("--variants") && Catch::Contains("dt0.4"));
  const FidelityVariant both = Combine({&chosen[1], &chosen[2]});
  CHECK(both.name == "G1e6+dt0.4");
  CHECK(both.combination);
  CHECK(both.sets.size() == 2);
}

TEST_CASE("errors are seed means against the reference's, with the standard error of the difference",
          "[host][fidelity]") {
  const std::vector<FidelityVariant> variants{{"reference", {}, {}, false}, {"cheap", {"G"}, {"x=1"}, false}};
  std::vector<FidelityRun> runs;
  for (const double d : {0.0, 7.6}) {
    runs.push_back(Run(0, d, 1, 10.0, 100.0));
    runs.push_back(Run(0, d, 2, 12.0, 100.0));
    runs.push_back(Run(1, d, 1, 13.0, 10.0));
    runs.push_back(Run(1, d, 2, 13.0, 10.0));
  }
  const std::vector<VariantStats> stats = SummariseFidelity(variants, runs, {0.0, 7.6}, {1, 2});
  // Two full forms, then the one-seed forms of both.
  REQUIRE(stats.size() == 4);
  const VariantStats& cheap = stats[1];
  CHECK(cheap.complete);
  CHECK(cheap.points[0].meanDeg == Approx(13.0));
  CHECK(cheap.points[0].errorDeg == Approx(2.0));
  // Reference: sd sqrt(2), se 1; the variant has no scatter: se of the difference 1.
  CHECK(cheap.points[0].seErrorDeg == Approx(1.0));
  CHECK(cheap.points[0].withinScatter);  // 2 <= t_0.975 x 1 (the variant's sd 0: the reference's 2 dof)
  CHECK(cheap.maxAbsErrorDeg == Approx(2.0));
  CHECK(cheap.speedupWall == Approx(10.0));
  CHECK(cheap.speedupSphereSteps == Approx(10.0));
  const VariantStats& oneSeed = stats[3];
  CHECK(oneSeed.seedsUsed == 1);
  CHECK(oneSeed.Name(variants) == "cheap x1");
  CHECK(oneSeed.maxAbsErrorDeg == Approx(2.0));   // |13 - 11| for either seed
  CHECK(oneSeed.speedupWall == Approx(20.0));     // one run per d instead of two, each 10x cheaper
  // The reference's own one-seed form: bias 0 by construction, and each single run against the mean
  // of its other seed (never a mean that includes it): 10 - 12 and 12 - 10.
  CHECK(stats[2].maxAbsErrorDeg == 0.0);
  CHECK(std::fabs(stats[2].points[0].worstSingleDeg) == Approx(2.0));
}

TEST_CASE("a variant missing runs is incomplete, one with a failed run broke", "[host][fidelity]") {
  const std::vector<FidelityVariant> variants{{"reference", {}, {}, false}, {"a", {"dt"}, {}, false}, {"b", {"dt"}, {}, false}};
  std::vector<FidelityRun> runs{Run(0, 0.0, 1, 10.0, 100.0), Run(1, 0.0, 1, 10.0, 1.0), Run(2, 0.0, 1, 0.0, 1.0)};
  runs[2].result.failed = true;
  std::vector<FidelityRun> partial = runs;
  const std::vector<VariantStats> stats = SummariseFidelity(variants, runs, {0.0}, {1});
  REQUIRE(stats.size() == 3);
  CHECK(stats[1].complete);
  CHECK_FALSE(stats[1].broke);
  CHECK(stats[2].broke);
  CHECK(stats[2].points[0].failed == 1);
  const std::vector<VariantStats> missing = SummariseFidelity(variants, runs, {0.0, 7.6}, {1});
  CHECK_FALSE(missing[1].complete);
  CHECK_FALSE(CheapestWithin(missing, 0.5).has_value());
}

TEST_CASE("the Pareto front: the cheapest, then each that is closer than every cheaper one", "[host][fidelity]") {
  std::vector<VariantStats> stats{Stat(0, 100.0, 0.0), Stat(1, 10.0, 2.0), Stat(2, 20.0, 0.3), Stat(3, 30.0, 0.4),
                                  Stat(4, 5.0, 3.0),   Stat(5, 50.0, 0.1)};
  stats.push_back(Stat(6, 1.0, 0.01));
  stats.back().complete = false;  // never on the front, however good
  stats.push_back(Stat(7, 2.0, 0.02));
  stats.back().broke = true;
  const std::vector<std::size_t> front = ParetoFront(stats);
  CHECK(front == std::vector<std::size_t>{4, 1, 2, 5, 0});
}

TEST_CASE("the pick: the cheapest within the tolerance at every d, else none", "[host][fidelity]") {
  const std::vector<VariantStats> stats{Stat(0, 100.0, 0.0), Stat(1, 10.0, 0.6), Stat(2, 20.0, 0.45), Stat(3, 15.0, 0.5)};
  CHECK(CheapestWithin(stats, 0.5) == std::optional<std::size_t>(3));  // 0.5 itself is within
  CHECK(CheapestWithin(stats, 0.4) == std::optional<std::size_t>(0));  // only the reference
  CHECK(CheapestWithin(stats, 1.0) == std::optional<std::size_t>(1));
  CHECK_FALSE(CheapestWithin({}, 0.5).has_value());
}

TEST_CASE("the front and the pick go by CPU seconds, wall seconds only where no CPU time is known", "[host][fidelity]") {
  // Variant 1 ran beside more work than variant 2: more wall time, less CPU time.
  std::vector<VariantStats> stats{Stat(0, 100.0, 0.0), Stat(1, 40.0, 0.3), Stat(2, 30.0, 0.3)};
  stats[0].cpuPerEval = 90.0;
  stats[1].cpuPerEval = 12.0;
  stats[2].cpuPerEval = 25.0;
  CHECK(stats[1].RunSeconds() == 12.0);
  CHECK(CheapestWithin(stats, 0.5) == std::optional<std::size_t>(1));
  CHECK(ParetoFront(stats) == std::vector<std::size_t>{1, 0});
  stats[1].cpuPerEval = 0.0;  // not known: its wall time stands in
  CHECK(stats[1].RunSeconds() == 40.0);
  CHECK(CheapestWithin(stats, 0.5) == std::optional<std::size_t>(2));
}

namespace {

/// A map of the reference and one variant whose angles are drawn at random: at each d the
/// reference's true mean is mu_d, the variant's mu_d + bias, with seed sds sigmaRef and sigmaV.
std::vector<FidelityRun> RandomMap(std::mt19937_64& rng, const std::vector<double>& dMm, int seeds, double bias,
                                   double sigmaRef, double sigmaV) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<FidelityRun> runs;
  for (const double d : dMm) {
    const double mu = 5.0 + 2.0 * d;  // any true mean: the rule does not depend on it
    for (int k = 1; k <= seeds; ++k) {
      runs.push_back(Run(0, d, static_cast<std::uint64_t>(k), mu + sigmaRef * unit(rng), 100.0));
      runs.push_back(Run(1, d, static_cast<std::uint64_t>(k), mu + bias + sigmaV * unit(rng), 1.0));  // 100x cheaper
    }
  }
  return runs;
}

std::vector<std::uint64_t> Seeds(int n) {
  std::vector<std::uint64_t> seeds;
  for (int k = 1; k <= n; ++k) seeds.push_back(static_cast<std::uint64_t>(k));
  return seeds;
}

const std::vector<FidelityVariant> cTwo{{"reference", {}, {}, false}, {"cheap", {"G"}, {"x=1"}, false}};

/// The stat of `name` ("cheap", "cheap x1", "reference x1").
const VariantStats& Find(const std::vector<VariantStats>& stats, const std::string& name) {
  for (const VariantStats& s : stats) {
    if (s.Name(cTwo) == name) return s;
  }
  FAIL("no stat " << name);
  return stats.front();
}

}  // namespace

TEST_CASE("the bound is |bias| + t x sqrt(se^2 + s_v^2/n), pooled sds, Welch-Satterthwaite dof", "[host][fidelity]") {
  std::mt19937_64 rng(20261221);
  const std::vector<double> dMm{0.0, 3.8, 7.6};
  const std::vector<FidelityRun> runs = RandomMap(rng, dMm, 4, 0.3, 0.1, 0.4);
  const std::vector<VariantStats> stats = SummariseFidelity(cTwo, runs, dMm, Seeds(4));
  // The pooled sds by hand: residuals about each d's mean, 3 x (4 - 1) = 9 dof each.
  double ssRef = 0.0, ssV = 0.0;
  std::vector<double> meanRef(3, 0.0), meanV(3, 0.0);
  for (const FidelityRun& r : runs) (r.variant == 0 ? meanRef : meanV)[r.dMm == 0.0 ? 0 : r.dMm < 5 ? 1 : 2] += r.result.alphaDeg / 4.0;
  for (const FidelityRun& r : runs) {
    const std::size_t k = r.dMm == 0.0 ? 0 : r.dMm < 5 ? 1 : 2;
    const double e = r.result.alphaDeg - (r.variant == 0 ? meanRef : meanV)[k];
    (r.variant == 0 ? ssRef : ssV) += e * e;
  }
  const double sRef = std::sqrt(ssRef / 9.0), sV = std::sqrt(ssV / 9.0);
  for (const char* name : {"cheap", "cheap x1"}) {
    const VariantStats& s = Find(stats, name);
    const double n = s.oneSeedForm ? 1.0 : 4.0;
    CHECK(s.pooledSdDeg == Approx(sV));
    CHECK(s.pooledDof == 9.0);
    for (std::size_t k = 0; k < 3; ++k) {
      const FidelityPoint& p = s.points[k];
      CHECK(p.errorDeg == Approx(meanV[k] - meanRef[k]));
      CHECK(p.seErrorDeg == Approx(std::sqrt(sV * sV / 4.0 + sRef * sRef / 4.0)));
      const double a = (1.0 / 4.0 + 1.0 / n) * sV * sV, b = sRef * sRef / 4.0;
      const double dof = (a + b) * (a + b) / (a * a / 9.0 + b * b / 9.0);
      CHECK(p.dof == Approx(dof));
      CHECK(p.boundDeg == Approx(std::fabs(p.errorDeg) + StudentTTwoSided(0.95, dof) * std::sqrt(a + b)));
    }
  }
}

TEST_CASE("a variant passes or fails as its bias and its scatter, used with n seeds, say", "[host][fidelity]") {
  std::mt19937_64 rng(7);
  const std::vector<double> dMm{0.0, 3.8, 7.6};
  // Many seeds fix the bias and the sds well: the bound is near |bias| + 1.97 sigma_v sqrt(1/n).
  // bias 0.1, sigma 0.1: passes 0.5 deg with all seeds and with one.
  {
    const std::vector<VariantStats> stats = SummariseFidelity(cTwo, RandomMap(rng, dMm, 40, 0.1, 0.1, 0.1), dMm, Seeds(40));
    CHECK(Find(stats, "cheap").maxBoundDeg < 0.5);
    CHECK(Find(stats, "cheap x1").maxBoundDeg < 0.5);
    CHECK(Find(stats, "cheap x1").maxBoundDeg == Approx(0.1 + 1.97 * 0.1).margin(0.06));
  }
  // bias 0.1, sigma 0.3: its seed mean is close (passes with 40 seeds), but one fresh run misses
  // 0.5 deg about one time in five: the x1 form fails, though its mean error is well within.
  {
    const std::vector<VariantStats> stats = SummariseFidelity(cTwo, RandomMap(rng, dMm, 40, 0.1, 0.1, 0.3), dMm, Seeds(40));
    const VariantStats& x1 = Find(stats, "cheap x1");
    CHECK(Find(stats, "cheap").maxBoundDeg < 0.5);
    CHECK(x1.maxAbsErrorDeg < 0.25);
    CHECK(x1.maxBoundDeg > 0.5);
    CHECK(x1.maxBoundDeg == Approx(0.1 + 1.97 * 0.3).margin(0.12));
    const std::optional<std::size_t> pick = CheapestWithin(stats, 0.5);
    REQUIRE(pick.has_value());
    CHECK(stats[*pick].Name(cTwo) == "cheap");  // x1 would be cheaper, but fails
  }
  // bias 0.3, sigma 0.15 (the reference's 0.02): the mean error is within 0.5 deg, yet with three
  // seeds per d the bound is not (t_0.975 at 6 dof is 2.45): no pick but the reference's own forms.
  {
    const std::vector<VariantStats> stats = SummariseFidelity(cTwo, RandomMap(rng, dMm, 3, 0.3, 0.02, 0.15), dMm, Seeds(3));
    CHECK(Find(stats, "cheap").maxAbsErrorDeg < 0.5);
    CHECK(Find(stats, "cheap").maxBoundDeg > 0.5);
    const std::optional<std::size_t> pick = CheapestWithin(stats, 0.5);
    REQUIRE(pick.has_value());
    CHECK(stats[*pick].variant == 0);
  }
}

TEST_CASE("the prediction bound covers a fresh run's deviation 95% of the time", "[host][fidelity]") {
  // Many maps of 3 d x 3 seeds; for each, a fresh run of the variant (the x1 form's use) and a fresh
  // 3-seed mean (the full form's): how often each deviation from the reference's true mean lies
  // within bias_hat +- t sqrt(V). The interval is the bound's two-sided form; Welch-Satterthwaite
  // makes it near exact.
  std::mt19937_64 rng(42);
  std::normal_distribution<double> unit(0.0, 1.0);
  const std::vector<double> dMm{0.0, 3.8, 7.6};
  const double bias = 0.2, sigmaRef = 0.1, sigmaV = 0.3;
  const int maps = 4000;
  int inside1 = 0, inside3 = 0, covered1 = 0, total = 0;
  for (int m = 0; m < maps; ++m) {
    const std::vector<FidelityRun> runs = RandomMap(rng, dMm, 3, bias, sigmaRef, sigmaV);
    const std::vector<VariantStats> stats = SummariseFidelity(cTwo, runs, dMm, Seeds(3));
    const FidelityPoint& p1 = Find(stats, "cheap x1").points[1];
    const FidelityPoint& p3 = Find(stats, "cheap").points[1];
    const double fresh1 = bias + sigmaV * unit(rng);
    const double fresh3 = bias + sigmaV / std::sqrt(3.0) * unit(rng);
    inside1 += std::fabs(fresh1 - p1.errorDeg) <= p1.tFactor * p1.predictionSdDeg ? 1 : 0;
    inside3 += std::fabs(fresh3 - p3.errorDeg) <= p3.tFactor * p3.predictionSdDeg ? 1 : 0;
    ++total;
    covered1 += std::fabs(fresh1) <= p1.boundDeg ? 1 : 0;
  }
  CHECK(covered1 >= inside1);  // the bound on |deviation| the pick uses holds at least as often
  const double rate1 = static_cast<double>(inside1) / total, rate3 = static_cast<double>(inside3) / total;
  CHECK(rate1 == Approx(0.95).margin(0.015));
  CHECK(rate3 == Approx(0.95).margin(0.015));
}

TEST_CASE("a reference single run is judged against the mean of its other seeds", "[host][fidelity]") {
  const std::vector<FidelityVariant> one{{"reference", {}, {}, false}};
  // At d = 0 the seeds give 10, 11, 15: the run at 15 is 4.5 above the mean of the other two (10.5),
  // though only 3 above the mean of all three, which includes it.
  const std::vector<FidelityRun> runs{Run(0, 0.0, 1, 10.0, 1.0), Run(0, 0.0, 2, 11.0, 1.0), Run(0, 0.0, 3, 15.0, 1.0),
                                      Run(0, 1.0, 1, 20.0, 1.0), Run(0, 1.0, 2, 21.0, 1.0), Run(0, 1.0, 3, 22.0, 1.0)};
  const std::vector<VariantStats> stats = SummariseFidelity(one, runs, {0.0, 1.0}, {1, 2, 3});
  REQUIRE(stats.size() == 2);
  const VariantStats& x1 = stats[1];
  REQUIRE(x1.oneSeedForm);
  CHECK(x1.points[0].worstSingleDeg == Approx(4.5));
  CHECK(x1.points[1].worstSingleDeg == Approx(-1.5));  // 20 - 21.5 and 22 - 20.5: -1.5 and +1.5, the first kept
  CHECK(x1.points[0].errorDeg == 0.0);                 // its bias is 0 by construction
  // Its bound: a fresh single run about the true mean, t_{0.975, 4} x the pooled sd (4 dof).
  const double pooled = std::sqrt((14.0 + 2.0) / 4.0);  // residuals: (-2, -1, 3) and (-1, 0, 1)
  CHECK(x1.pooledSdDeg == Approx(pooled));
  CHECK(x1.points[0].boundDeg == Approx(StudentTTwoSided(0.95, 4.0) * pooled));
  CHECK(stats[0].points[0].boundDeg == Approx(StudentTTwoSided(0.95, 4.0) * pooled / std::sqrt(3.0)));
}

TEST_CASE("a variant whose runs all broke has no error figure and is never picked", "[host][fidelity]") {
  std::vector<FidelityRun> runs{Run(0, 0.0, 1, 10.0, 100.0), Run(0, 0.0, 2, 10.5, 100.0), Run(1, 0.0, 1, 0.0, 1.0),
                                Run(1, 0.0, 2, 0.0, 1.0)};
  runs[2].result.failed = true;
  runs[3].result.failed = true;
  const std::vector<VariantStats> stats = SummariseFidelity(cTwo, runs, {0.0}, {1, 2});
  for (const char* name : {"cheap", "cheap x1"}) {
    const VariantStats& s = Find(stats, name);
    CHECK(s.broke);
    CHECK(s.points[0].Broke());
    CHECK_FALSE(std::isfinite(s.points[0].boundDeg));  // not "0.00 within seed scatter"
    CHECK_FALSE(std::isfinite(s.maxBoundDeg));
  }
  const std::optional<std::size_t> pick = CheapestWithin(stats, 100.0);
  REQUIRE(pick.has_value());
  CHECK(stats[*pick].variant == 0);
  for (const std::size_t i : ParetoFront(stats)) CHECK_FALSE(stats[i].broke);
}

TEST_CASE("single-run errors keep their sign", "[host][fidelity]") {
  // The variant's runs lie 1.39 and 0.2 below the reference's mean: the worst is -1.39, not +1.39.
  const std::vector<FidelityRun> runs{Run(0, 0.0, 1, 10.0, 100.0), Run(0, 0.0, 2, 10.2, 100.0),
                                      Run(1, 0.0, 1, 10.1 - 1.39, 1.0), Run(1, 0.0, 2, 9.9, 1.0)};
  const std::vector<VariantStats> stats = SummariseFidelity(cTwo, runs, {0.0}, {1, 2});
  CHECK(Find(stats, "cheap x1").points[0].worstSingleDeg == Approx(-1.39));
  CHECK(Find(stats, "cheap").points[0].errorDeg < 0.0);
}

TEST_CASE("coarse graining: grains k times larger at the same rig, d scaled with them, never the pick",
          "[host][fidelity]") {
  const SceneFile paper = ParseSceneText(DefaultSceneText(), "paper");
  const std::vector<FidelityVariant> ladder = SingleKnobVariants(paper);
  for (const auto& [name, k] : {std::pair<const char*, double>{"cg1.25", 1.25}, {"cg1.5", 1.5}, {"cg2", 2.0}}) {
    const std::string wanted = name;  // clang 14 cannot capture a structured binding
    const auto v = std::find_if(ladder.begin(), ladder.end(), [&](const FidelityVariant& x) { return x.name == wanted; });
    REQUIRE(v != ladder.end());
    CHECK(v->knobs == std::vector<std::string>{"coarse"});
    CHECK(v->dScale == k);
    REQUIRE(v->sets.size() == 1);
    const SceneFile scaled = ParseSceneText(DefaultSceneText(), "paper", {v->sets[0]});
    CHECK(scaled.repose->sphereRadius == Approx(k * paper.repose->sphereRadius));
  }
  // A count fixes the grains, not their mass: no coarse levels then.
  CHECK_FALSE(HasVariant(SingleKnobVariants(ParseSceneText(DefaultSceneText(), "paper", {"repose.count=100"})), "cg2"));
  // A coarse stat that passes is still no pick: its d is scaled per case.
  std::vector<VariantStats> stats{Stat(0, 100.0, 0.0), Stat(1, 10.0, 0.1)};
  stats[1].scalesD = true;
  CHECK(CheapestWithin(stats, 0.5) == std::optional<std::size_t>(0));
}
