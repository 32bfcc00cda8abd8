#include "contact/pair_list.h"

#include <cstring>

#include "core/base.h"

namespace dem {

namespace {

constexpr std::uint64_t cEmpty = ~std::uint64_t{0};

/// Canonical key of a pair and whether (a, b) is the reverse of the canonical orientation.
inline std::uint64_t PairKey(std::int32_t idA, std::int32_t idB, bool& outFlipped) {
  outFlipped = idA > idB;
  const auto lo = static_cast<std::uint64_t>(outFlipped ? idB : idA);
  const auto hi = static_cast<std::uint64_t>(outFlipped ? idA : idB);
  return lo << 32 | hi;
}

inline std::uint64_t Slot(std::uint64_t key, std::int64_t size) {
  // Fibonacci hashing; size is a power of two.
  return (key * 0x9E3779B97F4A7C15ull) >> 17 & static_cast<std::uint64_t>(size - 1);
}

}  // namespace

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
  std::int64_t table = 16;
  while (table < 2 * pairs) table *= 2;
  outList.tableCapacity = table;
  outList.tableKey = arena.Allocate<std::uint64_t>(table);
  outList.tableX = arena.Allocate<double>(table);
  outList.tableY = arena.Allocate<double>(table);
  outList.tableZ = arena.Allocate<double>(table);
}

void SaveHistory(PairList& ioList, const std::int32_t* ids) {
  PairList& l = ioList;
  std::int64_t live = 0;
  for (std::int64_t p = 0; p < l.count; ++p)
    live += (l.histX[p] != 0.0) | (l.histY[p] != 0.0) | (l.histZ[p] != 0.0);
  std::int64_t size = 16;
  while (size < 2 * live) size *= 2;
  l.tableSize = size;
  std::memset(l.tableKey, 0xff, static_cast<std::size_t>(size) * sizeof(std::uint64_t));
  if (live == 0) return;
  for (std::int64_t p = 0; p < l.count; ++p) {
    if (l.histX[p] == 0.0 && l.histY[p] == 0.0 && l.histZ[p] == 0.0) continue;
    bool flipped = false;
    const std::uint64_t key = PairKey(ids[l.a[p]], ids[l.b[p]], flipped);
    std::uint64_t s = Slot(key, size);
    while (l.tableKey[s] != cEmpty) s = (s + 1) & static_cast<std::uint64_t>(size - 1);
    const double sign = flipped ? -1.0 : 1.0;
    l.tableKey[s] = key;
    l.tableX[s] = sign * l.histX[p];
    l.tableY[s] = sign * l.histY[p];
    l.tableZ[s] = sign * l.histZ[p];
  }
}

void RestoreHistory(PairList& ioList, const std::int32_t* ids) {
  PairList& l = ioList;
  const std::int64_t size = l.tableSize;
  for (std::int64_t p = 0; p < l.count; ++p) {
    l.histX[p] = l.histY[p] = l.histZ[p] = 0.0;
    bool flipped = false;
    const std::uint64_t key = PairKey(ids[l.a[p]], ids[l.b[p]], flipped);
    for (std::uint64_t s = Slot(key, size); l.tableKey[s] != cEmpty;
         s = (s + 1) & static_cast<std::uint64_t>(size - 1)) {
      if (l.tableKey[s] != key) continue;
      const double sign = flipped ? -1.0 : 1.0;
      l.histX[p] = sign * l.tableX[s];
      l.histY[p] = sign * l.tableY[s];
      l.histZ[p] = sign * l.tableZ[s];
      break;
    }
  }
}

void PartitionPairs(PairList& ioList, const std::int64_t* blockBegin, int blocks, std::int64_t* outSegmentEnd) {
  PairList& l = ioList;
  auto blockOf = [&](std::int32_t slot) {
    int k = 0;
    while (k + 1 < blocks && slot >= blockBegin[k + 1]) ++k;
    return k;
  };
  auto segmentOf = [&](std::int64_t p) {
    const int ka = blockOf(l.a[p]), kb = blockOf(l.b[p]);
    return ka == kb ? ka : blocks;
  };
  std::int64_t fill[16 + 1] = {};
  DEM_ASSERT(blocks <= 16);
  for (std::int64_t p = 0; p < l.count; ++p) ++fill[segmentOf(p)];
  std::int64_t at = 0;
  for (int k = 0; k <= blocks; ++k) {
    const std::int64_t size = fill[k];
    fill[k] = at;
    at += size;
    outSegmentEnd[k] = at;
  }
  for (std::int64_t p = 0; p < l.count; ++p) {
    const std::int64_t to = fill[segmentOf(p)]++;
    l.scratchA[to] = l.a[p];
    l.scratchB[to] = l.b[p];
  }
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
