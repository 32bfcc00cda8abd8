#pragma once
/// One contact model per law, consumed the same way by every pass: the scalar reference and the
/// wide pair pass (contact_pass.cpp, pair_pass_wide.cpp), the float pair pass (pair_pass_float.cpp)
/// and the wall pass (wall_pass.cpp). A ContactModel composes four sub-models as compile-time
/// policies, as LAMMPS GRANULAR shares one model between `pair granular` and `fix wall/gran`:
/// normal (HertzNormal), damping (TsujiDamping), tangential (MindlinTangential; all three in
/// hertz_mindlin.h) and rolling (RollingResistance, rolling_lever.h). Each pass gathers a contact's
/// frame in its own way and hands it to SphereSphereContact or SphereWallContact, which run the
/// law and form the torques and rolling sizes; the passes then scatter what these return. The
/// expressions live here once, for every lane type, so the passes agree by construction: every
/// lane evaluates the same exact IEEE operations in the same order.

#include <array>
#include <type_traits>

#include "contact/contact_pass.h"
#include "contact/hertz_mindlin.h"
#include "contact/rolling_lever.h"

namespace dem {

/// A contact law of four sub-models; each is a policy type whose run-time choice (if any) is a
/// member, so the model reaches the law as one value.
template <class Normal, class Damping, class Tangential, class Rolling>
struct ContactModel {
  using RollingModel = Rolling;
  Normal normal{};
  Damping damping{};
  Tangential tangential{};
  Rolling rolling{};

