#pragma once
/// The rows the pair pass loads a sphere's kinematics from (ParticleStore::placeRows,
/// motionRows): its position and radius in 32 bytes, its velocity and spin in one 64-byte line.
/// A batch of pairs then takes each lane's values with a load per row and a transpose in
/// registers (LoadRowColumns4) where it gathered them from the store's arrays, seven to twelve
/// gather instructions per side of a batch; on Zen 5 the loads and the transpose take 2.5x less
/// time than the gathers (docs/performance.md, session 12).
///
/// Why the bits stay: the rows hold copies of the very doubles the arrays hold, and the passes
/// compute with the same values in the same order; only where they are read from changes.
///
/// When they are written: whatever writes a sphere's position or velocity last before the forces
/// packs its rows: the sphere integrator's kick and drift lane group by lane group (PackRowsAt,
/// while the values are in L1), the clump phases' sphere placement for its block, and the
/// rebuild after it re-sorts the store (PackKinematicRows). A pass that reads them (the range
/// test, the wide pair passes) needs them packed since the arrays last changed.

#include <cstdint>
#include <type_traits>

#include "simd/lane_math.h"
#include "simd/simd.h"
#include "store/particle_store.h"

namespace dem {

/// Doubles per place row (x, y, z, R) and per motion row (v x, y, z, 0, omega x, y, z, 0).
inline constexpr int cPlaceRow = 4;
inline constexpr int cMotionRow = 8;

/// The rows of the spheres at i: cLanes of them for DoubleW, one for double.
template <class T>
DEM_ALWAYS_INLINE void PackRowsAt(ParticleStore& s, std::int64_t i) {
  double *const place = s.placeRows + cPlaceRow * i, *const motion = s.motionRows + cMotionRow * i;
  if constexpr (std::is_same_v<T, double>) {
    place[0] = s.posX[i], place[1] = s.posY[i], place[2] = s.posZ[i], place[3] = s.radius[i];
    motion[0] = s.velX[i], motion[1] = s.velY[i], motion[2] = s.velZ[i], motion[3] = 0.0;
    motion[4] = s.angX[i], motion[5] = s.angY[i], motion[6] = s.angZ[i], motion[7] = 0.0;
  } else {
    const DoubleW zero(0.0);
    const DoubleW placeColumns[4] = {LoadW(s.posX + i), LoadW(s.posY + i), LoadW(s.posZ + i), LoadW(s.radius + i)};
    StoreRows4<cPlaceRow>(place, placeColumns);
    const DoubleW motionColumns[8] = {LoadW(s.velX + i), LoadW(s.velY + i), LoadW(s.velZ + i), zero,
                                      LoadW(s.angX + i), LoadW(s.angY + i), LoadW(s.angZ + i), zero};
    Row8 rows[cLanes];
    ColumnsToRows8(motionColumns, rows);
    for (int k = 0; k < cLanes; ++k) StoreRow8(motion + cMotionRow * k, rows[k]);
  }
}

/// x, y, z (the first three columns) of the rows at rows + stride * slots[k], as a pass loads a
/// position (place rows) or a velocity or spin (motion rows, + 0 or + 4).
DEM_ALWAYS_INLINE V3<DoubleW> LoadRowsV3(const double* rows, int stride, const std::int32_t* slots) {
  DoubleW columns[4];
  LoadRowColumns4(rows, stride, slots, columns);
  return {columns[0], columns[1], columns[2]};
}

/// The rows of spheres [begin, end).
void PackKinematicRows(ParticleStore& ioStore, std::int64_t begin, std::int64_t end);

}  // namespace dem
