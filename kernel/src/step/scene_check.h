#pragma once
/// Validation of a SceneDesc against what the kernel can build; throws SceneError naming the field.

#include "dem/capacity.h"
#include "dem/scene_desc.h"

namespace dem {

void CheckScene(const SceneDesc& scene, const Capacity& cap);

}  // namespace dem
