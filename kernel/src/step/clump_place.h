#pragma once
/// The component spheres of rigid clumps placed from their bodies' poses (clump_motion.h moves
/// the bodies; this puts their spheres where the force passes read them).

#include <cstdint>

#include "store/clump_store.h"
#include "store/particle_store.h"

namespace dem {

/// Places the component spheres in slots [begin, end) from their bodies' pose rows (written by
/// DriftClumps or RefreshClumpFrames) with the bodies' rigid velocity, into their kinematic rows
/// and, with `arrays`, into the store's position, velocity and spin arrays (else they keep older
/// values until UnpackKinematicRows); in body-lever rolling scenes keeps each one's offset from
/// the centre of mass in comOff*. Returns the largest squared distance of a sphere from its
/// last-build position.
double PlaceClumpSpheres(ParticleStore& ioSpheres, const ClumpStore& bodies, bool arrays, std::int64_t begin,
                         std::int64_t end);

}  // namespace dem
