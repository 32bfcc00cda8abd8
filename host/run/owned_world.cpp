#include "run/owned_world.h"

#include <new>

#include "common/input_error.h"

namespace repose {

WorldPtr CreateWorld(const dem::SceneDesc& scene, const dem::Capacity& capacity) {
  const std::size_t bytes = dem::World::RequiredBytes(scene, capacity);
  // aligned_alloc wants a size that is a multiple of the alignment.
  const std::size_t rounded = (bytes + dem::World::cAlignment - 1) / dem::World::cAlignment * dem::World::cAlignment;
  void* block = std::aligned_alloc(dem::World::cAlignment, rounded);
  if (block == nullptr) throw std::bad_alloc();
  try {
    return WorldPtr(dem::World::Create(scene, capacity, block, rounded), WorldDeleter{block});
  } catch (const dem::SceneError& error) {
    std::free(block);
    throw InputError(error.what());
  } catch (...) {
    std::free(block);
    throw;
  }
}

}  // namespace repose
