#pragma once
/// A world in its own block: the one place host code allocates a world (the run loop, the
/// stability map and the guards' fuzz target all build theirs here).

#include <cstdlib>
#include <memory>

#include "dem/capacity.h"
#include "dem/scene_desc.h"
#include "dem/world.h"

namespace repose {

/// Owns the world and its block: destroys the world in place, then frees the block.
struct WorldDeleter {
  void* block = nullptr;
  void operator()(dem::World* world) const {
    world->~World();
    std::free(block);
  }
};
using WorldPtr = std::unique_ptr<dem::World, WorldDeleter>;

/// Builds the world for `scene` in a block sized for `capacity`. Throws InputError for a scene the
/// kernel rejects (its SceneError's message), std::bad_alloc when the block cannot be had.
WorldPtr CreateWorld(const dem::SceneDesc& scene, const dem::Capacity& capacity);

}  // namespace repose
