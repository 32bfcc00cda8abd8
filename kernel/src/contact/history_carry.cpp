#include "contact/history_carry.h"

#include <algorithm>

#include "core/base.h"

namespace dem {

void LayoutHistoryCarry(Arena& arena, std::int64_t spheres, std::int64_t pairs, HistoryCarry& outCarry) {
  HistoryCarry& c = outCarry;
  c.sphereCapacity = spheres;
  c.pairCapacity = pairs;
  c.start = arena.Allocate<std::int32_t>(spheres + 1);
  c.cursor = arena.Allocate<std::int32_t>(spheres);
  c.newSlot = arena.Allocate<std::int32_t>(spheres);
  c.partner = arena.Allocate<std::int32_t>(pairs);
  c.x = arena.Allocate<double>(pairs);
  c.y = arena.Allocate<double>(pairs);
  c.z = arena.Allocate<double>(pairs);
}

void SaveHistory(const PairList& pairs, const std::int32_t* order, std::int64_t sphereCount, HistoryCarry& ioCarry) {
  const PairList& l = pairs;
  HistoryCarry& c = ioCarry;
  DEM_ASSERT(sphereCount <= c.sphereCapacity && l.count <= c.pairCapacity);
  if (order != nullptr)
    for (std::int64_t k = 0; k < sphereCount; ++k) c.newSlot[order[k]] = static_cast<std::int32_t>(k);
  const auto slotOf = [&](std::int32_t old) { return order != nullptr ? c.newSlot[old] : old; };
  const auto live = [&](std::int64_t p) { return l.histX[p] != 0.0 || l.histY[p] != 0.0 || l.histZ[p] != 0.0; };

  // Bucket sizes, then their starts, then the entries in list order.
  std::fill(c.start, c.start + sphereCount + 1, 0);
  for (std::int64_t p = 0; p < l.count; ++p)
    if (live(p)) ++c.start[std::min(slotOf(l.a[p]), slotOf(l.b[p])) + 1];
  for (std::int64_t k = 0; k < sphereCount; ++k) {
    c.start[k + 1] += c.start[k];
    c.cursor[k] = c.start[k];
  }
  for (std::int64_t p = 0; p < l.count; ++p) {
    if (!live(p)) continue;
    const std::int32_t a = slotOf(l.a[p]), b = slotOf(l.b[p]);
    const bool flipped = a > b;
    const std::int32_t e = c.cursor[flipped ? b : a]++;
    const double sign = flipped ? -1.0 : 1.0;
    c.partner[e] = flipped ? a : b;
    c.x[e] = sign * l.histX[p];
    c.y[e] = sign * l.histY[p];
    c.z[e] = sign * l.histZ[p];
  }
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
