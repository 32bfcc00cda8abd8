#pragma once
/// The Hertz-Mindlin (no-slip) contact law of docs/design.md section 1, written once for any lane
/// type T (double, float, and the wide types of simd/). No loops, no memory access, no libm
/// beyond sqrt: the caller gathers the kinematics and scatters the result.
///
/// Conventions: n is the unit normal from body i towards body j (or the wall); vRel is the
/// velocity of j's contact point minus i's; every force returned acts on i (j gets its negative).

#include "contact/normal_force_choice.h"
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

/// One contact: overlap dn (no force unless dn > 0), equivalent radius and mass, the old
/// tangential displacement, the step dt and the run-time choices (NormalForceChoice).
template <class T>
DEM_ALWAYS_INLINE ContactForce<T> HertzMindlin(const V3<T>& n, const T& dn, const V3<T>& vRel, const T& rStar,
                                               const T& mStar, const ContactLaw<T>& law, const V3<T>& history,
                                               const T& dt, const NormalForceChoice& choice = {}) {
  const T zero = T(0.0);
  const T tiny = TinyOf<T>();
  const auto touching = dn > zero;
  const T overlap = Max(dn, zero);
  const T sqrtRd = Sqrt(rStar * overlap);

  // Hertz normal force and its damping (docs/design.md section 1; Tsuji et al. 1992 form with the
  // EDEM/LIGGGHTS factor 2 sqrt(5/6), which keeps the restitution equal to e at every speed).
  const T normalStiffness = T(2.0) * law.eStar * sqrtRd;
  const T tangentialStiffness = T(8.0) * law.gStar * sqrtRd;
  const T elastic = T(4.0 / 3.0) * law.eStar * sqrtRd * overlap;
  const T vn = Dot(vRel, n);
  const T normalDamping = law.dampFactor * Sqrt(normalStiffness * mStar);
  // Velocity Verlet hands the pass the half-step velocity, half a step behind the force, which
  // makes a damped impact lose more than e says (docs/physics-verification.md). The end-of-step
  // form damps the normal velocity the pair will have after this step's second half-kick, v_end =
  // v_n - dt F / (2 m*) with F = c v_end - F_n its own force, solved for v_end. For a binary
  // impact that leaves an error second order in dt; in a packing it ignores the other contacts'
  // pushes, so a resting contact carries F_n / (1 + c dt / (2 m*)) (docs/physics-verification.md).
  T dampedVn = vn;
  if (choice.dampEndOfStep) {
    const T halfStepPerMass = T(0.5) * dt / mStar;
    dampedVn = (vn + halfStepPerMass * elastic) / (T(1.0) + halfStepPerMass * normalDamping);
  }
  const T normalAlongN = normalDamping * dampedVn - elastic;  // on i, along n: repulsion is negative
  const V3<T> vt = vRel - vn * n;

  // Mindlin tangential spring: rotate the old displacement into the current tangent plane keeping
  // its length (the rigid-rotation correction of LIGGGHTS' tangential history), then integrate.
  const T oldLength2 = Dot(history, history);
  const V3<T> projected = history - Dot(history, n) * n;
  const T projectedLength2 = Dot(projected, projected);
  // A history that has turned (nearly) onto the normal leaves only rounding noise in the plane;
  // scaled back up that noise would be a large spring pointing anywhere, so it is dropped.
  const T rescale = Select(projectedLength2 > T(1e-12) * oldLength2,
                           Sqrt(oldLength2 / Max(projectedLength2, tiny)), T(0.0));
  V3<T> displacement = rescale * projected + dt * vt;

  // 2 sqrt(5/6) |beta| sqrt(S_t m*), with sqrt(S_t m*) = sqrt(S_n m*) sqrt(4 G*/E*).
  const T tangentialDamping = normalDamping * law.shearRatio;
  V3<T> tangential = tangentialStiffness * displacement + tangentialDamping * vt;

  // Coulomb limit |F_t| <= mu_s |F_n + F_nd|: when exceeded the contact slides and the spring
  // is reset to the displacement whose spring force alone is the limiting force (as LIGGGHTS'
  // tangential history does). Subtracting the damping part instead, (F_lim - c_t v_t) / S_t,
  // leaves the spring pointing against the force whenever c_t |v_t| > F_lim, and as S_t grows
  // with the overlap the friction then pushes the grain along its slip: it adds energy.
  const T normalMagnitude = Max(normalAlongN, -normalAlongN);
  const T limit = law.muS * (choice.coulombElastic ? elastic : normalMagnitude);
  const T tangential2 = Dot(tangential, tangential);
  const auto sliding = tangential2 > limit * limit;
  // Where no lane slides the scale is 1 and the spring stays: the same bits without the square
  // root and the two divisions, which are a third of the law's time on Zen 1.
  if (!AllZeroW(sliding)) {
    const T slideScale = Select(sliding, limit / Sqrt(Max(tangential2, tiny)), T(1.0));
    tangential = slideScale * tangential;
    const T invStiffness = T(1.0) / Max(tangentialStiffness, tiny);
    const V3<T> slidDisplacement = invStiffness * tangential;
    displacement = Select(sliding, slidDisplacement, displacement);
  }

  const V3<T> zeroV{zero, zero, zero};
  ContactForce<T> out;
  out.tangential = Select(touching, tangential, zeroV);
  out.force = Select(touching, normalAlongN * n + tangential, zeroV);
  out.history = Select(touching, displacement, zeroV);
  out.normalElastic = Select(touching, elastic, zero);
  out.normalTotal = Select(touching, normalMagnitude, zero);
  return out;
}

}  // namespace dem
