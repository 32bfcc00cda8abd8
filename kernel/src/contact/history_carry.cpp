#include "contact/history_carry.h"

#include <algorithm>

#include "core/base.h"

namespace dem {

void LayoutHistoryCarry(Arena& arena, std::int64_t spheres, std::int64_t pairs, int parts, HistoryCarry& outCarry) {
  HistoryCarry& c = outCarry;
  c.sphereCapacity = spheres;
  c.pairCapacity = pairs;
  c.parts = parts;
  c.start = arena.Allocate<std::int32_t>(spheres + 1);
  c.cursor = arena.Allocate<std::int32_t>(spheres * parts);
  c.newSlot = arena.Allocate<std::int32_t>(spheres);
  c.partner = arena.Allocate<std::int32_t>(pairs);
  c.x = arena.Allocate<double>(pairs);
  c.y = arena.Allocate<double>(pairs);
  c.z = arena.Allocate<double>(pairs);
}

namespace {

inline bool Live(const PairList& l, std::int64_t p) { return l.histX[p] != 0.0 || l.histY[p] != 0.0 || l.histZ[p] != 0.0; }

inline std::int32_t SlotAfter(const HistoryCarry& c, std::int32_t old) { return c.permuted ? c.newSlot[old] : old; }

}  // namespace

void BeginSaveHistory(const std::int32_t* order, std::int64_t sphereCount, HistoryCarry& ioCarry) {
  HistoryCarry& c = ioCarry;
  DEM_ASSERT(sphereCount <= c.sphereCapacity);
  c.permuted = order != nullptr;
  if (c.permuted)
    for (std::int64_t k = 0; k < sphereCount; ++k) c.newSlot[order[k]] = static_cast<std::int32_t>(k);
}

void CountHistoryPart(const PairList& pairs, std::int64_t begin, std::int64_t end, std::int64_t sphereCount, int part,
                      HistoryCarry& ioCarry) {
  const PairList& l = pairs;
  HistoryCarry& c = ioCarry;
  DEM_ASSERT(part < c.parts && l.count <= c.pairCapacity);
  std::int32_t* const count = c.cursor + part * c.sphereCapacity;
  std::fill(count, count + sphereCount, 0);
  for (std::int64_t p = begin; p < end; ++p)
    if (Live(l, p)) ++count[std::min(SlotAfter(c, l.a[p]), SlotAfter(c, l.b[p]))];
}

void PlaceHistoryBuckets(std::int64_t sphereCount, HistoryCarry& ioCarry) {
  HistoryCarry& c = ioCarry;
  std::int32_t at = 0;
  for (std::int64_t k = 0; k < sphereCount; ++k) {
    c.start[k] = at;
    for (int part = 0; part < c.parts; ++part) {
      std::int32_t& cell = c.cursor[part * c.sphereCapacity + k];
      const std::int32_t n = cell;
      cell = at;
      at += n;
    }
  }
  c.start[sphereCount] = at;
}

void CarryHistoryPart(const PairList& pairs, std::int64_t begin, std::int64_t end, int part, HistoryCarry& ioCarry) {
  const PairList& l = pairs;
  HistoryCarry& c = ioCarry;
  std::int32_t* const cursor = c.cursor + part * c.sphereCapacity;
  for (std::int64_t p = begin; p < end; ++p) {
    if (!Live(l, p)) continue;
    const std::int32_t a = SlotAfter(c, l.a[p]), b = SlotAfter(c, l.b[p]);
    const bool flipped = a > b;
    const std::int32_t e = cursor[flipped ? b : a]++;
    const double sign = flipped ? -1.0 : 1.0;
    c.partner[e] = flipped ? a : b;
    c.x[e] = sign * l.histX[p];
    c.y[e] = sign * l.histY[p];
    c.z[e] = sign * l.histZ[p];
  }
}

void SaveHistory(const PairList& pairs, const std::int32_t* order, std::int64_t sphereCount, HistoryCarry& ioCarry) {
  HistoryCarry& c = ioCarry;
  BeginSaveHistory(order, sphereCount, c);
  // Part 0 alone; any other part's counts are zero.
  for (int part = 1; part < c.parts; ++part) std::fill(c.cursor + part * c.sphereCapacity, c.cursor + part * c.sphereCapacity + sphereCount, 0);
  CountHistoryPart(pairs, 0, pairs.count, sphereCount, 0, c);
  PlaceHistoryBuckets(sphereCount, c);
  CarryHistoryPart(pairs, 0, pairs.count, 0, c);
}

void RestoreHistory(PairList& ioPairs, const HistoryCarry& carry) {
  PairList& l = ioPairs;
  const HistoryCarry& c = carry;
  for (std::int64_t p = 0; p < l.count; ++p) {
    const std::int32_t a = l.a[p], b = l.b[p];
    const bool flipped = a > b;
    const std::int32_t lo = flipped ? b : a, hi = flipped ? a : b;
    double x = 0.0, y = 0.0, z = 0.0;
    for (std::int32_t e = c.start[lo], end = c.start[lo + 1]; e < end; ++e) {
      if (c.partner[e] != hi) continue;
      const double sign = flipped ? -1.0 : 1.0;
      x = sign * c.x[e], y = sign * c.y[e], z = sign * c.z[e];
      break;
    }
    l.histX[p] = x, l.histY[p] = y, l.histZ[p] = z;
  }
}

}  // namespace dem
