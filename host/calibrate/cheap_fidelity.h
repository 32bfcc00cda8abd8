#pragma once
/// The cheap setting of a calibration's early runs, as --fidelity names it (a fidelity map's pick,
/// a ladder variant, or none), and the fidelity map's scatter of one run at the scene's own
/// settings, which the search takes as a prior.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/calibrate_options.h"
#include "scene/scene_file.h"
#include "stats/response_fit.h"

namespace repose {

/// The cheap setting of the early runs, as resolved from --fidelity.
struct CheapFidelity {
  std::string name;                  ///< "G3e6+dt0.4", "reference x1"
  std::vector<std::string> sets;     ///< its --set overrides
  std::vector<std::uint64_t> seeds;  ///< the seeds it runs (a prefix of --seeds)
  std::string source;                ///< where it came from: "the fidelity map docs/.../fidelity.json"
  double dScale = 1.0;               ///< coarse graining: its runs take repose.d x dScale too
};

/// The cheap setting --fidelity names, or none (--fidelity none, no map, or the scene's own
/// settings at every seed). Throws InputError for a map without a pick or an unknown variant.
std::optional<CheapFidelity> ResolveFidelity(const CalibrateOptions& o, const SceneFile& reference);

/// The cheap setting's keys must suit this scene (InputError names the one that does not); says
/// where the early runs go.
void CheckCheap(const CalibrateOptions& o, const CheapFidelity& cheap);

/// The fidelity map's scatter of one run at the scene's own settings, as a prior, where the map
/// ran this very scene (its overrides but d) at this d: the reference's sd at that d with its
/// degrees of freedom. None when the parameter is d itself, or the map is elsewhere.
ScatterPrior MapScatter(const CalibrateOptions& o, const SceneFile& reference);

}  // namespace repose
