#pragma once
/// Fixed capacities of a world. Everything the kernel stores is sized from these once, in
/// World::Create; a step that would need more stops with a StepStatus bit naming the field.

#include <cstdint>

namespace dem {

struct SceneDesc;

struct Capacity {
  std::int64_t maxSpheres = 0;  ///< component spheres (a single-sphere body is one)
  std::int64_t maxBodies = 0;   ///< rigid bodies
  std::int64_t maxWalls = 0;    ///< planes and cylinders
  std::int64_t maxPairs = 0;    ///< sphere-sphere pairs within cutoff (contacts + skin)
  std::int64_t maxCells = 0;    ///< occupied cells of the cell list
};

/// High-water marks since Create, to size a Capacity.
struct PeakUsage {
  std::int64_t pairs = 0;
  std::int64_t cells = 0;
};

/// A capacity that fits the scene: exact counts for spheres, bodies and walls; for pairs and cells
/// a bound for a dense random packing with the scene's skin (pairsPerSphere each).
Capacity CapacityForScene(const SceneDesc& scene, double pairsPerSphere = 8.0);

/// The same capacity from the counts alone, for sizing a scene before its bodies exist (the host
/// checks a large fill against the machine's memory before making it).
Capacity CapacityForCounts(std::int64_t spheres, std::int64_t bodies, std::int64_t walls, double pairsPerSphere = 8.0);

}  // namespace dem
