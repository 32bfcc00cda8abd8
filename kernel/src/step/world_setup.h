#pragma once
/// A world's setup (World::Create): its arrays carved, its bodies copied in, its steps' stages
/// chosen and its first neighbour list and forces built.

#include "dem/capacity.h"
#include "dem/scene_desc.h"
#include "dem/step_status.h"
#include "memory/arena.h"

namespace dem {

class WorldImpl;

/// Carves every array of `world` for this scene and capacity (a measuring arena only counts).
void LayoutWorld(WorldImpl& world, Arena& arena, const SceneDesc& scene, const Capacity& cap);

/// Copies the bodies into the stores, chooses the stages of the steps (PlanSteps) and builds the
/// first neighbour list and forces.
StepStatus InitialiseWorld(WorldImpl& world, const SceneDesc& scene);

}  // namespace dem
