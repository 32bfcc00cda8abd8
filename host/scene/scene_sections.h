#pragma once
/// Host-internal: the converters for each part of a scene table, called by ParseSceneText in order
/// (materials first, so the others can name them). Each throws InputError naming the key at fault.

#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "scene/scene_file.h"

namespace repose::detail {

/// Index of the material called `name`, or fails with `<path>: unknown material "<name>"`.
int MaterialIndex(const dem::SceneDesc& scene, std::string_view name, const std::string& path);

/// [materials.NAME] tables; sorted by name (TOML tables are unordered; this makes indices stable).
void ReadMaterials(const toml::table* materials, dem::SceneDesc& outScene);

/// [[interactions]]: one entry per pair; a pair given twice is an error.
void ReadInteractions(const toml::array* interactions, dem::SceneDesc& outScene);

/// [[bodies]]: single spheres and clumps.
void ReadBodies(const toml::array* bodies, dem::SceneDesc& outScene);

/// [[walls]]: planes and cylinders, optionally moving.
void ReadWalls(const toml::array* walls, dem::SceneDesc& outScene);

/// [repose]: the paper's test settings, with the paper's defaults.
ReposeSettings ReadRepose(const toml::table& repose, const dem::SceneDesc& scene);

/// Every pair of materials that can touch (body-body, body-wall, and the repose grain with its
/// floor, tube and itself) needs an interaction; fails naming the first pair that has none.
void CheckInteractionCoverage(const SceneFile& file);

}  // namespace repose::detail
