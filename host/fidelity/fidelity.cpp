// The fidelity map on the batch engine. Stage 1: the reference and every single-knob variant.
// Stage 2, once stage 1 is complete: for each knob, its cheapest level within the tolerance at
// every d; then those knobs together, added one at a time from the one that saves most (a ladder
// of combinations along the front). Both stages are one plan, so a rerun resumes either.
//
// Order: seed by seed, cheap variants first with the reference, and the variants that may cost as
// much as the reference or more (a finer step, float lanes on a machine where they are slower, a
// rest stop that may never come) after all the others, so that a map stopped part way already
// holds the answers it can give.

#include "fidelity/fidelity.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "batch/batch_case.h"
#include "batch/batch_runner.h"
#include "batch/case_lists.h"
#include "common/input_error.h"
#include "common/text_format.h"
#include "fidelity/fidelity_outputs.h"
#include "fidelity/fidelity_stats.h"
#include "scene/scene_file.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

/// Run-time speed-up a knob needs to join the combinations when it saves no sphere-steps.
constexpr double cClearRunSaving = 1.2;

/// Expected cost of a variant against the reference (1), for the order of the plan only.
double CostGuess(const FidelityVariant& v, const SceneFile& reference) {
  double factor = 1.0;
  for (const std::string& set : v.sets) {
    const std::string key = set.substr(0, set.find('='));
    const double value = std::strtod(set.c_str() + set.find('=') + 1, nullptr);
    if (key == "simulation.dt_rayleigh_fraction") factor *= reference.scene.dtRayleighFraction / value;
    else if (key == "simulation.precision") factor *= 1.2;
    else if (key == "repose.scale") factor *= std::pow(value / reference.repose->scale, 3.0);
    else if (key == "simulation.rest_speed") factor *= 1.0;  // unknown until run: a pile may never rest
    else if (key == "repose.sphere_radius") factor *= std::pow(value / reference.repose->sphereRadius, -4.0);
    else if (key == "repose.grain.spheres") factor *= std::pow(v.dScale, -4.0);
    else if (key.find(".shear_modulus") != std::string::npos) {
      const auto& grain = reference.scene.materials[static_cast<std::size_t>(reference.repose->grainMaterial)];
      factor *= std::sqrt(value / grain.shearModulus);
    }
  }
  return factor;
}

struct Planned {
  std::vector<BatchCase> cases;
  std::vector<FidelityCaseKey> keys;  ///< per case: variant, d, seed
};

void PlanVariants(const FidelityOptions& options, const std::vector<FidelityVariant>& variants,
                  const std::vector<std::size_t>& which, const SceneFile& reference, Planned& ioPlan) {
  std::vector<std::size_t> cheap, dear;
  for (const std::size_t v : which) {
    (v != 0 && CostGuess(variants[v], reference) >= 1.0 ? dear : cheap).push_back(v);
  }
  const auto byCost = [&](std::size_t a, std::size_t b) {
    return CostGuess(variants[a], reference) < CostGuess(variants[b], reference);
  };
  std::stable_sort(cheap.begin(), cheap.end(), byCost);
  std::stable_sort(dear.begin(), dear.end(), byCost);
  const fs::path casesDir = fs::path(options.outDir) / "cases";
  for (const std::vector<std::size_t>* group : {&cheap, &dear}) {
    for (const std::uint64_t seed : options.seeds) {
      for (const std::size_t v : *group) {
        for (const double d : options.dMm) {
          // A scene of its own grain has no d: its one group is keyed d = 0 and sets none.
          const CaseGroup group = options.ownGrain ? CaseGroup{} : CaseGroup{d};
          std::vector<std::string> own = variants[v].sets;
          if (group) own.push_back(DOverride(*group * variants[v].dScale));  // coarse graining scales d too
          own.push_back("simulation.seed=" + std::to_string(seed));
          ioPlan.cases.push_back(PlanRunCase(options.scenePath, CaseOverrides(options.overrides, own), casesDir,
                                             variants[v].name + "_" + CaseDirName(group, seed),
                                             variants[v].name + ", " + DSeedLabel(group, seed)));
          ioPlan.keys.push_back({v, d, seed});
        }
      }
    }
  }
}

std::vector<FidelityRun> RunsOf(const Planned& plan, const BatchState& state) {
  std::vector<FidelityRun> runs;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    if (state.results[i]) runs.push_back({plan.keys[i].variant, plan.keys[i].dMm, plan.keys[i].seed, *state.results[i]});
  }
  return runs;
}

