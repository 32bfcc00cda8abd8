// The scalar sphere-sphere reference pass and the entry that picks the wide pass.
//
// Data flow per contact: gather the two bodies' kinematics, build the contact frame (normal n
// from i to j, overlap, lever arms R - dn/2 to the contact point on the line of centres), call
// the contact law of hertz_mindlin.h, store the new tangential history, scatter force, torque and
// rolling-friction magnitude onto the bodies. No physics constants live here.
//
// Determinism: contacts are visited in pair-list order (fixed by the cell sort) and walls in
// scene order, and each sphere's sums are taken in that order, so the same state gives the same
// bits. The rolling torque is not applied here: its size is summed in rollSum and the integrator
// applies it along the body's spin with the no-reversal limit (see integrate.cpp).
#include "contact/contact_pass.h"

#include <cmath>

#include "contact/hertz_mindlin.h"
#include "contact/pair_params_gather.h"
#include "contact/sphere_scatter.h"
#include "contact/pair_pass_float.h"
#include "contact/pair_pass_wide.h"
#include "contact/rolling_lever.h"

namespace dem {

namespace {

template <RollingLever kLever, bool kRecord>
void PairPass(ParticleStore& s, PairList& pairs, const MaterialTable& materials, double dt, NormalForceChoice normal) {
  for (std::int64_t p = 0; p < pairs.count; ++p) {
    const std::int32_t i = pairs.a[p], j = pairs.b[p];
    const V3<double> d{s.posX[j] - s.posX[i], s.posY[j] - s.posY[i], s.posZ[j] - s.posZ[i]};
    const double sumR = s.radius[i] + s.radius[j];
    const double dist2 = Dot(d, d);
    if (!(dist2 < sumR * sumR)) {
      pairs.histX[p] = pairs.histY[p] = pairs.histZ[p] = 0.0;
      if constexpr (kRecord) pairs.overlap[p] = 0.0;
      continue;
    }
    const double dist = std::sqrt(dist2);
    const V3<double> n = (1.0 / dist) * d;
    const double dn = sumR - dist;
    const double armI = s.radius[i] - 0.5 * dn, armJ = s.radius[j] - 0.5 * dn;
    const V3<double> vi{s.velX[i], s.velY[i], s.velZ[i]}, vj{s.velX[j], s.velY[j], s.velZ[j]};
    const V3<double> wi{s.angX[i], s.angY[i], s.angZ[i]}, wj{s.angX[j], s.angY[j], s.angZ[j]};
    // Contact-point velocities: r_i = armI n from i, r_j = -armJ n from j.
    const V3<double> vRel = (vj - armJ * Cross(wj, n)) - (vi + armI * Cross(wi, n));
    const double rStar = s.radius[i] * s.radius[j] / sumR;
    const double mStar = 1.0 / (s.invMass[i] + s.invMass[j]);
    const PairParams& law = materials.Pair(s.material[i], s.material[j]);
    const ContactForce<double> c = HertzMindlin(n, dn, vRel, rStar, mStar, LawOf<double>(law),
                                                V3<double>{pairs.histX[p], pairs.histY[p], pairs.histZ[p]}, dt, normal);
    pairs.histX[p] = c.history.x, pairs.histY[p] = c.history.y, pairs.histZ[p] = c.history.z;
    const V3<double> nCrossFt = Cross(n, c.tangential);
    V3<double> torqueI = armI * nCrossFt, torqueJ = armJ * nCrossFt;
    const double rollingNormal = normal.rollingTotal ? c.normalTotal : c.normalElastic;
    if constexpr (kLever == RollingLever::kRelative) {
      const V3<double> rolling = RelativeSpinTorque(wi, wj, n, law.muR * rollingNormal * rStar);
      torqueI = torqueI - rolling, torqueJ = torqueJ + rolling;
    }
    ApplyToSphere(s, i, 1.0, c.force, torqueI);
    ApplyToSphere(s, j, -1.0, c.force, torqueJ);
    if constexpr (SumsRolling(kLever)) {
      const double rolling = law.muR * rollingNormal;
      double leverI = armI, leverJ = armJ;
      if constexpr (kLever == RollingLever::kBody) {
        const V3<double> zero{0.0, 0.0, 0.0};
        leverI = LeverFromCentreOfMass(V3<double>{s.comOffX[i], s.comOffY[i], s.comOffZ[i]}, armI * n);
        leverJ = LeverFromCentreOfMass(V3<double>{s.comOffX[j], s.comOffY[j], s.comOffZ[j]}, zero - armJ * n);
      }
      s.rollSum[i] += rolling * leverI;
      s.rollSum[j] += rolling * leverJ;
    }
    if constexpr (kRecord) {
      pairs.overlap[p] = dn;
      pairs.normalForce[p] = c.normalTotal;
      pairs.tangentialForce[p] = std::sqrt(Dot(c.tangential, c.tangential));
    }
  }
}

}  // namespace

void ComputePairForcesScalar(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                             double dt, ContactFeatures features) {
  if (features.floatPairs) return ComputePairForcesFloatScalar(ioStore, ioPairs, materials, dt, features);
  WithFeatures(features, [&](auto lever, auto record, auto /*alike: the reference reads each contact's own values*/,
                             auto normal) {
    PairPass<decltype(lever)::value, decltype(record)::value>(ioStore, ioPairs, materials, dt, normal);
  });
}

// Every build runs the wide pass over its DoubleW (simd/simd.h: AVX-512 8 lanes, AVX2 4, SCALAR
// the 8-lane struct of simd_scalar.h), bitwise equal to the scalar reference above (see
// pair_pass_wide.cpp). For SCALAR the reference would be as fast (measured: the wide pass lists
// the in-range pairs first, so the struct computes no more lanes than the reference's early
// `continue`); the struct is used so that every build runs the same code (style.md).
void ComputePairForces(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                       double dt, ContactFeatures features) {
  if (features.floatPairs) return ComputePairForcesFloatWide(ioStore, ioPairs, materials, dt, features);
  ComputePairForcesWide(ioStore, ioPairs, materials, dt, features);
}

void ComputePairForcesInRows(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                             ContactFeatures features, SphereSums& scratch, std::int64_t slotBegin,
                             std::int64_t slotEnd) {
  if (features.floatPairs) return ComputePairForcesFloatWide(ioStore, ioPairs, materials, dt, features);
  LoadSphereSums(ioStore, features.SumsRolling(), slotBegin, slotEnd, scratch);
  ComputePairForcesWideInRows(ioStore, ioPairs, materials, dt, features, scratch);
  StoreSphereSums(scratch, features.SumsRolling(), slotBegin, slotEnd, ioStore);
}

}  // namespace dem
