#pragma once
/// Rigid bodies of a scene with clumps (docs/design.md section 3). Exists only when a scene has a body
/// given by `spheres`; a sphere-only scene has no ClumpStore and runs no clump code.
///
/// A body has a stable id (its place in the scene) and a slot: the store's arrays are indexed by
/// slot and, at every re-sort of the spheres, put in the order of each body's first sphere
/// (OrderBodiesBySpheres), so the bodies a work block moves are the ones whose spheres it holds.
/// Its frame is the principal frame of its union of spheres with the origin at the centre of
/// mass; its component spheres have the consecutive stable sphere ids [firstSphere, firstSphere +
/// sphereCount), and the particle store holds each one's owner (body slot) and component (its row
/// in the template table).
///
/// What every body of one shape and material shares (mass, inertia, principal frame, bound, the
/// component spheres) lives once in the template table (ClumpTemplateTable; the shapes registered
/// at setup, clump/clump_templates.h), and each body keeps the index of its template.
#include <cstdint>

#include "memory/arena.h"
#include "store/particle_store.h"

namespace dem {

/// Doubles per row of the template table: a template's inverses, a component sphere.
inline constexpr int cTemplateRow = 4;

/// The clump templates of a scene, carved once at setup and never written after it. A lane group
/// loads its bodies' or spheres' rows by their template or component indices (LoadRowColumns4):
/// a scene of a few shapes has a few rows, which stay in L1 whatever the number of bodies.
struct ClumpTemplateTable {
  std::int64_t count = 0;        ///< templates
  std::int64_t sphereCount = 0;  ///< component spheres of all the templates
  /// Per template: 1/M (unit: 1/kg) and the inverse principal moments 1/Ix, 1/Iy, 1/Iz
  /// (unit: 1/(kg m^2)), one row of cTemplateRow, for the kicks and the drift.
  double* inverseRows = nullptr;
  double* mass = nullptr;    ///< (unit: kg)
  double* frameW = nullptr;  ///< rotation from the principal frame to the scene's body frame
  double* frameX = nullptr;
  double* frameY = nullptr;
  double* frameZ = nullptr;
  double* boundRadius = nullptr;  ///< largest distance from the centre of mass to a sphere surface (unit: m)
  /// Per component sphere: its centre in the principal frame and its radius, x, y, z, R (unit: m),
  /// one row of cTemplateRow, for the placement; a template's spheres in consecutive rows, in the
  /// order of its shape.
  double* sphereRows = nullptr;
};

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
  /// Each body's pose and motion in one row of cPoseRow doubles for the sphere placement, which
  /// loads a lane's row and transposes it (LoadRowColumns4) instead of gathering 18 arrays: the
  /// rotation matrix of q (row-major, 9), pos x, y, z, vel x, y, z, ang x, y, z, 0, 0. Derived,
  /// not permuted: the drift writes it (and the world before the first placement). The kicks
  /// compute the matrix from q, which costs less than keeping it in arrays.
  double* poseRows = nullptr;
  std::int32_t* firstSphere = nullptr;
  std::int32_t* sphereCount = nullptr;  ///< its template's, kept beside firstSphere for the gather
  std::int32_t* templateOf = nullptr;   ///< the body's template in `templates`
  std::int32_t* id = nullptr;      ///< stable id of the body in each slot
  std::int32_t* slotOf = nullptr;  ///< slot of each stable id (not permuted: rebuilt by IndexBodySlotsById)
  ClumpTemplateTable templates;
};

/// Doubles per pose row (ClumpStore::poseRows), a multiple of four.
inline constexpr int cPoseRow = 20;

/// Carves the store for `bodies` bodies and its table for `templates` templates of
/// `templateSpheres` component spheres in all.
void LayoutClumpStore(Arena& arena, std::int64_t bodies, std::int64_t templates, std::int64_t templateSpheres,
                      ClumpStore& outStore);

/// The order of the bodies after the spheres' permutation `sphereOrder` (new sphere slot k holds
/// old slot sphereOrder[k]): outOrder[new body slot] = old body slot, the bodies by the new slot
/// of their first sphere. outBodyBlock[0 .. blocks] splits the new body slots as sphereBlock splits
/// the sphere slots: block k gets the bodies whose first sphere it holds. Reads the owners as body
/// slots, before either store is permuted.
void OrderBodiesBySpheres(const ClumpStore& bodies, const ParticleStore& spheres, const std::int32_t* sphereOrder,
                          const std::int64_t* sphereBlock, int blocks, std::int32_t* outOrder,
                          std::int64_t* outBodyBlock);

/// Reorders the body arrays p = part, part + parts, ... of every one the order permutes (new slot
/// k takes old slot order[k]), through `scratch` (8 bytes per body); then IndexBodySlotsById once.
void PermuteClumpArrays(ClumpStore& ioBodies, const std::int32_t* order, void* scratch, int part, int parts);

void IndexBodySlotsById(ClumpStore& ioBodies);

/// owner[i] = map[owner[i]] for every sphere: body slots to stable ids (map = id) before the
/// bodies move, stable ids to the new slots (map = slotOf) after.
void RelabelOwners(ParticleStore& ioSpheres, const std::int32_t* map);

}  // namespace dem
