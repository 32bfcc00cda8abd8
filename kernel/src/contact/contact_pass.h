#pragma once
/// The force passes: sphere-sphere over the pair list, then sphere-wall over the walls. They add
/// into the store's force, torque and (rolling scenes) rollSum arrays, which the integrator has
/// reset to gravity first. Each pass is instantiated per feature set, so a scene without rolling
/// friction or contact recording runs code without either.

#include "contact/material_table.h"
#include "contact/contact_choice.h"
#include "contact/pair_list.h"
#include "contact/sphere_sums.h"
#include "contact/wall_candidates.h"
#include "dem/scene_desc.h"
#include "store/particle_store.h"
#include "store/wall_store.h"

namespace dem {

/// What a force pass compiles and reads: the contact model's choices (one value per sub-model;
/// contact_model.h turns them into the law) and the pass's own options.
struct ContactFeatures {
  ContactChoice model = {};     ///< the double law's sub-models (the float law: rolling only)
  bool recordContacts = false;  ///< keep force magnitudes for World::Contacts
  bool floatPairs = false;      ///< sphere-sphere law in float (pair_pass_float.h)
  /// Every sphere has the same radius, mass and material (SpheresAlike), so the double passes
  /// take R*, m* and the material-pair constants once per pass instead of per contact.
  bool alikeSpheres = false;

  /// Whether some pair has mu_r > 0.
  bool Rolling() const { return model.rolling != RollingLever::kNone; }
  /// Whether the passes sum into ParticleStore::rollSum (so the store has it).
  bool SumsRolling() const { return dem::SumsRolling(model.rolling); }
  /// Whether the passes read the spheres' offsets from their bodies' centres (ParticleStore::comOff*).
  bool BodyLever() const { return model.rolling == RollingLever::kBody; }
};

/// The features of a scene (alikeSpheres aside, which needs the spheres): its rolling choices
/// come to one RollingLever here, the body lever only where there are bodies to have it.
ContactFeatures ContactFeaturesOf(const SceneDesc& scene, bool hasClumps);

/// Sphere-sphere contact forces for every pair of the list, scattered in pair order: the wide
/// pass of this build's SIMD backend (pair_pass_wide.h, or pair_pass_float.h for floatPairs),
/// with the bits of the scalar reference.
void ComputePairForces(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                       double dt, ContactFeatures features);

/// ComputePairForces with the sums of spheres [slotBegin, slotEnd), which must hold every sphere
/// the pairs touch, kept in `scratch`'s 64-byte rows during the pass (sphere_sums.h): the same
/// bits, a cheaper scatter, and two passes over those spheres' sums to pay for it, so it suits a
/// list with about as many pairs as the range has spheres or more. The float law ignores scratch.
void ComputePairForcesInRows(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                             ContactFeatures features, SphereSums& scratch, std::int64_t slotBegin,
                             std::int64_t slotEnd);

/// The scalar reference pass (one pair at a time, in float for floatPairs), whatever the build;
/// tests and benchmarks compare the wide pass against it.
void ComputePairForcesScalar(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                             double dt, ContactFeatures features);

/// Sphere-wall contact forces of wall `wall` on its candidate spheres whose slots lie in
/// [slotBegin, slotEnd), in slot order (the others cannot touch; see wall_candidates.h), added onto
/// their sums rows in `ioSums` (which hold the pair pass's sums; after the last wall a sphere
/// scene's second half kick, KickFromSums, gives the store its forces and a clump scene's gather
/// reads them onto the bodies), and the wall histories into the store. A sphere
/// is listed once per wall, so disjoint ranges of one wall touch different spheres and can run at
/// the same time; the walls go one after the other, in scene order, so that every sphere takes its
/// wall contacts in that order. The world gives each thread its sphere block, though a floor's
/// contacts all lie in the lowest block: a thread then writes the forces of the spheres it kicks;
/// equal shares of the candidates would have the other core write them, which measures slower
/// (docs/performance.md). The spheres' kinematics come from their rows (kinematic_rows.h).
///
/// A moving wall also adds the power it puts into these contacts, the sum of F . v_wall over them
/// in slot order (F the force on the sphere), onto ioWallPower (unit: W): the energy guard's
/// account of the walls' work (World::WallWork). A standing wall compiles without it and leaves
/// ioWallPower as it is.
void ComputeWallForces(ParticleStore& ioStore, const WallStore& walls, const WallCandidates& candidates,
                       const MaterialTable& materials, double dt, ContactFeatures features, int wall,
                       std::int64_t slotBegin, std::int64_t slotEnd, SphereSums& ioSums, double& ioWallPower);

}  // namespace dem
