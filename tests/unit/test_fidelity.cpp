// The fidelity map's pieces that need no processes: the ladder of variants, the error statistics,
// the Pareto front and the tolerance pick.

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "common/input_error.h"
#include "fidelity/fidelity_plan.h"
#include "fidelity/fidelity_stats.h"
#include "scene/scene_file.h"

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
  CHECK(cheap.points[0].withinScatter);  // 2 <= 2 x 1
  CHECK(cheap.maxAbsErrorDeg == Approx(2.0));
  CHECK(cheap.speedupWall == Approx(10.0));
  CHECK(cheap.speedupSphereSteps == Approx(10.0));
  const VariantStats& oneSeed = stats[3];
  CHECK(oneSeed.seedsUsed == 1);
  CHECK(oneSeed.Name(variants) == "cheap x1");
  CHECK(oneSeed.maxAbsErrorDeg == Approx(2.0));   // |13 - 11| for either seed
  CHECK(oneSeed.speedupWall == Approx(20.0));     // one run per d instead of two, each 10x cheaper
  CHECK(stats[2].maxAbsErrorDeg == Approx(1.0));  // the reference's own one-seed form: |10 - 11|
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
