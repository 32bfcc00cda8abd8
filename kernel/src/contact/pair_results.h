#pragma once
/// Per-pair contact results kept in rows instead of added onto the spheres, so that the pairs
/// across the work blocks can be computed on every thread: each thread computes a part of them
/// into rows (ComputePairResultsWide), then each block adds the rows onto its own spheres.
///
/// Why the bits are those of the serial pass: ScatterPairRows visits the pairs in list order and
/// adds each row onto its spheres with ApplyToSphere and rollSum +=, exactly the additions the
/// serial pass (RunScatter) makes, in the same order for every sphere; the rows hold the very
/// values that pass would have added.

#include <cstdint>

#include "memory/arena.h"
#include "simd/lane_math.h"
#include "store/particle_store.h"

namespace dem {

struct PairRows {
  std::int64_t capacity = 0;
  std::uint8_t* touching = nullptr;  ///< 1 where the pair was in range and the row holds its results
  double* forceX = nullptr;          ///< on the pair's sphere a (unit: N)
  double* forceY = nullptr;
  double* forceZ = nullptr;
  double* torqueAX = nullptr;        ///< on a about its centre (unit: N m)
  double* torqueAY = nullptr;
  double* torqueAZ = nullptr;
  double* torqueBX = nullptr;        ///< on b about its centre (unit: N m)
  double* torqueBY = nullptr;
  double* torqueBZ = nullptr;
  double* rollA = nullptr;           ///< rolling-friction sizes onto rollSum (rolling scenes only; unit: N m)
  double* rollB = nullptr;

  /// Row `p`'s results for sphere a (sign +1) and b; kRolling: rows laid out with rolling.
  template <bool kRolling>
  void Write(std::int64_t p, const V3<double>& force, const V3<double>& torqueA, const V3<double>& torqueB,
             double rollOfA, double rollOfB) {
    touching[p] = 1;
    forceX[p] = force.x, forceY[p] = force.y, forceZ[p] = force.z;
    torqueAX[p] = torqueA.x, torqueAY[p] = torqueA.y, torqueAZ[p] = torqueA.z;
    torqueBX[p] = torqueB.x, torqueBY[p] = torqueB.y, torqueBZ[p] = torqueB.z;
    if constexpr (kRolling) rollA[p] = rollOfA, rollB[p] = rollOfB;
  }
};

void LayoutPairRows(Arena& arena, std::int64_t pairs, bool rolling, PairRows& outRows);

/// Rows [begin, end) as rows of their own (offset pointers), for a segment of the pair list.
PairRows PairRowsSegment(const PairRows& rows, std::int64_t begin);

/// Adds the rows of pairs [0, count) onto those of their spheres whose slots lie in
/// [slotBegin, slotEnd), in pair order: a gets +force and torqueA, b gets -force and torqueB.
void ScatterPairRows(ParticleStore& ioStore, const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                     const PairRows& rows, std::int64_t slotBegin, std::int64_t slotEnd);

}  // namespace dem
