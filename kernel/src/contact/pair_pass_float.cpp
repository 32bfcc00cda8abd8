// The float sphere-sphere pair pass.
//
// What is float: the contact frame and the contact law (contact_model.h for float lanes). What
// stays double: positions, velocities, the per-sphere sums, the tangential history between
// steps (stored in double, holding float values), the range test, the walls and the integrator.
// Two quantities are formed in double before they are rounded, because in float they would keep
// few digits: the centre difference d = x_j - x_i (positions ~0.1 m, overlaps ~1e-6 m), and
// gap2 = (R_i + R_j)^2 - |d|^2, from which dn = gap2 / (R_i + R_j + |d|) keeps float's relative
// precision where sumR - |d| in float would cancel to a few bits.
//
// Data flow per batch of cFloatLanes in-range pairs (live_pairs.h): gather each input as two
// DoubleW halves (d and gap2 computed there in double), round them to one FloatW, evaluate
// SpherePairContact, widen the results back to double halves and scatter them in pair order.
// The reference (one pair at a time, float) rounds the same doubles, evaluates the same template
// and scatters alike; every step is an exact IEEE operation or a round-to-nearest conversion,
// so the two give the same bits (tests/property).
#include "contact/pair_pass_float.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "contact/contact_model.h"
#include "contact/live_pairs.h"
#include "contact/pair_params_gather.h"
#include "contact/sphere_scatter.h"
#include "simd/simd.h"

