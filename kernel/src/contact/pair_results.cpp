#include "contact/pair_results.h"

#include "simd/simd.h"

namespace dem {

void LayoutPairRows(Arena& arena, std::int64_t pairs, PairRows& outRows) {
  PairRows& r = outRows;
  r = PairRows{};
  r.capacity = pairs;
  r.touching = arena.Allocate<std::uint8_t>(pairs);
  r.onA = arena.Allocate<double>(cSumsRow * pairs);
  r.onB = arena.Allocate<double>(cSumsRow * pairs);
}

PairRows PairRowsSegment(const PairRows& rows, std::int64_t begin) {
  PairRows view = rows;
  view.capacity = rows.capacity - begin;
  view.touching = rows.touching + begin;
  view.onA = rows.onA + cSumsRow * begin;
  view.onB = rows.onB + cSumsRow * begin;
  return view;
}

void ScatterPairRows(SphereSums& ioSums, const std::int32_t* a, const std::int32_t* b, std::int64_t count,
                     const PairRows& rows, std::int64_t slotBegin, std::int64_t slotEnd) {
  const auto mine = [&](std::int32_t slot) { return slot >= slotBegin && slot < slotEnd; };
  const auto add = [&](std::int32_t slot, const double* row) {
    double* onto = ioSums.rows + cSumsRow * slot;
    StoreRow8(onto, LoadRow8(onto) + LoadRow8(row));
  };
  for (std::int64_t p = 0; p < count; ++p) {
    if (!rows.touching[p]) continue;
    if (mine(a[p])) add(a[p], rows.onA + cSumsRow * p);
    if (mine(b[p])) add(b[p], rows.onB + cSumsRow * p);
  }
}

}  // namespace dem
