#include "contact/pair_list.h"

#include <cstring>

#include "core/base.h"

namespace dem {

void LayoutPairList(Arena& arena, std::int64_t pairs, bool recordContacts, PairList& outList) {
  outList.capacity = pairs;
  outList.a = arena.Allocate<std::int32_t>(pairs);
  outList.b = arena.Allocate<std::int32_t>(pairs);
  outList.histX = arena.Allocate<double>(pairs);
  outList.histY = arena.Allocate<double>(pairs);
  outList.histZ = arena.Allocate<double>(pairs);
  if (recordContacts) {
    outList.overlap = arena.Allocate<double>(pairs);
    outList.normalForce = arena.Allocate<double>(pairs);
    outList.tangentialForce = arena.Allocate<double>(pairs);
  }
  outList.scratchA = arena.Allocate<std::int32_t>(pairs);
  outList.scratchB = arena.Allocate<std::int32_t>(pairs);
}

namespace {

/// The segment of the pair (i, j): the block holding both slots, or `blocks` for a pair across.
inline int SegmentOf(std::int32_t i, std::int32_t j, const std::int64_t* blockBegin, int blocks) {
  const auto blockOf = [&](std::int32_t slot) {
    int k = 0;
    while (k + 1 < blocks && slot >= blockBegin[k + 1]) ++k;
    return k;
  };
  const int ki = blockOf(i), kj = blockOf(j);
  return ki == kj ? ki : blocks;
}

}  // namespace

void CountPairSegments(const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                       const std::int64_t* blockBegin, int blocks, std::int64_t* ioCount) {
  for (std::int64_t p = 0; p < count; ++p) ++ioCount[SegmentOf(a[p], b[p], blockBegin, blocks)];
}

void CopyPairsToSegments(const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                         const std::int64_t* blockBegin, int blocks, std::int64_t* ioAt, std::int32_t* outA,
                         std::int32_t* outB) {
  for (std::int64_t p = 0; p < count; ++p) {
    const std::int64_t to = ioAt[SegmentOf(a[p], b[p], blockBegin, blocks)]++;
    outA[to] = a[p];
    outB[to] = b[p];
  }
}

void PartitionPairs(PairList& ioList, const std::int64_t* blockBegin, int blocks, std::int64_t* outSegmentEnd) {
  PairList& l = ioList;
  std::int64_t fill[16 + 1] = {};
  DEM_ASSERT(blocks <= 16);
  CountPairSegments(l.a, l.b, l.count, blockBegin, blocks, fill);
  std::int64_t at = 0;
  for (int k = 0; k <= blocks; ++k) {
    const std::int64_t size = fill[k];
    fill[k] = at;
    at += size;
    outSegmentEnd[k] = at;
  }
  CopyPairsToSegments(l.a, l.b, l.count, blockBegin, blocks, fill, l.scratchA, l.scratchB);
  std::memcpy(l.a, l.scratchA, static_cast<std::size_t>(l.count) * sizeof(std::int32_t));
  std::memcpy(l.b, l.scratchB, static_cast<std::size_t>(l.count) * sizeof(std::int32_t));
}

PairList PairSegment(const PairList& list, std::int64_t begin, std::int64_t end) {
  PairList view = list;
  view.count = end - begin;
  view.capacity = end - begin;
  view.a = list.a + begin;
  view.b = list.b + begin;
  view.histX = list.histX + begin;
  view.histY = list.histY + begin;
  view.histZ = list.histZ + begin;
  if (list.overlap != nullptr) {
    view.overlap = list.overlap + begin;
    view.normalForce = list.normalForce + begin;
    view.tangentialForce = list.tangentialForce + begin;
  }
  return view;
}

}  // namespace dem
