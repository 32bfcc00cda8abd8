#pragma once
/// The grains of a repose fill (docs/repose-test.md, "The grain and its sizes"): one shape per size
/// class of repose.size, each the grain template scaled, with its volume computed once for the
/// template; how many grains of each the mass or count asks for; and the order the fill places them.

#include <cstdint>
#include <vector>

#include "repose/repose_fill.h"
#include "scene/scene_file.h"

namespace repose {

struct GrainMix {
  std::vector<GrainShape> shapes;    ///< one per size class, ascending in size
  std::vector<std::int64_t> counts;  ///< grains of each shape
  std::int64_t Total() const;
};

/// The fill's grains: repose.count split over the classes, or for repose.total_mass (x scale^3)
/// as many of each as its share of the mass (sieve classes) or of the number (the others) gives.
/// Every share is rounded by largest remainder, so the counts sum to the total asked for.
GrainMix ReposeGrainMix(const SceneFile& file);

/// The shape of each grain in the order the fill places it: every class mixed by a seeded shuffle
/// (one class: its grains in order, no draw, so a one-size fill is that of FillCylinder alone).
std::vector<std::int32_t> PlacementOrder(const GrainMix& mix, std::uint64_t seed);

}  // namespace repose
