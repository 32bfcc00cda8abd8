#pragma once
/// The neighbour pairs of the current cell-list build and their tangential history.
///
/// History belongs to the pair of stable sphere ids, not to slots: before a rebuild the live
/// history is saved in a hash table under the key (lower id, higher id), stored in the
/// orientation "lower id is i" (the displacement flips sign with the pair's orientation); after
/// the new pairs are found each looks its key up. So history survives re-sorting the store and
/// rebuilding the list, and the result does not depend on where a pair sits in either list.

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

  /// Scratch for reordering the pair list (PartitionPairs).
  std::int32_t* scratchA = nullptr;
  std::int32_t* scratchB = nullptr;

  /// Open-addressing table for carrying history over a rebuild (power-of-two capacity).
  std::int64_t tableCapacity = 0;
  std::int64_t tableSize = 0;  ///< slots in use by the current carry
  std::uint64_t* tableKey = nullptr;
  double* tableX = nullptr;
  double* tableY = nullptr;
  double* tableZ = nullptr;
};

void LayoutPairList(Arena& arena, std::int64_t pairs, bool recordContacts, PairList& outList);

/// Saves the non-zero history of the current pairs under their id keys (call before re-sorting).
void SaveHistory(PairList& ioList, const std::int32_t* ids);

/// Reorders the pairs, keeping their relative order, into `blocks` segments of pairs whose two
/// slots lie in the same block [blockBegin[k], blockBegin[k + 1]), followed by the pairs across
/// blocks; outSegmentEnd[k] is the end of segment k, outSegmentEnd[blocks] = count. Pairs of
/// different blocks touch different spheres, so their segments can run at the same time.
void PartitionPairs(PairList& ioList, const std::int64_t* blockBegin, int blocks, std::int64_t* outSegmentEnd);

/// The pairs [begin, end) as a list of their own (same arrays, offset pointers).
PairList PairSegment(const PairList& list, std::int64_t begin, std::int64_t end);

/// Gives every current pair the history saved for its ids, or zero (call after FindPairs).
void RestoreHistory(PairList& ioList, const std::int32_t* ids);

}  // namespace dem
