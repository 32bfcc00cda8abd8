#pragma once
/// The range test every sphere-sphere pass starts with, shared so that all of them (double and
/// float, wide and scalar) form exactly the same contacts: a pair is in range when
/// dist^2 < (R_i + R_j)^2, evaluated in double with the scalar reference's expressions.

#include <algorithm>
#include <bit>
#include <cstdint>

#include "contact/pair_list.h"
#include "simd/lane_math.h"
#include "simd/simd.h"
#include "store/kinematic_rows.h"
#include "store/particle_store.h"

namespace dem {

/// The pairs in range of a stretch of the list, in list order, with what the range test found
/// for each, so that a pass loads them instead of gathering them again.
struct LiveRun {
  const std::int32_t* pair;  ///< index in the list
  const std::int32_t* a;     ///< its slots
  const std::int32_t* b;
  const double* dx;          ///< x_b - x_a, the range test's own values (unit: m)
  const double* dy;
  const double* dz;
  const double* dist2;       ///< dx^2 + dy^2 + dz^2 as the range test summed it (unit: m^2)
  const double* histX;       ///< the pair's tangential history as the list holds it (unit: m)
  const double* histY;
  const double* histZ;
};

/// Walks the pair list in chunks: a pair out of range gets zero history (and overlap, when
/// kRecord), the pairs in range go to `batch(const LiveRun& live, int lanes)` in list order, at
/// most kLanes at a time; kLanes entries of each are always readable, the ones past `lanes`
/// repeating a listed pair (padding for the loads, never to be written). Listing them first
/// spares a wide law the lanes a scalar pass would skip (about 40% of a settled bed's list,
/// which includes the skin). kAlike (SpheresAlike) takes R_i + R_j once, with the same expression.
///
/// The store's kinematic rows must be packed (PackKinematicRows): the test loads positions and
/// radii from them.
///
/// The test runs cLanes pairs at a time in DoubleW (the same expressions in every lane, so the
/// same set as the scalar test of the remainder) and the listing is branch-free; the one branch
/// is on a pair out of range whose history is not all +0 bits, which happens once per broken
/// contact, so it is predicted and the other pairs out of range (the skin's, never touching)
/// cost no stores.
template <int kLanes, bool kRecord, bool kAlike = false, class Batch>
inline void ForEachLiveBatch(const ParticleStore& s, PairList& pairs, Batch&& batch) {
  constexpr int cChunk = 512;
  static_assert(cChunk % kLanes == 0 && cChunk % cLanes == 0, "a chunk holds whole batches");
  // Each array has room for a chunk, a compressed store's full width past its last entry and
  // the padding batch.
  constexpr int cRoom = cChunk + 2 * (kLanes > cLanes ? kLanes : cLanes);
  alignas(64) std::int32_t pair[cRoom], a[cRoom], b[cRoom];
  alignas(64) double dx[cRoom], dy[cRoom], dz[cRoom], dist2[cRoom], hx[cRoom], hy[cRoom], hz[cRoom];
  const double alikeSumR = kAlike ? s.radius[0] + s.radius[0] : 0.0;
  const auto drop = [&](std::int64_t p) {
    pairs.histX[p] = pairs.histY[p] = pairs.histZ[p] = 0.0;
    if constexpr (kRecord) pairs.overlap[p] = 0.0;
  };
  for (std::int64_t start = 0; start < pairs.count; start += cChunk) {
    const std::int64_t end = std::min<std::int64_t>(pairs.count, start + cChunk);
    int liveCount = 0;
    std::int64_t p = start;
    for (; p + cLanes <= end; p += cLanes) {
      const IntW ia = LoadIntW(pairs.a + p), ib = LoadIntW(pairs.b + p);
      DoubleW placeA[4], placeB[4];  // x, y, z, R of each lane's spheres
      LoadRowColumns4(s.placeRows, cPlaceRow, pairs.a + p, placeA);
      LoadRowColumns4(s.placeRows, cPlaceRow, pairs.b + p, placeB);
      const V3<DoubleW> d{placeB[0] - placeA[0], placeB[1] - placeA[1], placeB[2] - placeA[2]};
      const DoubleW sumR = kAlike ? DoubleW(alikeSumR) : placeA[3] + placeB[3];
      const DoubleW d2 = Dot(d, d);
      const unsigned inRange = MaskBitsW(d2 < sumR * sumR);
      CompressStoreIntW(pair + liveCount, LaneIndexW(static_cast<std::int32_t>(p)), inRange);
      CompressStoreIntW(a + liveCount, ia, inRange), CompressStoreIntW(b + liveCount, ib, inRange);
      CompressStoreW(dx + liveCount, d.x, inRange), CompressStoreW(dy + liveCount, d.y, inRange);
      CompressStoreW(dz + liveCount, d.z, inRange), CompressStoreW(dist2 + liveCount, d2, inRange);
      const DoubleW histX = LoadW(pairs.histX + p), histY = LoadW(pairs.histY + p), histZ = LoadW(pairs.histZ + p);
      CompressStoreW(hx + liveCount, histX, inRange), CompressStoreW(hy + liveCount, histY, inRange);
      CompressStoreW(hz + liveCount, histZ, inRange);
      liveCount += std::popcount(inRange);
      DoubleW held = BitOrW(BitOrW(histX, histY), histZ);
      if constexpr (kRecord) held = BitOrW(held, LoadW(pairs.overlap + p));
      if (const unsigned stale = NonZeroBitsW(held) & ~inRange; stale != 0)
        for (int k = 0; k < cLanes; ++k)
          if (stale >> k & 1u) drop(p + k);
    }
    const auto list = [&](int at, std::int64_t q) {
      const std::int32_t i = pairs.a[q], j = pairs.b[q];
      const double *const placeI = s.placeRows + cPlaceRow * i, *const placeJ = s.placeRows + cPlaceRow * j;
      const V3<double> d{placeJ[0] - placeI[0], placeJ[1] - placeI[1], placeJ[2] - placeI[2]};
      pair[at] = static_cast<std::int32_t>(q), a[at] = i, b[at] = j;
      dx[at] = d.x, dy[at] = d.y, dz[at] = d.z, dist2[at] = Dot(d, d);
      hx[at] = pairs.histX[q], hy[at] = pairs.histY[q], hz[at] = pairs.histZ[q];
    };
    for (; p < end; ++p) {
      const std::int32_t i = pairs.a[p], j = pairs.b[p];
      const double sumR = kAlike ? alikeSumR : s.radius[i] + s.radius[j];
      list(liveCount, p);
      const bool inRange = dist2[liveCount] < sumR * sumR;
      liveCount += inRange;
      if (!inRange) drop(p);  // at most cLanes - 1 pairs a chunk: no test for held history
    }
    if (liveCount == 0) continue;
    for (int k = 0; k < kLanes; ++k) list(liveCount + k, pair[0]);
    for (int first = 0; first < liveCount; first += kLanes)
      batch(LiveRun{pair + first, a + first, b + first, dx + first, dy + first, dz + first, dist2 + first, hx + first,
                    hy + first, hz + first},
            std::min(kLanes, liveCount - first));
  }
}

}  // namespace dem
