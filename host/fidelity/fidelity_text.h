#pragma once
/// The fidelity map's words and figures as its files write them (fidelity_outputs.h).

#include <string>
#include <vector>

#include "fidelity/fidelity.h"
#include "fidelity/fidelity_stats.h"

namespace repose {

/// `items` joined by `sep`.
std::string Joined(const std::vector<std::string>& items, const char* sep);

/// The `repose run` command of variant `v` (with the user's scene and overrides).
std::string RunCommand(const FidelityOptions& options, const FidelityVariant& v);

/// "d = 3.8 mm", or "the own grain" for a scene of its own grain (the map's one group).
std::string GroupText(const FidelityOptions& options, double dMm);

/// "0.42" for a finite bound, "none" when no seed scatter was measured (one seed).
std::string BoundText(double bound);

/// A point's error, its standard error and bound, as the table shows it.
std::string ErrorText(const FidelityPoint& p, bool oneSeedForm, bool reference);

}  // namespace repose
