#pragma once
/// Velocity Verlet (kick-drift-kick) for spheres, with the rolling-friction torque applied inside
/// the kick so that it can never reverse a spin (docs/design.md sections 1 and 2).

#include "contact/sphere_sums.h"
#include "dem/vec3.h"
#include "store/particle_store.h"

namespace dem {

/// Sets the forces of slots [begin, end) to m g and clears torques (and rollSum in rolling scenes).
void ResetForces(ParticleStore& ioStore, const Vec3& gravity, std::int64_t begin, std::int64_t end);

/// For slots [begin, end): v += h F/m; omega += h T/I, then rolling friction slows |omega| by
/// h rollSum / I, stopping at 0. F, T and rollSum come from their rows (sphere_sums.h), which go
/// to the store's arrays on the way (as StoreSphereSums would) and are restarted for the next
/// step (as ResetSphereSums(gravity) would): one sweep for three.
void KickFromSums(ParticleStore& ioStore, SphereSums& ioSums, const Vec3& gravity, double h, std::int64_t begin,
                  std::int64_t end);

/// For slots [begin, end): the same kick by the store's sums, then x += dt v, then their
/// kinematic rows (kinematic_rows.h), in one sweep; returns the largest squared distance of one of them from its last-build
/// position (NaN if one is NaN). The forces are left as they are: the next force pass starts them
/// afresh (ResetForces, or its sums rows).
double KickDrift(ParticleStore& ioStore, double h, double dt, std::int64_t begin, std::int64_t end);

/// For slots [begin, end): KickFromSums and then KickDrift in one sweep (the second half kick of a
/// step and the first of the next take the same sums), with the same bits as the two; the store's
/// sums are not written (the next force pass replaces them). With `rowsOnly` the positions,
/// velocities and spins are read from the kinematic rows and written to them alone, the store's
/// arrays left behind (UnpackKinematicRows brings them up). Returns KickDrift's largest move.
double KickKickDrift(ParticleStore& ioStore, SphereSums& ioSums, const Vec3& gravity, double h, double dt,
                     bool rowsOnly, std::int64_t begin, std::int64_t end);

}  // namespace dem
