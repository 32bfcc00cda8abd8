#include "contact/pair_results.h"

#include <initializer_list>

#include "contact/sphere_scatter.h"

namespace dem {

void LayoutPairRows(Arena& arena, std::int64_t pairs, bool rolling, PairRows& outRows) {
  PairRows& r = outRows;
  r = PairRows{};
  r.capacity = pairs;
  r.touching = arena.Allocate<std::uint8_t>(pairs);
  for (double** row : {&r.forceX, &r.forceY, &r.forceZ, &r.torqueAX, &r.torqueAY, &r.torqueAZ, &r.torqueBX,
                       &r.torqueBY, &r.torqueBZ})
    *row = arena.Allocate<double>(pairs);
  if (rolling) r.rollA = arena.Allocate<double>(pairs), r.rollB = arena.Allocate<double>(pairs);
}

PairRows PairRowsSegment(const PairRows& rows, std::int64_t begin) {
  PairRows view = rows;
  view.capacity = rows.capacity - begin;
  view.touching = rows.touching + begin;
  for (auto field : {&PairRows::forceX, &PairRows::forceY, &PairRows::forceZ, &PairRows::torqueAX,
                     &PairRows::torqueAY, &PairRows::torqueAZ, &PairRows::torqueBX, &PairRows::torqueBY,
                     &PairRows::torqueBZ})
    view.*field = rows.*field + begin;
  if (rows.rollA != nullptr) view.rollA = rows.rollA + begin, view.rollB = rows.rollB + begin;
  return view;
}

void ScatterPairRows(ParticleStore& ioStore, const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                     const PairRows& rows, std::int64_t slotBegin, std::int64_t slotEnd) {
  ParticleStore& s = ioStore;
  const PairRows& r = rows;
  const auto mine = [&](std::int32_t slot) { return slot >= slotBegin && slot < slotEnd; };
  for (std::int64_t p = 0; p < count; ++p) {
    if (!r.touching[p]) continue;
    const V3<double> force{r.forceX[p], r.forceY[p], r.forceZ[p]};
    if (mine(a[p])) {
      ApplyToSphere(s, a[p], 1.0, force, V3<double>{r.torqueAX[p], r.torqueAY[p], r.torqueAZ[p]});
      if (r.rollA != nullptr) s.rollSum[a[p]] += r.rollA[p];
    }
    if (mine(b[p])) {
      ApplyToSphere(s, b[p], -1.0, force, V3<double>{r.torqueBX[p], r.torqueBY[p], r.torqueBZ[p]});
      if (r.rollB != nullptr) s.rollSum[b[p]] += r.rollB[p];
    }
  }
}

}  // namespace dem
