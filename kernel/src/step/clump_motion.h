#pragma once
/// Motion of rigid clumps: translation by velocity Verlet, rotation by the NO_SQUISH splitting
/// (Miller, Eleftheriou, Pattnaik, Ndirango, Newns and Martyna, J. Chem. Phys. 116, 8649 (2002)):
/// the torque kicks the body-frame angular momentum, and the free rotor is advanced by the exact
/// rotations about the principal axes in the symmetric sequence z(h) y(h) x(dt) y(h) z(h), each of
/// which keeps |L| and the quaternion's norm; the quaternion is renormalised after every step.

#include "contact/sphere_sums.h"
#include "dem/vec3.h"
#include "store/clump_store.h"
#include "store/particle_store.h"

namespace dem {

/// Bodies [begin, end) only. v += h F/M; L += h R^T T; then rolling friction removes angular
/// momentum along the spin without ever reversing the spin's component along itself (see
/// clump_motion.cpp).
void KickClumps(ClumpStore& ioBodies, double h, std::int64_t begin, std::int64_t end);

/// x += dt v; the NO_SQUISH free-rotor sequence over dt; refreshes the world angular velocity
/// and the pose rows.
void DriftClumps(ClumpStore& ioBodies, double dt, std::int64_t begin, std::int64_t end);

/// GatherClumpForces, KickClumps(dt / 2) twice (a step's second half kick and the next step's
/// first, by the same sums) and DriftClumps in one sweep, with the bits of the four; the sums stay
/// in registers (the bodies' force, torque and rolling arrays keep the last call's).
void GatherKickKickDriftClumps(ClumpStore& ioBodies, const ParticleStore& spheres, SphereSums& ioSums,
                               const Vec3& gravity, double dt, std::int64_t begin, std::int64_t end);

/// Sums the spheres' contact forces, torques (about the centre of mass) and rolling sizes onto
/// each body, component by component in id order, and adds M g. Reads the sums from their rows
/// (sphere_sums.h, final after the walls) and the positions from the place rows, and restarts
/// each row it has read at zero (where a clump scene's sums start: gravity acts on the body), so
/// the next force pass need not reset them.
void GatherClumpForces(ClumpStore& ioBodies, const ParticleStore& spheres, SphereSums& ioSums, const Vec3& gravity,
                       std::int64_t begin, std::int64_t end);

/// Packs every body's pose row from its quaternion, position and velocities (after setting them
/// directly).
void RefreshClumpFrames(ClumpStore& ioBodies);

/// World angular velocity of a body from its angular momentum. (unit: rad/s)
Vec3 ClumpAngularVelocity(const ClumpStore& bodies, std::int64_t b);

}  // namespace dem