/// Stage 2: the combinations, from complete stage-1 stats. Empty when fewer than two knobs kept the angle.
std::vector<FidelityVariant> Combinations(const std::vector<FidelityVariant>& variants,
                                          const std::vector<VariantStats>& stats, double toleranceDeg) {
  // Per knob, its cheapest level within the tolerance (3-seed forms of single-knob variants),
  // cheapest in sphere-steps for the same reason as the order below.
  std::map<std::string, const VariantStats*> best;
  for (const VariantStats& s : stats) {
    const FidelityVariant& v = variants[s.variant];
    if (s.variant == 0 || v.combination || s.oneSeedForm || !s.complete || s.broke) continue;
    // Coarse graining stays out of the combinations for now: its d is scaled per case, and the
    // map's committed combinations were planned without it (adding a knob reorders them).
    if (v.dScale != 1.0) continue;
    // A knob that saves steps saves time anywhere; one that saves only run time (float lanes)
    // must save clearly, since run times scatter.
    const bool saves = s.speedupSphereSteps > 1.0 || s.speedupRun > cClearRunSaving;
    if (s.maxAbsErrorDeg > toleranceDeg || !saves) continue;
    const VariantStats*& slot = best[v.knobs.front()];
    if (slot == nullptr || s.sphereStepsPerEval < slot->sphereStepsPerEval ||
        (s.sphereStepsPerEval == slot->sphereStepsPerEval && s.RunSeconds() < slot->RunSeconds())) {
      slot = &s;
    }
  }
  std::vector<const VariantStats*> kept;
  for (const auto& [knob, s] : best) kept.push_back(s);
  // By the saving in sphere-steps, which does not depend on the machine or its load, so that a
  // rerun plans the same combinations; run time only breaks ties (float lanes save no steps).
  std::sort(kept.begin(), kept.end(), [](const VariantStats* a, const VariantStats* b) {
    return a->speedupSphereSteps != b->speedupSphereSteps ? a->speedupSphereSteps > b->speedupSphereSteps
                                                          : a->speedupRun > b->speedupRun;
  });
  std::vector<FidelityVariant> combos;
  std::vector<const FidelityVariant*> parts;
  for (const VariantStats* s : kept) {
    parts.push_back(&variants[s->variant]);
    if (parts.size() >= 2) combos.push_back(Combine(parts));
  }
  return combos;
}

}  // namespace

int RunFidelity(const FidelityOptions& given) {
  if (given.dMm.empty()) throw InputError("--d: no d values");
  if (given.seeds.empty()) throw InputError("--seeds: no seeds");
  if (!(given.toleranceDeg > 0.0)) throw InputError("--tolerance: must be > 0 deg, got " + FormatG(given.toleranceDeg, 6));
  // Parsed first: a scene of its own grain refuses repose.d with its own message (it has no d).
  const SceneFile reference = ParseBatchScene(given.scenePath, given.overrides);
  RejectBatchKeys(given.overrides, "fidelity map");
  if (!reference.repose) {
    throw InputError((given.scenePath.empty() ? std::string("scene") : given.scenePath) +
                     ": has no [repose] table; the fidelity map measures the repose test's angle");
  }
  FidelityOptions options = given;
  options.ownGrain = !reference.repose->grainSpheres.empty();
  CaseGroups(given.dMm, given.dGiven, options.ownGrain, given.scenePath);  // refuses --d beside an own grain
  if (options.ownGrain) options.dMm = {0.0};
  std::vector<FidelityVariant> variants = SelectVariants(SingleKnobVariants(reference), options.variants);
  std::vector<std::size_t> singles(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v) singles[v] = v;
  Planned plan;
  PlanVariants(options, variants, singles, reference, plan);  // every case's scene parsed: bad input fails here

  BatchRunner runner(options, "fidelity", /*failedRunsCount=*/true);
  FidelityFiles files(options, variants, plan.keys);
  BatchState state;
  const std::string what = std::to_string(variants.size()) + " variants x " +
                           (options.ownGrain ? std::string("own grain") : std::to_string(options.dMm.size()) + " d") +
                           " x " + std::to_string(options.seeds.size()) + " seeds";
  BatchOutcome outcome = runner.Run(plan.cases, what, files, state);

  if (outcome.stopSignal == 0 && options.combine) {
    const std::vector<VariantStats> stats = SummariseFidelity(variants, RunsOf(plan, state), options.dMm, options.seeds);
    const bool stage1Complete = std::all_of(stats.begin(), stats.end(), [](const VariantStats& s) { return s.complete; }) &&
                                state.Done() == plan.cases.size();
    const std::vector<FidelityVariant> combos =
        stage1Complete ? Combinations(variants, stats, options.toleranceDeg) : std::vector<FidelityVariant>{};
    if (!combos.empty()) {
      std::vector<std::size_t> added;
      for (const FidelityVariant& c : combos) {
        added.push_back(variants.size());
        variants.push_back(c);
      }
      PlanVariants(options, variants, added, reference, plan);
      files.SetKeys(plan.keys);
      const BatchOutcome second = runner.Run(plan.cases, what + ", then " + std::to_string(combos.size()) +
                                                            " combinations", files, state);
      outcome.stopSignal = second.stopSignal;
      outcome.finishedNow += second.finishedNow;
      outcome.failedNow += second.failedNow;
      outcome.writeFailed = outcome.writeFailed || second.writeFailed;
    }
  }

  SayLine(options.progress, runner.DoneLine(outcome, state));
  SayLine(options.progress, files.Headline(state));
  const std::string dir = options.outDir + "/";
  SayLine(options.progress, "wrote  " + dir + "fidelity.csv, " + dir + "fidelity.json, " + dir + "pareto.svg, " + dir +
                                "report.md");
  return runner.Finish(outcome, state);
}

}  // namespace repose
