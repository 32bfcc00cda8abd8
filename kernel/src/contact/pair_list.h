#pragma once
/// The neighbour pairs of the current cell-list build and their tangential history (carried
/// over a rebuild by history_carry.h).

#include <cstdint>

#include "memory/arena.h"

namespace dem {

struct PairList {
  std::int64_t count = 0;
  std::int64_t capacity = 0;
  std::int32_t* a = nullptr;  ///< store slot of body i
  std::int32_t* b = nullptr;  ///< store slot of body j
  double* histX = nullptr;    ///< tangential displacement delta_t (unit: m)
  double* histY = nullptr;
  double* histZ = nullptr;
  /// Last contact diagnostics (recordContacts only).
  double* overlap = nullptr;
  double* normalForce = nullptr;
  double* tangentialForce = nullptr;

  /// Scratch for reordering the pair list (PartitionPairs) and for a search in parts.
  std::int32_t* scratchA = nullptr;
  std::int32_t* scratchB = nullptr;
};

void LayoutPairList(Arena& arena, std::int64_t pairs, bool recordContacts, PairList& outList);

/// Reorders the pairs, keeping their relative order, into `blocks` segments of pairs whose two
/// slots lie in the same block [blockBegin[k], blockBegin[k + 1]), followed by the pairs across
/// blocks; outSegmentEnd[k] is the end of segment k, outSegmentEnd[blocks] = count. Pairs of
/// different blocks touch different spheres, so their segments can run at the same time.
void PartitionPairs(PairList& ioList, const std::int64_t* blockBegin, int blocks, std::int64_t* outSegmentEnd);

/// PartitionPairs in pieces, for a list found in parts (one per thread): the segment sizes of
/// the pairs (a, b)[0 .. count) added onto ioCount[0 .. blocks], and the pairs copied to
/// (outA, outB)[ioAt[segment]++], keeping their order within each segment.
void CountPairSegments(const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                       const std::int64_t* blockBegin, int blocks, std::int64_t* ioCount);
void CopyPairsToSegments(const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                         const std::int64_t* blockBegin, int blocks, std::int64_t* ioAt, std::int32_t* outA,
                         std::int32_t* outB);

/// The pairs [begin, end) as a list of their own (same arrays, offset pointers).
PairList PairSegment(const PairList& list, std::int64_t begin, std::int64_t end);

}  // namespace dem
