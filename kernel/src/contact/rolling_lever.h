#pragma once
/// The rolling sub-model of the contact law (RollingResistance, a policy of ContactModel in
/// contact_model.h) and its pieces, for any lane type T: the lever of EDEM's model from the
/// body's centre of mass (RollingLever::kBody), and the torque of LIGGGHTS's relative-spin model
/// (RollingLever::kRelative).
///
/// docs/design.md section 1 takes R_i from the contact point to the sphere's centre, R_i - dn/2
/// (RollingLever::kSphere, the default). EDEM's documentation of its standard rolling model takes
/// it from the contact point to the particle's centre of mass: for a sphere of a clump that is
/// |o + c|, o the sphere's centre minus the body's centre of mass and c the contact point from
/// the sphere's centre. For a lone sphere o = 0 and the two agree.

#include "contact/contact_choice.h"
#include "core/base.h"
#include "simd/lane_math.h"

namespace dem {

template <class T>
inline T LeverFromCentreOfMass(const V3<T>& centreOffset, const V3<T>& toContact) {
  const V3<T> r = centreOffset + toContact;
  return Sqrt(Dot(r, r));
}

/// LIGGGHTS 3.8's `rolling_friction cdt` (src/rolling_model_cdt.h there): the torque
/// size w_hat with w = wi - wj (a wall: wj = 0), less its part along the normal n; body i takes
/// minus it, j plus it. `size` = mu_r |F_n| R with F_n the Hertz (elastic) part and R = R* between
/// two spheres, R_i - dn/2 at a wall. Zero where w = 0; no cap: a spin it reverses, it reverses.
template <class T>
inline V3<T> RelativeSpinTorque(const V3<T>& wi, const V3<T>& wj, const V3<T>& n, const T& size) {
  const V3<T> w = wi - wj;
  const T spin = Sqrt(Dot(w, w));
  const auto spinning = spin > T(0.0);
  const T scale = Select(spinning, size / Select(spinning, spin, T(1.0)), T(0.0));
  const V3<T> m = scale * w;
  return m - Dot(m, n) * n;
}

/// The rolling sub-model, compiled per RollingLever (it decides what the passes load and store):
/// the size mu_r |F| of its torque, |F| the Hertz part F_n or (`normal` Total) |F_n + F_nd|.
template <RollingLever kLever>
struct RollingResistance {
  static constexpr RollingLever cLever = kLever;
  static constexpr bool cAny = kLever != RollingLever::kNone;       ///< some pair has mu_r > 0
  static constexpr bool cSums = SumsRolling(kLever);                 ///< own spin: sizes into rollSum
  static constexpr bool cRelative = kLever == RollingLever::kRelative;  ///< relative spin: a torque
  static constexpr bool cBodyLever = kLever == RollingLever::kBody;  ///< the lever from the body's centre of mass
  ENormalForce normal = ENormalForce::Elastic;

  /// mu_r |F| of a contact whose law gave `elastic` (F_n) and `total` (|F_n + F_nd|).
  template <class T>
  DEM_ALWAYS_INLINE T Size(const T& muR, const T& elastic, const T& total) const {
    return muR * (normal == ENormalForce::Total ? total : elastic);
  }
};

}  // namespace dem
