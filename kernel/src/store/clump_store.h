#pragma once
/// Rigid bodies of a scene with clumps (design.md section 3). Exists only when a scene has a body
/// given by `spheres`; a sphere-only scene has no ClumpStore and runs no clump code.
///
/// A body is indexed by its stable id and never re-sorted. Its frame is the principal frame of
/// its union of spheres with the origin at the centre of mass; its component spheres have the
/// consecutive stable sphere ids [firstSphere, firstSphere + sphereCount), and the particle
/// store holds each one's owner and body-frame offset.

#include <cstdint>

#include "memory/arena.h"

namespace dem {

struct ClumpStore {
  std::int64_t count = 0;
  double* posX = nullptr;  ///< centre of mass (unit: m)
  double* posY = nullptr;
  double* posZ = nullptr;
  double* velX = nullptr;  ///< (unit: m/s)
  double* velY = nullptr;
  double* velZ = nullptr;
  double* qW = nullptr;    ///< orientation, principal frame to world
  double* qX = nullptr;
  double* qY = nullptr;
  double* qZ = nullptr;
  double* momX = nullptr;  ///< angular momentum in the principal frame (unit: kg m^2/s)
  double* momY = nullptr;
  double* momZ = nullptr;
  double* angX = nullptr;  ///< angular velocity in the world frame, kept in step with mom (unit: rad/s)
  double* angY = nullptr;
  double* angZ = nullptr;
  double* forceX = nullptr;  ///< total force incl. gravity (unit: N)
  double* forceY = nullptr;
  double* forceZ = nullptr;
  double* torqueX = nullptr;  ///< about the centre of mass, world frame (unit: N m)
  double* torqueY = nullptr;
  double* torqueZ = nullptr;
  double* rollSum = nullptr;  ///< sum of mu_r |F_n| R_i over the body's contacts (unit: N m)
  double* mass = nullptr;     ///< (unit: kg)
  double* invMass = nullptr;
  double* invIx = nullptr;    ///< inverse principal moments (unit: 1/(kg m^2))
  double* invIy = nullptr;
  double* invIz = nullptr;
  double* frameW = nullptr;   ///< rotation from the principal frame to the scene's body frame
  double* frameX = nullptr;
  double* frameY = nullptr;
  double* frameZ = nullptr;
  double* boundRadius = nullptr;  ///< largest distance from the centre of mass to a sphere surface (unit: m)
  /// Rotation matrix of the orientation, row-major (rot[3 * row + col][body]), refreshed whenever
  /// the orientation changes, so the kicks and the sphere placement never rebuild it.
  double* rot[9] = {};
  std::int32_t* firstSphere = nullptr;
  std::int32_t* sphereCount = nullptr;
};

void LayoutClumpStore(Arena& arena, std::int64_t bodies, ClumpStore& outStore);

}  // namespace dem
