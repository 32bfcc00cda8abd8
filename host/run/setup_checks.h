#pragma once
/// Checks made on the built scene before the world exists (docs/stability.md): whether the step
/// resolves the fastest contact the scene can have, and whether the world fits in the machine's
/// memory. Each throws InputError naming the key, the limit and the value. The checks made when
/// the file is read (the Rayleigh step, initial overlaps) are in scene/scene_physics.cpp.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "dem/capacity.h"
#include "dem/scene_desc.h"
#include "scene/scene_file.h"

namespace repose {

/// Fewest steps a Hertz contact at the scene's fastest impact may take (why: setup_checks.cpp).
inline constexpr double cMinStepsPerContact = 4.0;
/// Deepest overlap of a contact, as a fraction of the smaller sphere radius, that a scene may
/// reach: the setup check refuses a scene whose fastest impact goes deeper, and the watchdog stops
/// a run whose contact does (why: watchdog.cpp).
inline constexpr double cMaxOverlapRatio = 0.5;

/// Speeds a scene can reach, from its start state alone: the bound the step check resolves and
/// the watchdog's speed ceiling is built on.
struct SceneSpeeds {
  double body = 0.0;    ///< fastest surface point of a body at the start, |v| + |omega| r (unit: m/s)
  double wall = 0.0;    ///< fastest wall motion (unit: m/s)
  double height = 0.0;  ///< from the lowest floor or sphere bottom to the highest sphere top, along gravity (unit: m)
  double fall = 0.0;    ///< sqrt(body^2 + 2 |g| height): a body's speed after falling the whole height (unit: m/s)
  double impact = 0.0;  ///< fall + max(body, wall): the fastest approach of two bodies or a body and a wall (unit: m/s)
};

SceneSpeeds EstimateSpeeds(const dem::SceneDesc& scene);

/// The step must resolve the Hertz contact time (Johnson 1985, t_c = 2.9432 delta_max / v) of every
/// material pair that can touch, at SceneSpeeds::impact, in at least cMinStepsPerContact steps.
/// Fails naming simulation.dt or simulation.dt_rayleigh_fraction.
void CheckContactResolution(const dem::SceneDesc& scene);

/// The Hertz overlap of every contact the scene can have, at SceneSpeeds::impact and bounded per
/// body (its mass on its smallest sphere), must stay within cMaxOverlapRatio of the smaller radius:
/// a deeper impact goes through in a few steps, between two of the watchdog's checks.
/// Fails naming the softer material's shear modulus and the E* the pair needs.
void CheckContactDepth(const dem::SceneDesc& scene);

/// Both contact checks, step first: what `repose run` makes before the first step.
void CheckContacts(const dem::SceneDesc& scene);

/// Bytes the machine can still give this process: MemAvailable of /proc/meminfo, else the free
/// physical pages; empty when neither can be read.
std::optional<std::uint64_t> AvailableMemoryBytes();

/// Fails naming `key` when the world's block for `capacity` plus `hostBytes` (the scene description
/// and the fill) exceed the available memory.
void CheckMemory(const dem::SceneDesc& scene, const dem::Capacity& capacity, std::uint64_t hostBytes,
                 const std::string& key);

/// The memory check of a repose scene from its grain count, before the fill makes the grains.
void CheckReposeMemory(const SceneFile& file);

}  // namespace repose
