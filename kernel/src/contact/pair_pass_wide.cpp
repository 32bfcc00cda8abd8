// The wide sphere-sphere pair pass.
//
// Data flow: the shared range test (live_pairs.h, the scalar pass's own test) zeroes the
// history of the pairs out of range and lists the others in order, each with its slots,
// distance vector and history; those go through in batches of cLanes: load what the test
// listed, load both spheres' velocities and spins from the store's motion rows
// (kinematic_rows.h; so the rows must be packed), gather the material-pair constants
// (pair_params_gather.h), build the contact frame with the expressions of the scalar PairPass in
// contact_pass.cpp (same operations, same order), call HertzMindlin for DoubleW, store the new
// history, then add force, torque and rollSum onto the spheres over the lanes in order: onto the
// store's arrays one lane at a time (OntoSpheres), or onto each sphere's 64-byte row
// (OntoSumRows, sphere_sums.h), or into per-pair rows for the threads (IntoRows).
//
// Why the bits equal the scalar pass:
// - every lane evaluates the scalar expressions with exact IEEE operations only (simd/*.h has
//   no FMA, no estimates; -ffp-contract=off keeps the compiler from fusing);
// - "in range" is the scalar test itself, so exactly the pairs the scalar pass scatters
//   (including the rounding case dn == 0, which scatters zeros) are scattered here;
// - the scatter visits the in-range pairs in list order and adds the same per-pair values, so
//   each sphere's sums are taken in the same order as the scalar pass takes them;
// - a lane that is not in range (Batch also works on lists that were not filtered) keeps
//   finite garbage at most (its distance is replaced by 1 before the division) and everything it
//   produces is dropped: its history is zeroed, its forces skipped.
// Coincident centres (dist = 0 while in range) give NaN in both passes; only their NaN payloads
// may differ.
#include "contact/pair_pass_wide.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "contact/hertz_mindlin.h"
#include "contact/live_pairs.h"
#include "contact/pair_params_gather.h"
#include "contact/pair_results.h"
#include "contact/rolling_lever.h"
#include "contact/sphere_scatter.h"
#include "contact/sphere_sums.h"
#include "simd/simd.h"
#include "store/kinematic_rows.h"

namespace dem {

namespace {

using V3W = V3<DoubleW>;

inline V3W GatherV3W(const double* x, const double* y, const double* z, IntW index) {
  return {GatherW(x, index), GatherW(y, index), GatherW(z, index)};
}

/// What an alike-sphere scene (SpheresAlike) shares across its contacts: R_i, R_i + R_j, R*,
/// m*, the law and mu_r, from sphere 0 with the per-contact expressions (the same bits as the
/// gathered lanes). Unused otherwise.
struct AlikePair {
  DoubleW radius, sumR, rStar, mStar, muR;
  ContactLaw<DoubleW> law;

  AlikePair() = default;
  AlikePair(const ParticleStore& s, const MaterialTable& materials) {
    const double r = s.radius[0], sum = r + r;
    const PairParams& p = materials.Pair(s.material[0], s.material[0]);
    radius = DoubleW(r), sumR = DoubleW(sum), rStar = DoubleW(r * r / sum);
    mStar = DoubleW(1.0 / (s.invMass[0] + s.invMass[0])), muR = DoubleW(p.muR);
    law = LawOf<DoubleW>(p);
  }
};

/// Where a batch's touching lanes go: added onto the spheres in pair order (the pass), or kept
/// per pair in rows (ComputePairResultsWide; see pair_results.h).
template <bool kRolling>
struct OntoSpheres {
  explicit OntoSpheres(ParticleStore& ioStore) : scatter(ioStore) {}
  RunScatter<kRolling> scatter;
  void Add(std::int64_t, std::int32_t i, std::int32_t j, const V3<double>& f, const V3<double>& tI,
           const V3<double>& tJ, double rI, double rJ) {
    scatter.Add(i, j, f, tI, tJ, rI, rJ);
  }
};

/// Each lane's results as the rows its two spheres take (sphere_sums.h): force, torque on i,
/// rolling size (zero in a scene without), 0 for i; on j ApplyToSphere's -1.0 * force (the
/// negation), its torque and size.
DEM_ALWAYS_INLINE void LaneRows(const V3W& force, const V3W& torqueI, const V3W& torqueJ, DoubleW rollI, DoubleW rollJ,
                                Row8 (&outI)[cLanes], Row8 (&outJ)[cLanes]) {
  const DoubleW zero(0.0);
  const DoubleW onI[8] = {force.x, force.y, force.z, torqueI.x, torqueI.y, torqueI.z, rollI, zero};
  const DoubleW onJ[8] = {-force.x, -force.y, -force.z, torqueJ.x, torqueJ.y, torqueJ.z, rollJ, zero};
  ColumnsToRows8(onI, outI);
  ColumnsToRows8(onJ, outJ);
}

/// Adds a batch's touching lanes onto the spheres' rows (sphere_sums.h) in pair order, the
/// current first sphere's row held in a register as RunScatter holds its sums: the same additions
/// in the same order (within a run no pair adds onto i from its j side), one row per sphere.
class OntoSumRows {
 public:
  static constexpr bool cTakesBatches = true;
  explicit OntoSumRows(SphereSums& ioSums) : mRows(ioSums.rows) {}
  OntoSumRows(const OntoSumRows&) = delete;
  OntoSumRows& operator=(const OntoSumRows&) = delete;
  ~OntoSumRows() { Flush(); }

