#pragma once
/// The force passes: sphere-sphere over the pair list, then sphere-wall over the walls. They add
/// into the store's force, torque and (rolling scenes) rollSum arrays, which the integrator has
/// reset to gravity first. Each pass is instantiated per feature set, so a scene without rolling
/// friction or contact recording runs code without either.

#include <type_traits>

#include "contact/material_table.h"
#include "contact/normal_force_choice.h"
#include "contact/pair_list.h"
#include "contact/sphere_sums.h"
#include "contact/wall_candidates.h"
#include "store/particle_store.h"
#include "store/wall_store.h"

namespace dem {

/// The rolling-friction torque as the passes compile it: EDEM's own-spin model with its lever R_i
/// (the passes sum mu_r |F_n| R_i into rollSum and the integrator applies it), or LIGGGHTS's
/// relative-spin model (the passes add the torque itself; rolling_lever.h).
enum class RollingLever {
  kNone,      ///< no pair has mu_r > 0: no rolling code
  kSphere,    ///< own spin; contact point to the sphere's centre, R_i - dn/2 (docs/design.md section 1)
  kBody,      ///< own spin; contact point to the body's centre of mass (EDEM's R_i; reads ParticleStore::comOff*)
  kRelative,  ///< relative spin, R* (LIGGGHTS 3.8 `rolling_friction cdt`; ERollingModel::RelativeSpin)
};

/// Whether the passes sum rolling sizes into rollSum for the integrator (the own-spin model).
constexpr bool SumsRolling(RollingLever lever) { return lever == RollingLever::kSphere || lever == RollingLever::kBody; }

struct ContactFeatures {
  bool rolling = false;         ///< some pair has mu_r > 0
  bool recordContacts = false;  ///< keep force magnitudes for World::Contacts
  bool floatPairs = false;      ///< sphere-sphere law in float (pair_pass_float.h)
  bool bodyLever = false;       ///< rolling lever from the body's centre of mass (clump scenes, double)
  /// Every sphere has the same radius, mass and material (SpheresAlike), so the double passes
  /// take R*, m* and the material-pair constants once per pass instead of per contact.
  bool alikeSpheres = false;
  bool relativeSpin = false;  ///< LIGGGHTS's relative-spin rolling model (double; ERollingModel::RelativeSpin)
  NormalForceChoice normal = {};  ///< the law's run-time choices (double only)

  RollingLever Lever() const {
    if (!rolling) return RollingLever::kNone;
    return relativeSpin ? RollingLever::kRelative : bodyLever ? RollingLever::kBody : RollingLever::kSphere;
  }
  /// Whether the passes sum into ParticleStore::rollSum (so the store has it).
  bool SumsRolling() const { return dem::SumsRolling(Lever()); }
};

/// Calls run(lever, record, alike, normal) with the features' rolling lever, recordContacts and
/// alikeSpheres as std::integral_constant arguments, so each pass picks its compiled variant in
/// one place (a pass that has no use for one of them ignores it and compiles one variant less),
/// and features.normal as it is.
template <class Run>
void WithFeatures(ContactFeatures features, Run&& run) {
  const NormalForceChoice normal = features.normal;
  const auto withAlike = [&](auto lever, auto record) {
    if (features.alikeSpheres) run(lever, record, std::true_type{}, normal);
    else run(lever, record, std::false_type{}, normal);
  };
  const auto withRecord = [&](auto lever) {
    if (features.recordContacts) withAlike(lever, std::true_type{});
    else withAlike(lever, std::false_type{});
  };
  using L = RollingLever;
  switch (features.Lever()) {
    case L::kNone: return withRecord(std::integral_constant<L, L::kNone>{});
    case L::kSphere: return withRecord(std::integral_constant<L, L::kSphere>{});
    case L::kBody: return withRecord(std::integral_constant<L, L::kBody>{});
    case L::kRelative: return withRecord(std::integral_constant<L, L::kRelative>{});
  }
}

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
void ComputeWallForces(ParticleStore& ioStore, const WallStore& walls, const WallCandidates& candidates,
                       const MaterialTable& materials, double dt, ContactFeatures features, int wall,
                       std::int64_t slotBegin, std::int64_t slotEnd, SphereSums& ioSums);

}  // namespace dem
