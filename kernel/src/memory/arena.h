#pragma once
/// A bump allocator over one caller-provided block. The same layout code runs twice: once with
/// no block to measure the bytes (World::RequiredBytes), once to carve the block (World::Create),
/// so the two can never disagree. Nothing is ever freed; nothing allocates after Create.

#include <cstddef>
#include <cstdint>

#include "core/base.h"

namespace dem {

class Arena {
 public:
  /// A measuring arena: hands out null pointers and counts bytes.
  Arena() = default;
  /// A carving arena over [memory, memory + bytes).
  Arena(void* memory, std::size_t bytes) : mBase(static_cast<std::byte*>(memory)), mCapacity(bytes) {}

  /// `count` elements of T, 64-byte aligned, zero-filled; null while measuring.
  template <class T>
  T* Allocate(std::int64_t count) {
    return static_cast<T*>(AllocateBytes(static_cast<std::size_t>(count) * sizeof(T)));
  }

  void* AllocateBytes(std::size_t bytes);

  std::size_t Used() const { return mTop; }
  bool Measuring() const { return mBase == nullptr; }

 private:
  std::byte* mBase = nullptr;
  std::size_t mCapacity = 0;
  std::size_t mTop = 0;
};

}  // namespace dem