  /// The lanes of `touching` (bit k: lane k) of a batch of the pairs of live[0 .. lanes).
  DEM_ALWAYS_INLINE void AddBatch(const LiveRun& live, int lanes, unsigned touching,
                                  const V3W& force, const V3W& torqueI, const V3W& torqueJ, DoubleW rollI,
                                  DoubleW rollJ) {
    Row8 rowI[cLanes], rowJ[cLanes];
    LaneRows(force, torqueI, torqueJ, rollI, rollJ, rowI, rowJ);
    // Locals, so that the row stores (doubles, which may alias anything) do not make the
    // compiler reload them every lane.
    double* const rows = mRows;
    std::int32_t run = mRun;
    Row8 held = mHeld;
    for (int k = 0; k < lanes; ++k) {
      if (!(touching >> k & 1u)) continue;
      const std::int32_t i = live.a[k], j = live.b[k];
      if (i != run) {
        if (run >= 0) StoreRow8(rows + cSumsRow * run, held);
        run = i;
        held = LoadRow8(rows + cSumsRow * i);
      }
      held = held + rowI[k];
      double* onto = rows + cSumsRow * j;
      StoreRow8(onto, LoadRow8(onto) + rowJ[k]);
    }
    mRun = run, mHeld = held;
  }

 private:
  DEM_ALWAYS_INLINE void Flush() {
    if (mRun >= 0) StoreRow8(mRows + cSumsRow * mRun, mHeld);
    mRun = -1;
  }

