#pragma once
/// Host-internal: the converters for each part of a scene table, called by ParseSceneText in order
/// (materials first, so the others can name them). Each throws InputError naming the key at fault.

#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "scene/scene_file.h"
#include "scene/toml_reader.h"

namespace repose::detail {

/// Index of the material called `name`, or fails with `<path>: unknown material "<name>"`.
int MaterialIndex(const dem::SceneDesc& scene, std::string_view name, const std::string& path);

/// [materials.NAME] tables; sorted by name (TOML tables are unordered; this makes indices stable).
void ReadMaterials(const toml::table* materials, dem::SceneDesc& outScene);

/// [[interactions]]: one entry per pair; a pair given twice is an error.
void ReadInteractions(const toml::array* interactions, dem::SceneDesc& outScene);

/// [[bodies]]: single spheres and clumps.
void ReadBodies(const toml::array* bodies, dem::SceneDesc& outScene);

/// The spheres of a clump, `[[x, y, z, r], ...]` at `path`: at least one, each radius > 0.
std::vector<dem::ClumpSphere> ReadClumpSpheres(const toml::array& spheres, const std::string& path);

/// [[walls]]: planes and cylinders, optionally moving.
void ReadWalls(const toml::array* walls, dem::SceneDesc& outScene);

/// [repose.grain] (the grain's spheres, refusing repose.d and repose.sphere_radius beside them) and
/// [repose.size] (the size distribution) of the [repose] table `reader` reads.
void ReadGrainShape(TableReader& reader, ReposeSettings& ioSettings);
void ReadGrainSizes(TableReader& reader, ReposeSettings& ioSettings);

/// [repose]: the paper's test settings, with the paper's defaults.
ReposeSettings ReadRepose(const toml::table& repose, const dem::SceneDesc& scene);

/// Overlap of two bodies at the start above which a scene is refused, as a fraction of the smaller
/// sphere radius (scene_physics.cpp says why).
inline constexpr double cMaxInitialOverlapRatio = 0.01;

/// The physics a scene asks for, checked before any step (docs/stability.md): an explicit
/// simulation.dt above the Rayleigh step of the grain material, and [[bodies]] (or bodies and
/// plane walls) that start overlapping by more than cMaxInitialOverlapRatio of the smaller radius
/// unless simulation.allow_initial_overlap. Fails naming the key, the limit and the value.
void CheckScenePhysics(const SceneFile& file);

/// Every pair of materials that can touch (body-body, body-wall, and the repose grain with its
/// floor, tube and itself) needs an interaction; fails naming the first pair that has none.
void CheckInteractionCoverage(const SceneFile& file);

}  // namespace repose::detail
