#pragma once
/// The fidelity map's files in DIR, all rewritten (atomically) after every case:
///   fidelity.csv   one row per finished run (variant, knobs, d, seed, angle, wall s, CPU s, sphere-steps, steps)
///   fidelity.json  the pick (the cheapest variant whose 95% prediction bound is within the
///                  tolerance at every d, fidelity_stats.h) as --set overrides, its speed-ups and
///                  its bias, standard error and bound at each d; the front; every variant
///   pareto.svg     the bound against run time (CPU s of one-thread runs, log axis), a marker per
///                  variant, the front drawn
///   report.md      the answer first, then the table, the front and what is still missing

#include <string>
#include <vector>

#include "batch/batch_runner.h"
#include "fidelity/fidelity.h"
#include "fidelity/fidelity_stats.h"

namespace repose {

class FidelityFiles final : public BatchReport {
 public:
  FidelityFiles(const FidelityOptions& options, const std::vector<FidelityVariant>& variants,
                std::vector<FidelityCaseKey> keys);

  /// The keys of a plan that has grown (stage 2).
  void SetKeys(std::vector<FidelityCaseKey> keys) { mKeys = std::move(keys); }

  void Write(const BatchState& state) override;

  /// The answer in one line: the pick and its speed-up, or why there is none yet.
  std::string Headline(const BatchState& state) const;

 private:
  std::vector<FidelityRun> Runs(const BatchState& state) const;

  const FidelityOptions& mOptions;
  const std::vector<FidelityVariant>& mVariants;
  std::vector<FidelityCaseKey> mKeys;
  std::string mMachine;
};

/// fidelity.csv text of `runs`.
std::string FidelityCsvText(const std::vector<FidelityVariant>& variants, const std::vector<FidelityRun>& runs);

}  // namespace repose
