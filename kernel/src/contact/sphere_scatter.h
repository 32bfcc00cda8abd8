#pragma once
/// The one way a contact's result is added onto a sphere, shared by the scalar and the wide pair
/// passes so that both take each sphere's sums with the same expressions.

#include <cstdint>

#include "core/base.h"
#include "simd/lane_math.h"
#include "store/particle_store.h"

namespace dem {

/// Adds a contact's force on i (sign +1; -1 for the other body j) and the torque of its
/// tangential part about i's centre.
inline void ApplyToSphere(ParticleStore& s, std::int32_t i, double sign, const V3<double>& force,
                          const V3<double>& torque) {
  s.forceX[i] += sign * force.x;
  s.forceY[i] += sign * force.y;
  s.forceZ[i] += sign * force.z;
  s.torqueX[i] += torque.x;
  s.torqueY[i] += torque.y;
  s.torqueZ[i] += torque.z;
}

/// Adds contact results onto both spheres in pair order, as ApplyToSphere (and rollSum +=) on
/// i then j, but keeps the sums of sphere i in registers while consecutive pairs share it (a
/// pair list comes sorted by its first sphere). The additions and their order are exactly those
/// of the plain scatter: within a run no pair adds onto i from its j side (j != i in a pair),
/// so nothing else touches i's sums until the run ends. What it saves is the store-to-load round
/// trip per pair on i's seven sums, which bounded the wide pair passes. Call Flush() before
/// anything reads the store's sums.
template <bool kRolling>
class RunScatter {
 public:
  explicit RunScatter(ParticleStore& ioStore) : mStore(ioStore) {}
  RunScatter(const RunScatter&) = delete;
  RunScatter& operator=(const RunScatter&) = delete;
  ~RunScatter() { Flush(); }

  void Add(std::int32_t i, std::int32_t j, const V3<double>& force, const V3<double>& torqueI,
           const V3<double>& torqueJ, double rollI, double rollJ) {
    if (i != mRun) Start(i);
    // ApplyToSphere's sign * force with sign 1.0 is force itself.
    mForce = {mForce.x + force.x, mForce.y + force.y, mForce.z + force.z};
    mTorque = {mTorque.x + torqueI.x, mTorque.y + torqueI.y, mTorque.z + torqueI.z};
    ApplyToSphere(mStore, j, -1.0, force, torqueJ);
    if constexpr (kRolling) {
      mRoll += rollI;
      mStore.rollSum[j] += rollJ;
    }
  }

  // Inlined: a sparse bed's runs are about one pair long, and GCC made this a call per pair.
  DEM_ALWAYS_INLINE void Flush() {
    if (mRun < 0) return;
    ParticleStore& s = mStore;
    s.forceX[mRun] = mForce.x, s.forceY[mRun] = mForce.y, s.forceZ[mRun] = mForce.z;
    s.torqueX[mRun] = mTorque.x, s.torqueY[mRun] = mTorque.y, s.torqueZ[mRun] = mTorque.z;
    if constexpr (kRolling) s.rollSum[mRun] = mRoll;
    mRun = -1;
  }

 private:
  void Start(std::int32_t i) {
    Flush();
    const ParticleStore& s = mStore;
    mRun = i;
    mForce = {s.forceX[i], s.forceY[i], s.forceZ[i]};
    mTorque = {s.torqueX[i], s.torqueY[i], s.torqueZ[i]};
    if constexpr (kRolling) mRoll = s.rollSum[i];
  }

  ParticleStore& mStore;
  std::int32_t mRun = -1;  ///< the sphere whose sums are held, or -1
  V3<double> mForce{0.0, 0.0, 0.0};
  V3<double> mTorque{0.0, 0.0, 0.0};
  double mRoll = 0.0;
};

}  // namespace dem
