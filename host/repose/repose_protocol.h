#pragma once
/// The paper's repose test (docs/design.md section 4): fill the tube, settle, lift it, measure the pile.
/// The run loop (run_scene.cpp) calls these two hooks for a scene with a [repose] section.

#include <cstdint>
#include <vector>

#include "dem/scene_desc.h"
#include "dem/world.h"
#include "repose/pile_measure.h"
#include "repose/repose_angle.h"
#include "scene/scene_file.h"

namespace repose {

/// Grains the fill makes: repose.count, or repose.total_mass (x scale^3) over one grain's mass.
std::int64_t ReposeGrainCount(const SceneFile& file);

/// The world of the test: the file's materials, interactions and extra walls, plus the seeded fill
/// of grains, the floor and the tube lifting from settle_time. Throws InputError.
dem::SceneDesc BuildReposeScene(const SceneFile& file);

/// The fill in the tube in the world's state at settle_time (the tube not yet lifted).
FillMeasure MeasureFillInTube(const dem::World& world, const ReposeSettings& settings);

/// The front radius R_f (repose/front_spread.h) of the world's grains (unit: m).
double MeasureFrontRadius(const dem::World& world);

/// The pile as MeasurePile saw it: what pile.svg draws.
struct MeasuredPile {
  std::vector<PileSphere> spheres;   ///< every sphere of the final state
  std::vector<std::uint8_t> inPile;  ///< one flag per sphere: in the pile, not a stray
  PileAngles angles;                 ///< at the scene's pile_gap_ratio
};

/// The angle and extent of the pile in the world's final state; with `outPile`, what it measured
/// them on.
PileMeasure MeasurePile(const dem::World& world, const ReposeSettings& settings, MeasuredPile* outPile = nullptr);

}  // namespace repose
