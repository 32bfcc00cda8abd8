#pragma once
/// Carries the pairs' tangential history over a neighbour rebuild.
///
/// History belongs to the pair of spheres, not to a place in the list: before a rebuild the
/// non-zero history is saved, bucketed by the lower of the pair's two slots *after* the rebuild
/// (the re-sort's permutation applied), in the orientation "lower slot is i" (the displacement
/// flips sign with the pair's orientation); after the new pairs are found each looks for its
/// partner in its lower sphere's bucket. The new list runs sphere by sphere, so the lookups walk
/// the buckets almost in order (a hash table under the spheres' ids would jump across a table
/// twice the list's size; the values are the same either way: a sign flip is exact).
/// The result does not depend on where a pair sits in either list.
///
/// Saving runs in parts (threads) if wanted: each part counts and carries a stretch of the old
/// list, with a cursor array of its own, and within each bucket the parts' entries follow one
/// another in list order, as one part would leave them.
///
/// Scratch of one rebuild: nothing in it outlives RebuildNeighbours, so it lies past the
/// checkpoint's state range.

#include <cstdint>

#include "contact/pair_list.h"
#include "memory/arena.h"

namespace dem {

struct HistoryCarry {
  std::int64_t sphereCapacity = 0;
  std::int64_t pairCapacity = 0;
  int parts = 1;                    ///< how many parts may save at once
  bool permuted = false;            ///< whether this save crosses a re-sort (newSlot holds it)
  std::int32_t* start = nullptr;    ///< [spheres + 1] bucket of new slot k: [start[k], start[k + 1])
  std::int32_t* cursor = nullptr;   ///< [parts x spheres] per part: its count, then fill position, per bucket
  std::int32_t* newSlot = nullptr;  ///< [spheres] old slot -> new slot, while saving across a re-sort
  std::int32_t* partner = nullptr;  ///< [pairs] the higher new slot of each saved pair
  double* x = nullptr;              ///< [pairs] the history, oriented lower slot -> higher (unit: m)
  double* y = nullptr;
  double* z = nullptr;
};

void LayoutHistoryCarry(Arena& arena, std::int64_t spheres, std::int64_t pairs, int parts, HistoryCarry& outCarry);

/// Saves the non-zero history of `pairs` (slots below sphereCount) into the buckets. `order` is
/// the re-sort about to be applied (new slot k takes old slot order[k]), or nullptr when the
/// slots stay. The four steps below in one part.
void SaveHistory(const PairList& pairs, const std::int32_t* order, std::int64_t sphereCount, HistoryCarry& ioCarry);

/// SaveHistory in parts: first the slot map...
void BeginSaveHistory(const std::int32_t* order, std::int64_t sphereCount, HistoryCarry& ioCarry);
/// ... then each part counts its stretch [begin, end) of the list (parts at the same time) ...
void CountHistoryPart(const PairList& pairs, std::int64_t begin, std::int64_t end, std::int64_t sphereCount, int part,
                      HistoryCarry& ioCarry);
/// ... the buckets are laid out (one thread) ...
void PlaceHistoryBuckets(std::int64_t sphereCount, HistoryCarry& ioCarry);
/// ... and each part carries its stretch (parts at the same time; the same stretches, in list order).
void CarryHistoryPart(const PairList& pairs, std::int64_t begin, std::int64_t end, int part, HistoryCarry& ioCarry);

/// Gives every pair of `ioPairs` (a whole list or a segment of one, in the new slots) the
/// history saved for its two spheres, or zero.
void RestoreHistory(PairList& ioPairs, const HistoryCarry& carry);

}  // namespace dem
