#include "memory/arena.h"

#include <cstring>

namespace dem {

void* Arena::AllocateBytes(std::size_t bytes) {
  const std::size_t start = (mTop + cArenaAlignment - 1) / cArenaAlignment * cArenaAlignment;
  const std::size_t padded = (bytes + cArenaAlignment - 1) / cArenaAlignment * cArenaAlignment;
  mTop = start + padded;
  if (mBase == nullptr) return nullptr;
  // Create checks the block against the measured size first, so running out here is a kernel bug.
  DEM_ASSERT(mTop <= mCapacity);
  std::memset(mBase + start, 0, padded);
  return mBase + start;
}

}  // namespace dem
