#pragma once
/// The pair pass's sums of each sphere in one 64-byte row: force x, y, z, torque x, y, z, rollSum
/// and an unused eighth. Adding a contact onto its second sphere then moves one cache line with
/// one vector add, where the store's seven arrays take seven lines and seven scalar adds: that
/// scatter, and the stack round trip of every lane's values before it, were a third of the pass.
///
/// Why the bits are the store's: the rows start as the store's sums would (ResetSphereSums, or
/// restarted by whatever took the last step's: KickFromSums, GatherClumpForces), every addition is
/// the one RunScatter makes (the same IEEE add of the same two doubles, element by element, in
/// the same order for each sphere), and the rows are copied out before anything else reads them.

#include <cstdint>

#include "dem/vec3.h"
#include "memory/arena.h"
#include "store/particle_store.h"

namespace dem {

/// Doubles per row.
inline constexpr int cSumsRow = 8;

struct SphereSums {
  std::int64_t capacity = 0;  ///< spheres
  double* rows = nullptr;     ///< row of slot i at rows + cSumsRow * i (64-byte aligned)
};

void LayoutSphereSums(Arena& arena, std::int64_t spheres, SphereSums& outSums);

/// The rows of spheres [begin, end) from the store's force, torque and, when the pass sums
/// rolling sizes (ContactFeatures::SumsRolling), rollSum (the seventh element; else zero).
void LoadSphereSums(const ParticleStore& store, bool rolling, std::int64_t begin, std::int64_t end,
                    SphereSums& ioSums);

/// The rows of spheres [begin, end) as each step's sums start: force m g (ResetForces' products),
/// torque and rollSum zero. Starting the rows afresh spares the store's sums a reset and a copy.
void ResetSphereSums(const ParticleStore& store, const Vec3& gravity, std::int64_t begin, std::int64_t end,
                     SphereSums& outSums);

/// The store's force, torque and (rolling) rollSum of spheres [begin, end) from their rows.
void StoreSphereSums(const SphereSums& sums, bool rolling, std::int64_t begin, std::int64_t end,
                     ParticleStore& ioStore);

}  // namespace dem
