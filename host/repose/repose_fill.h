#pragma once
/// The fill of the repose test: grains placed at random, without overlaps, at rest, inside the
/// tube (docs/design.md section 4), by random sequential addition: each grain gets a uniform random
/// position and a uniform random orientation and is kept if it overlaps nothing placed before.
/// A cell grid makes each try O(1), so 20,000+ grains take well under a second. The paper's mass
/// fills about 22% of the tube, below where random sequential addition stalls (about 38% for spheres).

#include <cstdint>
#include <vector>

#include "dem/scene_desc.h"

namespace repose {

/// One grain shape: its spheres in the body frame (a single sphere: one at the origin) and the
/// volume of their union (unit: m^3), as the kernel weighs it.
struct GrainShape {
  std::vector<dem::ClumpSphere> spheres;
  double volume = 0.0;
};

/// The paper's grain: two spheres of radius r with centres d apart along the body x axis, or one
/// sphere when d = 0.
GrainShape TwoSphereGrain(double radius, double d);

struct FillRegion {
  double radius = 0.0;     ///< inner radius of the tube (unit: m)
  double height = 0.0;     ///< fill up to this height above the floor y = 0 (unit: m)
  double clearance = 0.0;  ///< kept free between grains and from the walls (unit: m)
};

/// One grain of `shapes[order[k]]` for each k, placed in that order, in the region, as bodies of
/// `material`. When random insertion stalls
/// (small tubes, long grains), the rest are placed in a virtual column above the tube's top, a tube
/// height at a time, and fall in while the tube settles. Throws repose::InputError (naming
/// repose.total_mass) when the grains could not sit in the tube even settled, or when the column
/// stalls too.
std::vector<dem::BodyDesc> FillCylinder(const std::vector<GrainShape>& shapes, const std::vector<std::int32_t>& order,
                                        const FillRegion& region, int material, std::uint64_t seed);

/// `count` grains of one shape: the same fill as the call above with every grain of that shape.
std::vector<dem::BodyDesc> FillCylinder(const GrainShape& shape, std::int64_t count, const FillRegion& region,
                                        int material, std::uint64_t seed);

}  // namespace repose
