#include "step/clump_place.h"

#include <type_traits>

#include "simd/simd.h"
#include "step/lane_loop.h"
#include "store/kinematic_rows.h"

namespace dem {

namespace {

/// The spheres at i (cLanes of them for DoubleW, one for double) from their bodies' poses, with
/// the scalar expressions in every lane, into their kinematic rows, their moves folded into
/// ioLargest; kArrays also into the store's arrays, kComOffsets each one's offset from the centre
/// of mass.
template <class T, bool kComOffsets, bool kArrays>
inline void PlaceSpheresAt(ParticleStore& s, const ClumpStore& c, std::int64_t i, MoveSinceBuild& ioLargest) {
  const auto store = [&](double* p, const T& v) { StoreLanes<T>(p + i, v); };
  // The bodies' pose rows, as columns: rotation (9), pos, vel, ang (ClumpStore::poseRows).
  T pose[cPoseRow];
  if constexpr (std::is_same_v<T, double>) {
    const double* row = c.poseRows + cPoseRow * static_cast<std::int64_t>(s.owner[i]);
    for (int k = 0; k < cPoseRow; ++k) pose[k] = row[k];
  } else {
    for (int g = 0; g < cPoseRow; g += 4) {
      DoubleW four[4];
      LoadRowColumns4(c.poseRows + g, cPoseRow, s.owner + i, four);
      for (int k = 0; k < 4; ++k) pose[g + k] = four[k];
    }
  }
  // The spheres' components, rows of the template table: centre in the principal frame, radius.
  T part[cTemplateRow];
  if constexpr (std::is_same_v<T, double>) {
    const double* row = c.templates.sphereRows + cTemplateRow * static_cast<std::int64_t>(s.component[i]);
    for (int k = 0; k < cTemplateRow; ++k) part[k] = row[k];
  } else {
    LoadRowColumns4(c.templates.sphereRows, cTemplateRow, s.component + i, part);
  }
  const T (&m)[cPoseRow] = pose;  // the rotation, row-major
  const T x = part[0], y = part[1], z = part[2];
  const T rx = m[0] * x + m[1] * y + m[2] * z;
  const T ry = m[3] * x + m[4] * y + m[5] * z;
  const T rz = m[6] * x + m[7] * y + m[8] * z;
  const T place[cPlaceRow] = {pose[9] + rx, pose[10] + ry, pose[11] + rz, part[3]};
  if constexpr (kComOffsets) store(s.comOffX, rx), store(s.comOffY, ry), store(s.comOffZ, rz);
  const T spin[3] = {pose[15], pose[16], pose[17]};
  const T vel[3] = {pose[12] + (spin[1] * rz - spin[2] * ry), pose[13] + (spin[2] * rx - spin[0] * rz),
                    pose[14] + (spin[0] * ry - spin[1] * rx)};
  PackRowsFrom<T>(s, i, place, vel, spin);  // the passes read the new state from the rows
  if constexpr (kArrays) StoreKinematicsAt<T>(s, i, place, vel, spin);
  ioLargest.Fold(s, i, place[0], place[1], place[2]);
}

/// How far ahead of the spheres being placed their bodies' pose rows are asked for (two lane
/// groups): consecutive sphere slots belong to bodies spread over the body store (a body's second
/// sphere lies a cell row or layer away from its first), and at full scale the pair pass has pushed
/// the rows out of the caches by then (placement samples -17% and -20% in two full-scale rounds,
/// bench/results/epyc_zen5_avx512/d4a52b0/). Hints only: the bits do not change.
inline constexpr std::int64_t cPoseAhead = 2 * cLanes;

inline void PrefetchPoseRows(const ParticleStore& s, const ClumpStore& c, std::int64_t i) {
  for (int l = 0; l < cLanes; ++l) {
    const double* row = c.poseRows + cPoseRow * static_cast<std::int64_t>(s.owner[i + l]);
    // A row of 20 doubles starts on a 32-byte boundary and spans three cache lines.
    __builtin_prefetch(row), __builtin_prefetch(row + 8), __builtin_prefetch(row + cPoseRow - 1);
  }
}

template <bool kComOffsets, bool kArrays>
double PlaceSpheres(ParticleStore& ioSpheres, const ClumpStore& bodies, std::int64_t begin, std::int64_t end) {
  // A copy of the store (its array pointers): vector stores may alias anything, so through the
  // caller's reference the compiler reloads every pointer after every store.
  ParticleStore s = ioSpheres;
  MoveSinceBuild largest;
  ForLaneGroups(begin, end, [&](std::int64_t i, auto lane) DEM_INLINE_LAMBDA {
    if constexpr (!std::is_same_v<decltype(lane), double>) {
      if (i + cPoseAhead + cLanes <= end) PrefetchPoseRows(s, bodies, i + cPoseAhead);
    }
    PlaceSpheresAt<decltype(lane), kComOffsets, kArrays>(s, bodies, i, largest);
  });
  return largest.Value();
}

}  // namespace

double PlaceClumpSpheres(ParticleStore& ioSpheres, const ClumpStore& bodies, bool arrays, std::int64_t begin,
                         std::int64_t end) {
  const bool offsets = ioSpheres.comOffX != nullptr;
  if (arrays) {
    return offsets ? PlaceSpheres<true, true>(ioSpheres, bodies, begin, end)
                   : PlaceSpheres<false, true>(ioSpheres, bodies, begin, end);
  }
  return offsets ? PlaceSpheres<true, false>(ioSpheres, bodies, begin, end)
                 : PlaceSpheres<false, false>(ioSpheres, bodies, begin, end);
}

}  // namespace dem
