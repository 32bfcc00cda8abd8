#pragma once
/// The volume the kernel gives a body of these spheres (docs/design.md section 3), for a caller
/// that weighs its grains before it builds a scene (the repose fill counts grains by mass).

#include <vector>

#include "dem/scene_desc.h"

namespace dem {

/// Volume of the union of `spheres` (overlaps counted once): a body of these spheres weighs its
/// material's density times this in the kernel. (unit: m^3)
double UnionVolume(const std::vector<ClumpSphere>& spheres);

}  // namespace dem
