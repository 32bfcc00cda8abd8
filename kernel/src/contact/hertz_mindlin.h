#pragma once
/// The sub-models of the Hertz-Mindlin (no-slip) contact law of docs/design.md section 1, each a
/// policy written once for any lane type T (double, float, and the wide types of simd/): the
/// normal spring (HertzNormal), its damper (TsujiDamping) and the tangential spring with its
/// Coulomb limit (MindlinTangential). ContactModel (contact_model.h) composes them with a rolling
/// policy (rolling_lever.h). No loops, no memory access, no libm beyond sqrt: the caller gathers
/// the kinematics and scatters the result.
///
/// Conventions: n is the unit normal from body i towards body j (or the wall); vRel is the
/// velocity of j's contact point minus i's; every force returned acts on i (j gets its negative).

#include "contact/contact_choice.h"
#include "core/base.h"
#include "simd/lane_math.h"

namespace dem {

/// Material-pair constants of a contact (see MaterialTable).
template <class T>
struct ContactLaw {
  T eStar;       ///< (unit: Pa)
  T gStar;       ///< (unit: Pa)
  T dampFactor;  ///< 2 sqrt(5/6) |beta| (unit: 1)
  T shearRatio;  ///< sqrt(S_t / S_n) = sqrt(4 G* / E*), so one sqrt serves both dampers (unit: 1)
  T muS;         ///< (unit: 1)
};

template <class T>
struct ContactForce {
  V3<T> force;       ///< F_n + F_nd + F_t on i (unit: N)
  V3<T> tangential;  ///< F_t on i (unit: N)
  V3<T> history;     ///< updated tangential displacement delta_t (unit: m)
  T normalElastic;   ///< |F_n|, the Hertz part, which scales rolling friction (unit: N)
  T normalTotal;     ///< |F_n + F_nd| (unit: N)
};

/// The Hertz normal spring (docs/design.md section 1): S_n = 2 E* sqrt(R* dn) and
/// F_n = (4/3) E* sqrt(R*) dn^(3/2), with sqrt(R* dn), which the tangential spring shares.
struct HertzNormal {
  template <class T>
  struct Spring {
    T sqrtRd;     ///< sqrt(R* dn) (unit: m)
    T stiffness;  ///< S_n (unit: N/m)
    T elastic;    ///< |F_n| (unit: N)
  };

  template <class T>
  static DEM_ALWAYS_INLINE Spring<T> Of(const ContactLaw<T>& law, const T& rStar, const T& overlap) {
    const T sqrtRd = Sqrt(rStar * overlap);
    return {sqrtRd, T(2.0) * law.eStar * sqrtRd, T(4.0 / 3.0) * law.eStar * sqrtRd * overlap};
  }
};

/// The normal damper F_nd = c v_n: the Tsuji et al. 1992 form with the EDEM/LIGGGHTS factor
/// 2 sqrt(5/6), which keeps the restitution equal to e at every speed, c = 2 sqrt(5/6) |beta|
/// sqrt(S_n m*); `step` picks the normal velocity it takes.
struct TsujiDamping {
  EDampingStep step = EDampingStep::HalfStep;

  template <class T>
  static DEM_ALWAYS_INLINE T Coefficient(const ContactLaw<T>& law, const T& stiffness, const T& mStar) {
    return law.dampFactor * Sqrt(stiffness * mStar);
  }

