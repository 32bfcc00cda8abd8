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

namespace {

template <bool kRolling>
void ScatterRows(ParticleStore& s, const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                 const PairRows& r, std::int64_t slotBegin, std::int64_t slotEnd) {
  const auto mine = [&](std::int32_t slot) { return slot >= slotBegin && slot < slotEnd; };
  for (std::int64_t p = 0; p < count; ++p) {
    if (!r.touching[p]) continue;
    const V3<double> force{r.forceX[p], r.forceY[p], r.forceZ[p]};
    if (mine(a[p])) {
      ApplyToSphere(s, a[p], 1.0, force, V3<double>{r.torqueAX[p], r.torqueAY[p], r.torqueAZ[p]});
      if constexpr (kRolling) s.rollSum[a[p]] += r.rollA[p];
    }
    if (mine(b[p])) {
      ApplyToSphere(s, b[p], -1.0, force, V3<double>{r.torqueBX[p], r.torqueBY[p], r.torqueBZ[p]});
      if constexpr (kRolling) s.rollSum[b[p]] += r.rollB[p];
    }
  }
}

}  // namespace

void ScatterPairRows(ParticleStore& ioStore, const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                     const PairRows& rows, std::int64_t slotBegin, std::int64_t slotEnd) {
  if (rows.rollA != nullptr) ScatterRows<true>(ioStore, a, b, count, rows, slotBegin, slotEnd);
  else ScatterRows<false>(ioStore, a, b, count, rows, slotBegin, slotEnd);
}

}  // namespace dem