namespace dem {

namespace {

using simd::FloatW;
constexpr int cFloatLanes = simd::cFloatWidth;
static_assert(cFloatLanes == 2 * cLanes, "a float register holds two DoubleW halves");

/// A contact's inputs in lanes of T: float for the reference, FloatW for the wide pass.
template <class T>
struct PairInputs {
  V3<T> d;   ///< x_j - x_i
  T gap2;    ///< (R_i + R_j)^2 - |d|^2, from double
  T ri, rj;
  V3<T> vi, vj, wi, wj;
  T invMi, invMj;
  ContactLaw<T> law;
  T muR;
  V3<T> history;
};

template <class T>
struct PairResults {
  V3<T> force, torqueI, torqueJ, tangential, history;
  T rollI, rollJ, overlap, normalTotal;
};

template <class T, bool kRolling>
inline PairResults<T> SpherePairContact(const PairInputs<T>& in, const T& dt) {
  const T one(1.0f), half(0.5f);
  // Contact frame: n from i to j, overlap from the double-accurate gap2, lever arms R - dn/2.
  const T dist = Sqrt(Dot(in.d, in.d));
  const V3<T> n = (one / dist) * in.d;
  const T sumR = in.ri + in.rj;
  const T dn = in.gap2 / (sumR + dist);
  const T armI = in.ri - half * dn, armJ = in.rj - half * dn;
  const V3<T> vRel = (in.vj - armJ * Cross(in.wj, n)) - (in.vi + armI * Cross(in.wi, n));
  const T rStar = in.ri * in.rj / sumR;
  const T mStar = one / (in.invMi + in.invMj);
  // The double law's model with the defaults (the scene check refuses the other choices and the
  // levers but the sphere's with the float law).
  const HertzMindlinModel<kRolling ? RollingLever::kSphere : RollingLever::kNone> model{};
  const ContactFrame<T> frame{n, dn, vRel, rStar, mStar, in.law, in.history};
  const auto noOffsets = [] { return std::array<V3<T>, 2>{}; };
  const PairOutcome<T> o = SphereSphereContact(model, frame, dt, armI, armJ, in.wi, in.wj, in.muR, noOffsets);
  PairResults<T> out;
  out.force = o.c.force;
  out.torqueI = o.torqueI;
  out.torqueJ = o.torqueJ;
  out.tangential = o.c.tangential;
  out.history = o.c.history;
  out.rollI = o.rollI;
  out.rollJ = o.rollJ;
  out.overlap = dn;
  out.normalTotal = o.c.normalTotal;
  return out;
}

/// One pair's result, in double, onto its spheres and its pair slot.
template <bool kRolling, bool kRecord>
inline void ScatterPair(ParticleStore& s, PairList& pairs, std::int64_t p, const PairResults<double>& r) {
  const std::int32_t i = pairs.a[p], j = pairs.b[p];
  pairs.histX[p] = r.history.x, pairs.histY[p] = r.history.y, pairs.histZ[p] = r.history.z;
  ApplyToSphere(s, i, 1.0, r.force, r.torqueI);
  ApplyToSphere(s, j, -1.0, r.force, r.torqueJ);
  if constexpr (kRolling) {
    s.rollSum[i] += r.rollI;
    s.rollSum[j] += r.rollJ;
  }
  if constexpr (kRecord) {
    pairs.overlap[p] = r.overlap;
    pairs.normalForce[p] = r.normalTotal;
    pairs.tangentialForce[p] = std::sqrt(Dot(r.tangential, r.tangential));
  }
}

inline double Widen(float x) { return static_cast<double>(x); }
inline V3<double> Widen(const V3<float>& v) { return {Widen(v.x), Widen(v.y), Widen(v.z)}; }

// ---- the reference: one pair at a time.

template <bool kRolling, bool kRecord>
void PairPassFloatScalar(ParticleStore& s, PairList& pairs, const MaterialTable& materials, double dt) {
  const float dtF = static_cast<float>(dt);
  const auto f = [](double x) { return static_cast<float>(x); };
  const auto f3 = [&](double x, double y, double z) { return V3<float>{f(x), f(y), f(z)}; };
  ForEachLiveBatch<1, kRecord>(s, pairs, [&](const LiveRun& live, int) {
    const std::int64_t p = live.pair[0];
    const std::int32_t i = pairs.a[p], j = pairs.b[p];
    const V3<double> d{s.posX[j] - s.posX[i], s.posY[j] - s.posY[i], s.posZ[j] - s.posZ[i]};
    const double sumR = s.radius[i] + s.radius[j];
    const PairParams& law = materials.Pair(s.material[i], s.material[j]);
    const PairInputs<float> in{f3(d.x, d.y, d.z), f(sumR * sumR - Dot(d, d)), f(s.radius[i]), f(s.radius[j]),
                               f3(s.velX[i], s.velY[i], s.velZ[i]), f3(s.velX[j], s.velY[j], s.velZ[j]),
                               f3(s.angX[i], s.angY[i], s.angZ[i]), f3(s.angX[j], s.angY[j], s.angZ[j]),
                               f(s.invMass[i]), f(s.invMass[j]),
                               LawOf<float>(law),
                               f(law.muR), f3(pairs.histX[p], pairs.histY[p], pairs.histZ[p])};
    const PairResults<float> r = SpherePairContact<float, kRolling>(in, dtF);
    const PairResults<double> wide{Widen(r.force),      Widen(r.torqueI), Widen(r.torqueJ),
                                   Widen(r.tangential), Widen(r.history), Widen(r.rollI),
                                   Widen(r.rollJ),      Widen(r.overlap), Widen(r.normalTotal)};
    ScatterPair<kRolling, kRecord>(s, pairs, p, wide);
  });
}

// ---- the wide pass: cFloatLanes pairs, inputs gathered as two DoubleW halves.

/// The two halves' slot indices of one batch.
struct HalfIndex {
  IntW a[2], b[2], param[2];
};

inline FloatW GatherF(const double* base, const IntW (&index)[2]) {
  return simd::ToFloatW(GatherW(base, index[0]), GatherW(base, index[1]));
}

inline FloatW GatherParamF(const MaterialTable& materials, std::size_t fieldOffset, const IntW (&index)[2]) {
  return GatherF(ParamField(materials, fieldOffset), index);
}

/// Lane k of a FloatW as a double, through the two widened halves.
struct WideRow {
  alignas(64) double v[cFloatLanes];
  explicit WideRow(const FloatW& x) {
    StoreW(v, simd::ToDoubleLoW(x));
    StoreW(v + cLanes, simd::ToDoubleHiW(x));
  }
};
struct WideRow3 {
  WideRow x, y, z;
  explicit WideRow3(const V3<FloatW>& a) : x(a.x), y(a.y), z(a.z) {}
  V3<double> At(int k) const { return {x.v[k], y.v[k], z.v[k]}; }
};

template <bool kRolling, bool kRecord>
void PairPassFloatWide(ParticleStore& s, PairList& pairs, const MaterialTable& materials, double dt) {
  const FloatW dtF(static_cast<float>(dt));
  RunScatter<kRolling> scatter(s);
  ForEachLiveBatch<cFloatLanes, kRecord>(s, pairs, [&](const LiveRun& live, int lanes) {
    // The slots, distances and histories the range test listed (padding lanes repeat a listed
    // pair, so they compute finite values nobody reads), in two DoubleW halves.
    HalfIndex ix;
    DoubleW dx[2], dy[2], dz[2], gap2[2];
    for (int h = 0; h < 2; ++h) {
      ix.a[h] = LoadIntW(live.a + h * cLanes), ix.b[h] = LoadIntW(live.b + h * cLanes);
      ix.param[h] = ParamRowW(materials, GatherIntW(s.material, ix.a[h]), GatherIntW(s.material, ix.b[h]));
      dx[h] = LoadW(live.dx + h * cLanes), dy[h] = LoadW(live.dy + h * cLanes), dz[h] = LoadW(live.dz + h * cLanes);
      const DoubleW sumR = GatherW(s.radius, ix.a[h]) + GatherW(s.radius, ix.b[h]);
      gap2[h] = sumR * sumR - LoadW(live.dist2 + h * cLanes);
    }
    const auto both = [](const DoubleW (&x)[2]) { return simd::ToFloatW(x[0], x[1]); };
    const auto gather3 = [](const double* x, const double* y, const double* z, const IntW (&index)[2]) {
      return V3<FloatW>{GatherF(x, index), GatherF(y, index), GatherF(z, index)};
    };
    const auto load = [](const double* x) { return simd::ToFloatW(LoadW(x), LoadW(x + cLanes)); };
    const PairInputs<FloatW> in{
        {both(dx), both(dy), both(dz)}, both(gap2), GatherF(s.radius, ix.a), GatherF(s.radius, ix.b),
        gather3(s.velX, s.velY, s.velZ, ix.a), gather3(s.velX, s.velY, s.velZ, ix.b),
        gather3(s.angX, s.angY, s.angZ, ix.a), gather3(s.angX, s.angY, s.angZ, ix.b),
        GatherF(s.invMass, ix.a), GatherF(s.invMass, ix.b),
        {GatherParamF(materials, offsetof(PairParams, eStar), ix.param),
         GatherParamF(materials, offsetof(PairParams, gStar), ix.param),
         GatherParamF(materials, offsetof(PairParams, dampFactor), ix.param),
         GatherParamF(materials, offsetof(PairParams, shearRatio), ix.param),
         GatherParamF(materials, offsetof(PairParams, muS), ix.param)},
        kRolling ? GatherParamF(materials, offsetof(PairParams, muR), ix.param) : FloatW(0.0f),
        {load(live.histX), load(live.histY), load(live.histZ)}};
    const PairResults<FloatW> r = SpherePairContact<FloatW, kRolling>(in, dtF);
    const WideRow3 force(r.force), torqueI(r.torqueI), torqueJ(r.torqueJ), history(r.history);
    const WideRow3 tangential(r.tangential);
    const WideRow rollI(r.rollI), rollJ(r.rollJ), overlap(r.overlap), normalTotal(r.normalTotal);
    for (int k = 0; k < lanes; ++k) {
      const std::int64_t p = live.pair[k];
      pairs.histX[p] = history.x.v[k], pairs.histY[p] = history.y.v[k], pairs.histZ[p] = history.z.v[k];
      scatter.Add(live.a[k], live.b[k], force.At(k), torqueI.At(k), torqueJ.At(k), rollI.v[k], rollJ.v[k]);
      if constexpr (kRecord) {
        const V3<double> ft = tangential.At(k);
        pairs.overlap[p] = overlap.v[k];
        pairs.normalForce[p] = normalTotal.v[k];
        pairs.tangentialForce[p] = std::sqrt(Dot(ft, ft));
      }
    }
  });
}

/// The float passes' variants through WithModel; the float law has no body lever and no
/// relative spin (the scene check refuses both), so the own-spin levers compile the sphere's and
/// the relative spin compiles as none.
template <bool kWide>
void Dispatch(ParticleStore& s, PairList& pairs, const MaterialTable& materials, double dt, ContactFeatures f) {
  // The normal-force choices are refused with the float law (scene_check.cpp): it compiles the defaults.
  WithModel(f, [&](const auto& model, auto record, auto /*alike: the float law gathers per contact*/) {
    constexpr bool kRolling = std::decay_t<decltype(model)>::RollingModel::cSums;
    if constexpr (kWide) PairPassFloatWide<kRolling, decltype(record)::value>(s, pairs, materials, dt);
    else PairPassFloatScalar<kRolling, decltype(record)::value>(s, pairs, materials, dt);
  });
}

}  // namespace

void ComputePairForcesFloatWide(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                                double dt, ContactFeatures features) {
  Dispatch<true>(ioStore, ioPairs, materials, dt, features);
}

void ComputePairForcesFloatScalar(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                                  double dt, ContactFeatures features) {
  Dispatch<false>(ioStore, ioPairs, materials, dt, features);
}

}  // namespace dem
