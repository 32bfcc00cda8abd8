#pragma once
/// The range test every sphere-sphere pass starts with, shared so that all of them (double and
/// float, wide and scalar) form exactly the same contacts: a pair is in range when
/// dist^2 < (R_i + R_j)^2, evaluated in double with the scalar reference's expressions.

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "contact/pair_list.h"
#include "simd/lane_math.h"
#include "store/particle_store.h"

namespace dem {

/// Walks the pair list in chunks: a pair out of range gets zero history (and overlap, when
/// kRecord), the pairs in range go to `batch(const std::int64_t* pairIndex, int lanes)` in list
/// order, at most kLanes at a time. Listing them first spares a wide law the lanes a scalar pass
/// would skip (about 40% of a settled bed's list, which includes the skin). kAlike (SpheresAlike)
/// takes R_i + R_j once, with the same expression.
///
/// The listing is branch-free; the one branch is on a pair out of range whose history is not all
/// +0 bits, which happens once per broken contact, so it is predicted and the other pairs out of
/// range (the skin's, never touching) cost no stores.
template <int kLanes, bool kRecord, bool kAlike = false, class Batch>
inline void ForEachLiveBatch(const ParticleStore& s, PairList& pairs, Batch&& batch) {
  constexpr int cChunk = 1024;
  static_assert(cChunk % kLanes == 0, "a chunk holds whole batches");
  alignas(64) std::int64_t live[cChunk];
  const auto bits = [](double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  const double alikeSumR = kAlike ? s.radius[0] + s.radius[0] : 0.0;
  for (std::int64_t start = 0; start < pairs.count; start += cChunk) {
    const std::int64_t end = std::min<std::int64_t>(pairs.count, start + cChunk);
    int liveCount = 0;
    for (std::int64_t p = start; p < end; ++p) {
      const std::int32_t i = pairs.a[p], j = pairs.b[p];
      const V3<double> d{s.posX[j] - s.posX[i], s.posY[j] - s.posY[i], s.posZ[j] - s.posZ[i]};
      const double sumR = kAlike ? alikeSumR : s.radius[i] + s.radius[j];
      const bool inRange = Dot(d, d) < sumR * sumR;
      live[liveCount] = p;
      liveCount += inRange;
      std::uint64_t held = bits(pairs.histX[p]) | bits(pairs.histY[p]) | bits(pairs.histZ[p]);
      if constexpr (kRecord) held |= bits(pairs.overlap[p]);
      if ((held != 0) & !inRange) {
        pairs.histX[p] = pairs.histY[p] = pairs.histZ[p] = 0.0;
        if constexpr (kRecord) pairs.overlap[p] = 0.0;
      }
    }
    for (int first = 0; first < liveCount; first += kLanes)
      batch(live + first, std::min(kLanes, liveCount - first));
  }
}

}  // namespace dem