  /// F_n + F_nd on i along n (repulsion is negative), from the normal velocity vn.
  ///
  /// Velocity Verlet hands the pass the half-step velocity, half a step behind the force, which
  /// makes a damped impact lose more than e says (docs/physics-verification.md). The end-of-step
  /// form damps the normal velocity the pair will have after this step's second half-kick, v_end =
  /// v_n - dt F / (2 m*) with F = c v_end - F_n its own force, solved for v_end. For a binary
  /// impact that leaves an error second order in dt; in a packing it ignores the other contacts'
  /// pushes, so a resting contact carries F_n / (1 + c dt / (2 m*)) (docs/physics-verification.md).
  template <class T>
  DEM_ALWAYS_INLINE T NormalAlongN(const T& vn, const T& elastic, const T& coefficient, const T& dt,
                                   const T& mStar) const {
    T dampedVn = vn;
    if (step == EDampingStep::EndOfStep) {
      const T halfStepPerMass = T(0.5) * dt / mStar;
      dampedVn = (vn + halfStepPerMass * elastic) / (T(1.0) + halfStepPerMass * coefficient);
    }
    return coefficient * dampedVn - elastic;
  }
};

/// The Mindlin tangential spring S_t = 8 G* sqrt(R* dn) with its damper and the Coulomb limit
/// mu_s |F|, |F| the total normal force or (`coulomb` Elastic) its Hertz part.
struct MindlinTangential {
  ENormalForce coulomb = ENormalForce::Total;

  template <class T>
  struct Result {
    V3<T> force;         ///< F_t on i (unit: N)
    V3<T> displacement;  ///< the new history delta_t (unit: m)
  };

  /// From the old displacement `history`, the tangential velocity vt, the normal damper's
  /// coefficient and the two normal force sizes.
  template <class T>
  DEM_ALWAYS_INLINE Result<T> Of(const ContactLaw<T>& law, const T& sqrtRd, const V3<T>& history, const V3<T>& n,
                                 const V3<T>& vt, const T& dt, const T& normalDamping, const T& elastic,
                                 const T& normalTotal) const {
    const T tiny = TinyOf<T>();
    const T stiffness = T(8.0) * law.gStar * sqrtRd;
    // Rotate the old displacement into the current tangent plane keeping its length (the
    // rigid-rotation correction of LIGGGHTS' tangential history), then integrate.
    const T oldLength2 = Dot(history, history);
    const V3<T> projected = history - Dot(history, n) * n;
    const T projectedLength2 = Dot(projected, projected);
    // A history that has turned (nearly) onto the normal leaves only rounding noise in the plane;
    // scaled back up that noise would be a large spring pointing anywhere, so it is dropped.
    const T rescale = Select(projectedLength2 > T(1e-12) * oldLength2,
                             Sqrt(oldLength2 / Max(projectedLength2, tiny)), T(0.0));
    V3<T> displacement = rescale * projected + dt * vt;
    // 2 sqrt(5/6) |beta| sqrt(S_t m*), with sqrt(S_t m*) = sqrt(S_n m*) sqrt(4 G*/E*).
    const T damping = normalDamping * law.shearRatio;
    V3<T> tangential = stiffness * displacement + damping * vt;
    // Coulomb limit |F_t| <= mu_s |F|: when exceeded the contact slides and the spring is reset
    // to the displacement whose spring force alone is the limiting force (as LIGGGHTS'
    // tangential history does). Subtracting the damping part instead, (F_lim - c_t v_t) / S_t,
    // leaves the spring pointing against the force whenever c_t |v_t| > F_lim, and as S_t grows
    // with the overlap the friction then pushes the grain along its slip: it adds energy.
    const T limit = law.muS * (coulomb == ENormalForce::Elastic ? elastic : normalTotal);
    const T tangential2 = Dot(tangential, tangential);
    const auto sliding = tangential2 > limit * limit;
    // Where no lane slides the scale is 1 and the spring stays: the same bits without the square
    // root and the two divisions, which are a third of the law's time on Zen 1.
    if (!AllZeroW(sliding)) {
      const T slideScale = Select(sliding, limit / Sqrt(Max(tangential2, tiny)), T(1.0));
      tangential = slideScale * tangential;
      const T invStiffness = T(1.0) / Max(stiffness, tiny);
      const V3<T> slidDisplacement = invStiffness * tangential;
      displacement = Select(sliding, slidDisplacement, displacement);
    }
    return {tangential, displacement};
  }
};

}  // namespace dem
