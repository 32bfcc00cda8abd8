#pragma once
/// The contact model's choices as the passes receive them: one value per sub-model, made once from
/// the scene (ContactFeaturesOf) and read by the law through its policies (contact_model.h). A
/// header of its own, so that the passes' interface (contact_pass.h) names them without the lane
/// types.

#include "dem/scene_desc.h"

namespace dem {

/// The rolling sub-model, the one value a scene's rolling choices (ERollingModel, ERollingLever,
/// whether any pair has mu_r > 0, whether the scene has clumps) come to: EDEM's own-spin model
/// with its lever R_i (the passes sum mu_r |F_n| R_i into rollSum and the integrator applies it),
/// or LIGGGHTS's relative-spin model (the passes add the torque itself; rolling_lever.h). The
/// passes compile one variant per value: it decides what they load and store.
enum class RollingLever {
  kNone,      ///< no pair has mu_r > 0: no rolling code
  kSphere,    ///< own spin; contact point to the sphere's centre, R_i - dn/2 (docs/design.md section 1)
  kBody,      ///< own spin; contact point to the body's centre of mass (EDEM's R_i; reads ParticleStore::comOff*)
  kRelative,  ///< relative spin, R* (LIGGGHTS 3.8 `rolling_friction cdt`; ERollingModel::RelativeSpin)
};

/// Whether the passes sum rolling sizes into rollSum for the integrator (the own-spin model).
constexpr bool SumsRolling(RollingLever lever) { return lever == RollingLever::kSphere || lever == RollingLever::kBody; }

/// One value per sub-model of the double law ([model] of a scene file; docs/design.md's are the
/// defaults). The rolling one is compiled (RollingLever); the other three are read at run time,
/// each the same for every contact of a pass (a branch that never mispredicts): as template
/// flags they would multiply every pass's variants eightfold, which the sanitizer build took
/// minutes to compile. The float law takes the defaults (the scene check refuses the others).
struct ContactChoice {
  RollingLever rolling = RollingLever::kNone;
  /// The normal force of the rolling size mu_r |F| R: the Hertz part F_n or |F_n + F_nd|.
  ENormalForce rollingNormal = ENormalForce::Elastic;
  /// The normal force of the Coulomb limit mu_s |F|.
  ENormalForce coulombNormal = ENormalForce::Total;
  /// The normal velocity the normal damper takes.
  EDampingStep damping = EDampingStep::HalfStep;
};

}  // namespace dem
