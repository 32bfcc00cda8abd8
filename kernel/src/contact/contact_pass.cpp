// The scalar sphere-sphere reference pass and the entry that picks the wide pass.
//
// Data flow per contact: gather the two bodies' kinematics, build the contact frame (normal n
// from i to j, overlap, lever arms R - dn/2 to the contact point on the line of centres), hand it
// to the contact model (contact_model.h, the wide passes' own), store the new tangential history,
// scatter force, torque and rolling-friction magnitude onto the bodies. No physics constants live
// here.
//
// Determinism: contacts are visited in pair-list order (fixed by the cell sort) and walls in
// scene order, and each sphere's sums are taken in that order, so the same state gives the same
// bits. The own-spin rolling torque is not applied here: its size is summed in rollSum and the
// integrator applies it along the body's spin with the no-reversal limit (see integrate.cpp).
#include "contact/contact_pass.h"

#include <array>
#include <cmath>
#include <type_traits>

#include "contact/contact_model.h"
#include "contact/pair_params_gather.h"
#include "contact/sphere_scatter.h"
#include "contact/pair_pass_float.h"
#include "contact/pair_pass_wide.h"

namespace dem {

namespace {

template <class Model, bool kRecord>
void PairPass(ParticleStore& s, PairList& pairs, const MaterialTable& materials, double dt, const Model& model) {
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
    const ContactFrame<double> frame{n, dn, vRel, rStar, mStar, LawOf<double>(law),
                                     V3<double>{pairs.histX[p], pairs.histY[p], pairs.histZ[p]}};
    const auto offsets = [&] {
      return std::array<V3<double>, 2>{V3<double>{s.comOffX[i], s.comOffY[i], s.comOffZ[i]},
                                       V3<double>{s.comOffX[j], s.comOffY[j], s.comOffZ[j]}};
    };
    const PairOutcome<double> o = SphereSphereContact(model, frame, dt, armI, armJ, wi, wj, law.muR, offsets);
    pairs.histX[p] = o.c.history.x, pairs.histY[p] = o.c.history.y, pairs.histZ[p] = o.c.history.z;
    ApplyToSphere(s, i, 1.0, o.c.force, o.torqueI);
    ApplyToSphere(s, j, -1.0, o.c.force, o.torqueJ);
    if constexpr (Model::RollingModel::cSums) {
      s.rollSum[i] += o.rollI;
      s.rollSum[j] += o.rollJ;
    }
    if constexpr (kRecord) {
      pairs.overlap[p] = dn;
      pairs.normalForce[p] = o.c.normalTotal;
      pairs.tangentialForce[p] = std::sqrt(Dot(o.c.tangential, o.c.tangential));
    }
  }
}

}  // namespace

ContactFeatures ContactFeaturesOf(const SceneDesc& scene, bool hasClumps) {
  bool rolling = false;
  for (const InteractionDesc& it : scene.interactions) rolling |= it.rollingFriction > 0.0;
  using L = RollingLever;
  L lever = L::kNone;
  if (rolling && scene.rollingModel == ERollingModel::RelativeSpin) lever = L::kRelative;
  else if (rolling) lever = hasClumps && scene.rollingLever == ERollingLever::Body ? L::kBody : L::kSphere;
  ContactFeatures features;
  features.model = {lever, scene.rollingNormalForce, scene.coulombNormalForce, scene.dampingStep};
  features.recordContacts = scene.recordContacts;
  features.floatPairs = scene.precision == EPrecision::Float;
  return features;
}

void ComputePairForcesScalar(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                             double dt, ContactFeatures features) {
  if (features.floatPairs) return ComputePairForcesFloatScalar(ioStore, ioPairs, materials, dt, features);
  WithModel(features, [&](const auto& model, auto record, auto /*alike: the reference reads each contact's own values*/) {
    PairPass<std::decay_t<decltype(model)>, decltype(record)::value>(ioStore, ioPairs, materials, dt, model);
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
