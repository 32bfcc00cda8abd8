#pragma once
/// The rows the pair pass loads a sphere's kinematics from (ParticleStore::placeRows,
/// motionRows): its position and radius in 32 bytes, its velocity and spin in one 64-byte line.
/// A batch of pairs then takes each lane's values with a load per row and a transpose in
/// registers (LoadRowColumns4) instead of gathering them from the store's arrays, seven to twelve
/// gather instructions per side of a batch; on Zen 5 the loads and the transpose take 2.5x less
/// time than the gathers (docs/performance.md, bench/results/epyc_zen5_avx512/8228f2b/gather_vs_rows/).
///
/// Why the bits stay: the rows hold copies of the very doubles the arrays hold, and the passes
/// compute with the same values in the same order; only where they are read from changes.
///
/// When they are written: whatever writes a sphere's position or velocity last before the forces
/// writes its rows: the first half kick and drift of a call (from the arrays, PackRowsAt), the
/// sweep between two steps and a clump scene's placement (from registers, PackRowsFrom), and the
/// rebuild after it re-sorts the store (PackKinematicRows). Every pass of a step reads them: the
/// range test, the wide pair passes, the walls, the wall candidates.
///
/// In a scene of the double law they are the spheres' state within a call (StepPlan::rowsAreState):
/// the sweeps between steps write them alone, and the arrays, which the rebuild's cell list and
/// re-sort, the host and checkpoints read, are unpacked from them (UnpackKinematicRows) at a
/// rebuild and for the call's end. The float law's passes read the arrays, which its scenes keep
/// current.

#include <cstdint>
#include <type_traits>

#include "simd/lane_math.h"
#include "simd/simd.h"
#include "store/particle_store.h"

namespace dem {

/// Doubles per place row (x, y, z, R) and per motion row (v x, y, z, 0, omega x, y, z, 0).
inline constexpr int cPlaceRow = 4;
inline constexpr int cMotionRow = 8;

/// The rows of the spheres at i (cLanes of them for DoubleW, one for double) from their values:
/// position, radius, velocity and spin.
template <class T>
DEM_ALWAYS_INLINE void PackRowsFrom(ParticleStore& s, std::int64_t i, const T (&place)[cPlaceRow], const T (&vel)[3],
                                    const T (&spin)[3]) {
  double *const placeRow = s.placeRows + cPlaceRow * i, *const motionRow = s.motionRows + cMotionRow * i;
  const T zero(0.0);
  const T motion[cMotionRow] = {vel[0], vel[1], vel[2], zero, spin[0], spin[1], spin[2], zero};
  if constexpr (std::is_same_v<T, double>) {
    for (int k = 0; k < cPlaceRow; ++k) placeRow[k] = place[k];
    for (int k = 0; k < cMotionRow; ++k) motionRow[k] = motion[k];
  } else {
    StoreRows4<cPlaceRow>(placeRow, place);
    Row8 rows[cLanes];
    ColumnsToRows8(motion, rows);
    for (int k = 0; k < cLanes; ++k) StoreRow8(motionRow + cMotionRow * k, rows[k]);
  }
}

/// The position, radius, velocity and spin of the spheres at i (cLanes of them for DoubleW, one for
/// double) from their rows: the inverse of PackRowsFrom.
template <class T>
DEM_ALWAYS_INLINE void LoadRowState(const ParticleStore& s, std::int64_t i, T (&outPlace)[cPlaceRow], T (&outVel)[3],
                                    T (&outSpin)[3]) {
  const double *const place = s.placeRows + cPlaceRow * i, *const motion = s.motionRows + cMotionRow * i;
  if constexpr (std::is_same_v<T, double>) {
    for (int k = 0; k < cPlaceRow; ++k) outPlace[k] = place[k];
    for (int k = 0; k < 3; ++k) outVel[k] = motion[k], outSpin[k] = motion[4 + k];
  } else {
    alignas(64) std::int32_t slot[cLanes];
    for (int k = 0; k < cLanes; ++k) slot[k] = k;
    LoadRowColumns4(place, cPlaceRow, slot, outPlace);
    Row8 rows[cLanes];
    for (int k = 0; k < cLanes; ++k) rows[k] = LoadRow8(motion + cMotionRow * k);
    T columns[cMotionRow];
    RowsToColumns8(rows, columns);
    for (int k = 0; k < 3; ++k) outVel[k] = columns[k], outSpin[k] = columns[4 + k];
  }
}

/// The store's position, velocity and spin arrays of the spheres at i from their values, for the
/// scenes whose passes read the arrays (the float law).
template <class T>
DEM_ALWAYS_INLINE void StoreKinematicsAt(ParticleStore& s, std::int64_t i, const T (&place)[cPlaceRow],
                                         const T (&vel)[3], const T (&spin)[3]) {
  double* const arrays[9] = {s.posX, s.posY, s.posZ, s.velX, s.velY, s.velZ, s.angX, s.angY, s.angZ};
  const T values[9] = {place[0], place[1], place[2], vel[0], vel[1], vel[2], spin[0], spin[1], spin[2]};
  for (int k = 0; k < 9; ++k) StoreLanes<T>(arrays[k] + i, values[k]);
}

/// The rows of the spheres at i from the store's arrays.
template <class T>
DEM_ALWAYS_INLINE void PackRowsAt(ParticleStore& s, std::int64_t i) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + i); };
  const T place[cPlaceRow] = {load(s.posX), load(s.posY), load(s.posZ), load(s.radius)};
  const T vel[3] = {load(s.velX), load(s.velY), load(s.velZ)}, spin[3] = {load(s.angX), load(s.angY), load(s.angZ)};
  PackRowsFrom<T>(s, i, place, vel, spin);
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

/// The position, velocity and spin arrays of spheres [begin, end) from their rows: the other way,
/// for a clump scene whose placement writes only the rows (PlaceClumpSpheres).
void UnpackKinematicRows(ParticleStore& ioStore, std::int64_t begin, std::int64_t end);

}  // namespace dem
