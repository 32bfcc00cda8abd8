#pragma once
/// The one way a contact's result is added onto a sphere, shared by the scalar and the wide pair
/// passes so that both take each sphere's sums with the same expressions.

#include <cstdint>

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

}  // namespace dem