  /// One contact's force: overlap dn (no force unless dn > 0), equivalent radius and mass, the
  /// old tangential displacement and the step dt.
  template <class T>
  DEM_ALWAYS_INLINE ContactForce<T> Force(const V3<T>& n, const T& dn, const V3<T>& vRel, const T& rStar,
                                          const T& mStar, const ContactLaw<T>& law, const V3<T>& history,
                                          const T& dt) const {
    const T zero = T(0.0);
    const auto touching = dn > zero;
    const T overlap = Max(dn, zero);
    const auto spring = normal.Of(law, rStar, overlap);
    const T vn = Dot(vRel, n);
    const T coefficient = damping.Coefficient(law, spring.stiffness, mStar);
    const T normalAlongN = damping.NormalAlongN(vn, spring.elastic, coefficient, dt, mStar);
    const V3<T> vt = vRel - vn * n;
    const T normalMagnitude = Max(normalAlongN, -normalAlongN);
    const auto t = tangential.Of(law, spring.sqrtRd, history, n, vt, dt, coefficient, spring.elastic, normalMagnitude);
    const V3<T> zeroV{zero, zero, zero};
    ContactForce<T> out;
    out.tangential = Select(touching, t.force, zeroV);
    out.force = Select(touching, normalAlongN * n + t.force, zeroV);
    out.history = Select(touching, t.displacement, zeroV);
    out.normalElastic = Select(touching, spring.elastic, zero);
    out.normalTotal = Select(touching, normalMagnitude, zero);
    return out;
  }
};

/// The Hertz-Mindlin law of docs/design.md section 1 with rolling sub-model kLever.
template <RollingLever kLever = RollingLever::kNone>
using HertzMindlinModel = ContactModel<HertzNormal, TsujiDamping, MindlinTangential, RollingResistance<kLever>>;

/// The model of a pass's choices, its rolling policy kLever.
template <RollingLever kLever>
inline HertzMindlinModel<kLever> ModelOf(const ContactChoice& choice) {
  HertzMindlinModel<kLever> model;
  model.damping.step = choice.damping;
  model.tangential.coulomb = choice.coulombNormal;
  model.rolling.normal = choice.rollingNormal;
  return model;
}

/// A contact's geometry and kinematics, as a pass gathers them: the unit normal n from i towards
/// j (or the wall), the overlap dn, the velocity of j's contact point minus i's, R*, m*, the
/// material pair's constants and the old tangential displacement. At a wall R* = R_i, m* = m_i.
template <class T>
struct ContactFrame {
  V3<T> n;
  T dn;
  V3<T> vRel;
  T rStar, mStar;
  ContactLaw<T> law;
  V3<T> history;
};

/// What a sphere-sphere contact adds onto its two spheres (besides c.force: +F on i, -F on j).
template <class T>
struct PairOutcome {
  ContactForce<T> c;
  V3<T> torqueI, torqueJ;  ///< the tangential force's torques (and relative-spin rolling) (unit: N m)
  T rollI, rollJ;          ///< own-spin rolling sizes mu_r |F| R_i for rollSum; zero otherwise (unit: N m)
};

/// What a sphere-wall contact adds onto its sphere (besides c.force).
template <class T>
struct WallOutcome {
  ContactForce<T> c;
  V3<T> torque;  ///< (unit: N m)
  T roll;        ///< own-spin rolling size for rollSum; zero otherwise (unit: N m)
};

/// A sphere-sphere contact: the lever arms armI, armJ from the centres to the contact point on
/// the line of centres (R - dn/2), the spins wi, wj, the pair's mu_r (read only with rolling), and
/// `comOffsets()`, which gives the two spheres' offsets from their bodies' centres of mass as
/// V3<T>[2] (called only for the body lever, so a pass loads them only then).
template <class Model, class T, class Offsets>
DEM_ALWAYS_INLINE PairOutcome<T> SphereSphereContact(const Model& model, const ContactFrame<T>& f, const T& dt,
                                                     const T& armI, const T& armJ, const V3<T>& wi, const V3<T>& wj,
                                                     const T& muR, Offsets&& comOffsets) {
  using R = typename Model::RollingModel;
  PairOutcome<T> out;
  out.c = model.Force(f.n, f.dn, f.vRel, f.rStar, f.mStar, f.law, f.history, dt);
  const V3<T> nCrossFt = Cross(f.n, out.c.tangential);
  out.torqueI = armI * nCrossFt, out.torqueJ = armJ * nCrossFt;
  const T zero(0.0);
  out.rollI = zero, out.rollJ = zero;
  if constexpr (R::cAny) {
    const T size = model.rolling.Size(muR, out.c.normalElastic, out.c.normalTotal);
    if constexpr (R::cRelative) {
      const V3<T> rolling = RelativeSpinTorque(wi, wj, f.n, size * f.rStar);
      out.torqueI = out.torqueI - rolling, out.torqueJ = out.torqueJ + rolling;
    }
    if constexpr (R::cSums) {
      T leverI = armI, leverJ = armJ;
      if constexpr (R::cBodyLever) {
        const std::array<V3<T>, 2> offset = comOffsets();
        const V3<T> zero3{zero, zero, zero};
        leverI = LeverFromCentreOfMass(offset[0], armI * f.n);
        leverJ = LeverFromCentreOfMass(offset[1], zero3 - armJ * f.n);
      }
      out.rollI = size * leverI, out.rollJ = size * leverJ;
    }
  }
  return out;
}

/// A sphere-wall contact: the sphere's lever arm `arm` (R_i - dn/2), its spin, mu_r of the pair
/// (read only with rolling) and `comOffset()`, its offset from its body's centre of mass (called
/// only for the body lever). A wall does not spin and has infinite radius and mass.
template <class Model, class T, class Offset>
DEM_ALWAYS_INLINE WallOutcome<T> SphereWallContact(const Model& model, const ContactFrame<T>& f, const T& dt,
                                                   const T& arm, const V3<T>& spin, const T& muR, Offset&& comOffset) {
  using R = typename Model::RollingModel;
  WallOutcome<T> out;
  out.c = model.Force(f.n, f.dn, f.vRel, f.rStar, f.mStar, f.law, f.history, dt);
  out.torque = arm * Cross(f.n, out.c.tangential);
  const T zero(0.0);
  out.roll = zero;
  if constexpr (R::cAny) {
    const T size = model.rolling.Size(muR, out.c.normalElastic, out.c.normalTotal);
    // LIGGGHTS's lever at a wall is the contact radius R_i - dn/2.
    if constexpr (R::cRelative) out.torque = out.torque - RelativeSpinTorque(spin, V3<T>{zero, zero, zero}, f.n, size * arm);
    if constexpr (R::cSums) {
      T lever = arm;
      if constexpr (R::cBodyLever) lever = LeverFromCentreOfMass(comOffset(), arm * f.n);
      out.roll = size * lever;
    }
  }
  return out;
}

/// Calls run(model, record, alike) with the features' contact model (ModelOf: the rolling policy
/// compiled, the other choices as its values) and recordContacts and alikeSpheres as
/// std::integral_constant arguments, so each pass picks its compiled variant in one place (a pass
/// that has no use for one of them ignores it and compiles one variant less).
template <class Run>
void WithModel(const ContactFeatures& features, Run&& run) {
  const auto withAlike = [&](const auto& model, auto record) {
    if (features.alikeSpheres) run(model, record, std::true_type{});
    else run(model, record, std::false_type{});
  };
  const auto withRecord = [&](const auto& model) {
    if (features.recordContacts) withAlike(model, std::true_type{});
    else withAlike(model, std::false_type{});
  };
  using L = RollingLever;
  const ContactChoice& c = features.model;
  switch (c.rolling) {
    case L::kNone: return withRecord(ModelOf<L::kNone>(c));
    case L::kSphere: return withRecord(ModelOf<L::kSphere>(c));
    case L::kBody: return withRecord(ModelOf<L::kBody>(c));
    case L::kRelative: return withRecord(ModelOf<L::kRelative>(c));
  }
}

}  // namespace dem