  double* mRows;
  std::int32_t mRun = -1;  ///< the sphere whose row is held, or -1
  Row8 mHeld{};
};

/// Whether a sink takes whole batches (AddBatch) rather than one touching lane at a time (Add).
template <class Sink>
constexpr bool TakesBatches() {
  if constexpr (requires { Sink::cTakesBatches; }) return Sink::cTakesBatches;
  else return false;
}

/// Keeps each touching lane's two rows under its pair index (pair_results.h).
struct IntoRows {
  static constexpr bool cTakesBatches = true;
  PairRows& rows;
  DEM_ALWAYS_INLINE void AddBatch(const LiveRun& live, int lanes, unsigned touching, const V3W& force,
                                  const V3W& torqueI, const V3W& torqueJ, DoubleW rollI, DoubleW rollJ) {
    Row8 rowI[cLanes], rowJ[cLanes];
    LaneRows(force, torqueI, torqueJ, rollI, rollJ, rowI, rowJ);
    std::uint8_t* const touched = rows.touching;
    double *const onA = rows.onA, *const onB = rows.onB;
    for (int k = 0; k < lanes; ++k) {
      if (!(touching >> k & 1u)) continue;
      const std::int32_t p = live.pair[k];
      touched[p] = 1;
      StoreRow8(onA + cSumsRow * p, rowI[k]);
      StoreRow8(onB + cSumsRow * p, rowJ[k]);
    }
  }
};

/// The pairs of live[0 .. lanes) (cLanes entries readable; the padding lanes repeat real pairs and
/// TailMaskW drops them), with their slots, distances and histories as the range test left them.
template <RollingLever kLever, bool kRecord, bool kAlike, class Sink>
inline void Batch(ParticleStore& s, PairList& pairs, const MaterialTable& materials, const AlikePair& alike,
                  DoubleW dt, NormalForceChoice normal, const LiveRun& live, int lanes, Sink& sink) {
  constexpr bool kRolling = SumsRolling(kLever);
  constexpr bool kRelative = kLever == RollingLever::kRelative;
  const IntW ia = LoadIntW(live.a), ib = LoadIntW(live.b);
  const V3W d{LoadW(live.dx), LoadW(live.dy), LoadW(live.dz)};
  const DoubleW ri = kAlike ? alike.radius : GatherW(s.radius, ia);
  const DoubleW rj = kAlike ? alike.radius : GatherW(s.radius, ib);
  const DoubleW sumR = kAlike ? alike.sumR : ri + rj;
  const DoubleW dist2 = LoadW(live.dist2);
  const MaskW inRange = (dist2 < sumR * sumR) & TailMaskW(lanes);
  const DoubleW zero(0.0);
  const auto drop = [&](std::int32_t p) {
    pairs.histX[p] = pairs.histY[p] = pairs.histZ[p] = 0.0;
    if constexpr (kRecord) pairs.overlap[p] = 0.0;
  };
  if (AllZeroW(inRange)) {
    for (int k = 0; k < lanes; ++k) drop(live.pair[k]);
    return;
  }

  // Contact frame, as the scalar pass: n from i to j, overlap, lever arms R - dn/2.
  const DoubleW one(1.0);
  const DoubleW dist = Sqrt(Select(inRange, dist2, one));
  const V3W n = (one / dist) * d;
  const DoubleW dn = sumR - dist;
  const DoubleW half(0.5);
  const DoubleW armI = ri - half * dn, armJ = rj - half * dn;
  const V3W vi = LoadRowsV3(s.motionRows, cMotionRow, live.a), vj = LoadRowsV3(s.motionRows, cMotionRow, live.b);
  const V3W wi = LoadRowsV3(s.motionRows + 4, cMotionRow, live.a);
  const V3W wj = LoadRowsV3(s.motionRows + 4, cMotionRow, live.b);
  // Contact-point velocities: r_i = armI n from i, r_j = -armJ n from j.
  const V3W vRel = (vj - armJ * Cross(wj, n)) - (vi + armI * Cross(wi, n));
  DoubleW rStar, mStar, muR;
  ContactLaw<DoubleW> law;
  if constexpr (kAlike) {
    rStar = alike.rStar, mStar = alike.mStar, muR = alike.muR, law = alike.law;
  } else {
    rStar = ri * rj / sumR;
    mStar = one / (GatherW(s.invMass, ia) + GatherW(s.invMass, ib));
    const IntW param = ParamRowW(materials, GatherIntW(s.material, ia), GatherIntW(s.material, ib));
    law = GatherLawW(materials, param);
    if constexpr (kLever != RollingLever::kNone) muR = GatherParamW(materials, offsetof(PairParams, muR), param);
  }
  const V3W history{LoadW(live.histX), LoadW(live.histY), LoadW(live.histZ)};
  const ContactForce<DoubleW> c = HertzMindlin(n, dn, vRel, rStar, mStar, law, history, dt, normal);
  const DoubleW rollingNormal = normal.rollingTotal ? c.normalTotal : c.normalElastic;

  // Per-lane results for the scatter.
  alignas(64) double newHistory[3][cLanes];
  [[maybe_unused]] alignas(64) double force[3][cLanes], torqueI[3][cLanes], torqueJ[3][cLanes];
  StoreW(newHistory[0], c.history.x), StoreW(newHistory[1], c.history.y), StoreW(newHistory[2], c.history.z);
  const V3W nCrossFt = Cross(n, c.tangential);
  V3W tI = armI * nCrossFt, tJ = armJ * nCrossFt;
  if constexpr (kRelative) {
    const V3W rolling = RelativeSpinTorque(wi, wj, n, muR * rollingNormal * rStar);
    tI = tI - rolling, tJ = tJ + rolling;
  }
  DoubleW rollingI = zero, rollingJ = zero;
  if constexpr (kRolling) {
    const DoubleW rolling = muR * rollingNormal;
    DoubleW leverI = armI, leverJ = armJ;
    if constexpr (kLever == RollingLever::kBody) {
      const V3W zero3{zero, zero, zero};
      leverI = LeverFromCentreOfMass(GatherV3W(s.comOffX, s.comOffY, s.comOffZ, ia), armI * n);
      leverJ = LeverFromCentreOfMass(GatherV3W(s.comOffX, s.comOffY, s.comOffZ, ib), zero3 - armJ * n);
    }
    rollingI = rolling * leverI, rollingJ = rolling * leverJ;
  }
  constexpr bool kBatches = TakesBatches<Sink>();
  const unsigned touching = MaskBitsW(inRange);
  if constexpr (kBatches) sink.AddBatch(live, lanes, touching, c.force, tI, tJ, rollingI, rollingJ);
  [[maybe_unused]] alignas(64) double rollI[cLanes], rollJ[cLanes];
  if constexpr (!kBatches) {
    StoreW(force[0], c.force.x), StoreW(force[1], c.force.y), StoreW(force[2], c.force.z);
    StoreW(torqueI[0], tI.x), StoreW(torqueI[1], tI.y), StoreW(torqueI[2], tI.z);
    StoreW(torqueJ[0], tJ.x), StoreW(torqueJ[1], tJ.y), StoreW(torqueJ[2], tJ.z);
    if constexpr (kRolling) StoreW(rollI, rollingI), StoreW(rollJ, rollingJ);
  }
  [[maybe_unused]] alignas(64) double overlap[cLanes], normalTotal[cLanes], tangential[3][cLanes];
  if constexpr (kRecord) {
    StoreW(overlap, dn);
    StoreW(normalTotal, c.normalTotal);
    StoreW(tangential[0], c.tangential.x), StoreW(tangential[1], c.tangential.y);
    StoreW(tangential[2], c.tangential.z);
  }

  // Histories (and, for a lane-by-lane sink, the scatter) in pair order, skipping the lanes the
  // scalar pass skips.
  double *const histX = pairs.histX, *const histY = pairs.histY, *const histZ = pairs.histZ;
  for (int k = 0; k < lanes; ++k) {
    const std::int32_t p = live.pair[k];
    if (!(touching >> k & 1u)) {
      drop(p);
      continue;
    }
    histX[p] = newHistory[0][k], histY[p] = newHistory[1][k], histZ[p] = newHistory[2][k];
    if constexpr (!kBatches) {
      const V3<double> f{force[0][k], force[1][k], force[2][k]};
      double ri = 0.0, rj = 0.0;
      if constexpr (kRolling) ri = rollI[k], rj = rollJ[k];
      sink.Add(p, live.a[k], live.b[k], f, V3<double>{torqueI[0][k], torqueI[1][k], torqueI[2][k]},
               V3<double>{torqueJ[0][k], torqueJ[1][k], torqueJ[2][k]}, ri, rj);
    }
    if constexpr (kRecord) {
      const V3<double> ft{tangential[0][k], tangential[1][k], tangential[2][k]};
      pairs.overlap[p] = overlap[k];
      pairs.normalForce[p] = normalTotal[k];
      pairs.tangentialForce[p] = std::sqrt(Dot(ft, ft));
    }
  }
}

template <RollingLever kLever, bool kRecord, bool kAlike, class Sink>
void PairPassWide(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                  NormalForceChoice normal, Sink& sink) {
  ParticleStore& s = ioStore;
  PairList& pairs = ioPairs;
  const DoubleW dtW(dt);
  AlikePair alike;
  if constexpr (kAlike) alike = AlikePair(s, materials);
  ForEachLiveBatch<cLanes, kRecord, kAlike>(s, pairs, [&](const LiveRun& live, int lanes) {
    Batch<kLever, kRecord, kAlike>(s, pairs, materials, alike, dtW, normal, live, lanes, sink);
  });
}

}  // namespace

void ComputePairForcesWide(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                           double dt, ContactFeatures features) {
  WithFeatures(features, [&](auto lever, auto record, auto alike, auto normal) {
    // Its RunScatter writes the last run's sums when the sink goes out of scope.
    OntoSpheres<SumsRolling(decltype(lever)::value)> sink(ioStore);
    PairPassWide<decltype(lever)::value, decltype(record)::value, decltype(alike)::value>(ioStore, ioPairs, materials,
                                                                                          dt, normal, sink);
  });
}

void ComputePairForcesWideInRows(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                                 ContactFeatures features, SphereSums& ioSums) {
  WithFeatures(features, [&](auto lever, auto record, auto alike, auto normal) {
    // Its held row is written back when the sink goes out of scope.
    OntoSumRows sink(ioSums);
    PairPassWide<decltype(lever)::value, decltype(record)::value, decltype(alike)::value>(ioStore, ioPairs, materials,
                                                                                          dt, normal, sink);
  });
}

void ComputePairResultsWide(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                            ContactFeatures features, PairRows& outRows) {
  DEM_ASSERT(!features.floatPairs && outRows.capacity >= ioPairs.count);
  for (std::int64_t p = 0; p < ioPairs.count; ++p) outRows.touching[p] = 0;
  WithFeatures(features, [&](auto lever, auto record, auto alike, auto normal) {
    IntoRows sink{outRows};
    PairPassWide<decltype(lever)::value, decltype(record)::value, decltype(alike)::value>(ioStore, ioPairs, materials,
                                                                                          dt, normal, sink);
  });
}

}  // namespace dem
