// The wide sphere-sphere pair pass.
//
// Data flow: the shared range test (live_pairs.h, the scalar pass's own test) zeroes the
// history of the pairs out of range and lists the others in order, each with its slots,
// distance vector and history; those go through in batches of cLanes: load what the test
// listed, load both spheres' velocities and spins from the store's motion rows
// (kinematic_rows.h; so the rows must be packed), gather the material-pair constants
// (pair_params_gather.h), build the contact frame with the expressions of the scalar PairPass in
// contact_pass.cpp (same operations, same order), hand it to the contact model the scalar pass
// uses (contact_model.h: SphereSphereContact for DoubleW), store the new history, then add
// force, torque and rollSum onto the spheres over the lanes in order: onto the store's arrays one
// lane at a time (OntoSpheres), or onto each sphere's 64-byte row (OntoSumRows, sphere_sums.h),
// or into per-pair rows for the threads (IntoRows).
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
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "contact/contact_model.h"
#include "contact/live_pairs.h"
#include "contact/pair_params_gather.h"
#include "contact/pair_results.h"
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

/// A batch's results after the law: its histories into the list, the touching lanes onto the
/// sink, and (kRecord) the contact's magnitudes, in pair order, skipping the lanes the scalar
/// pass skips (their history and overlap are zeroed).
template <bool kRolling, bool kRecord, class Sink>
DEM_ALWAYS_INLINE void Deliver(PairList& pairs, const LiveRun& live, int lanes, unsigned touching, const DoubleW& dn,
                               const PairOutcome<DoubleW>& o, Sink& sink) {
  constexpr bool kBatches = TakesBatches<Sink>();
  if constexpr (kBatches) sink.AddBatch(live, lanes, touching, o.c.force, o.torqueI, o.torqueJ, o.rollI, o.rollJ);
  alignas(64) double newHistory[3][cLanes];
  StoreW(newHistory[0], o.c.history.x), StoreW(newHistory[1], o.c.history.y), StoreW(newHistory[2], o.c.history.z);
  [[maybe_unused]] alignas(64) double force[3][cLanes], torqueI[3][cLanes], torqueJ[3][cLanes];
  [[maybe_unused]] alignas(64) double rollI[cLanes], rollJ[cLanes];
  if constexpr (!kBatches) {
    StoreW(force[0], o.c.force.x), StoreW(force[1], o.c.force.y), StoreW(force[2], o.c.force.z);
    StoreW(torqueI[0], o.torqueI.x), StoreW(torqueI[1], o.torqueI.y), StoreW(torqueI[2], o.torqueI.z);
    StoreW(torqueJ[0], o.torqueJ.x), StoreW(torqueJ[1], o.torqueJ.y), StoreW(torqueJ[2], o.torqueJ.z);
    if constexpr (kRolling) StoreW(rollI, o.rollI), StoreW(rollJ, o.rollJ);
  }
  [[maybe_unused]] alignas(64) double overlap[cLanes], normalTotal[cLanes], tangential[3][cLanes];
  if constexpr (kRecord) {
    StoreW(overlap, dn);
    StoreW(normalTotal, o.c.normalTotal);
    StoreW(tangential[0], o.c.tangential.x), StoreW(tangential[1], o.c.tangential.y);
    StoreW(tangential[2], o.c.tangential.z);
  }
  double *const histX = pairs.histX, *const histY = pairs.histY, *const histZ = pairs.histZ;
  for (int k = 0; k < lanes; ++k) {
    const std::int32_t p = live.pair[k];
    if (!(touching >> k & 1u)) {
      histX[p] = histY[p] = histZ[p] = 0.0;
      if constexpr (kRecord) pairs.overlap[p] = 0.0;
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

/// The pairs of live[0 .. lanes) (cLanes entries readable; the padding lanes repeat real pairs and
/// TailMaskW drops them), with their slots, distances and histories as the range test left them.
template <class Model, bool kRecord, bool kAlike, class Sink>
inline void Batch(ParticleStore& s, PairList& pairs, const MaterialTable& materials, const AlikePair& alike,
                  DoubleW dt, const Model& model, const LiveRun& live, int lanes, Sink& sink) {
  using Rolling = typename Model::RollingModel;
  const IntW ia = LoadIntW(live.a), ib = LoadIntW(live.b);
  const V3W d{LoadW(live.dx), LoadW(live.dy), LoadW(live.dz)};
  const DoubleW ri = kAlike ? alike.radius : GatherW(s.radius, ia);
  const DoubleW rj = kAlike ? alike.radius : GatherW(s.radius, ib);
  const DoubleW sumR = kAlike ? alike.sumR : ri + rj;
  const DoubleW dist2 = LoadW(live.dist2);
  const MaskW inRange = (dist2 < sumR * sumR) & TailMaskW(lanes);
  if (AllZeroW(inRange)) {
    for (int k = 0; k < lanes; ++k) {
      const std::int32_t p = live.pair[k];
      pairs.histX[p] = pairs.histY[p] = pairs.histZ[p] = 0.0;
      if constexpr (kRecord) pairs.overlap[p] = 0.0;
    }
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
  ContactFrame<DoubleW> frame{n, dn, vRel, {}, {}, {}, V3W{LoadW(live.histX), LoadW(live.histY), LoadW(live.histZ)}};
  DoubleW muR;
  if constexpr (kAlike) {
    frame.rStar = alike.rStar, frame.mStar = alike.mStar, muR = alike.muR, frame.law = alike.law;
  } else {
    frame.rStar = ri * rj / sumR;
    frame.mStar = one / (GatherW(s.invMass, ia) + GatherW(s.invMass, ib));
    const IntW param = ParamRowW(materials, GatherIntW(s.material, ia), GatherIntW(s.material, ib));
    frame.law = GatherLawW(materials, param);
    if constexpr (Rolling::cAny) muR = GatherParamW(materials, offsetof(PairParams, muR), param);
  }
  const auto offsets = [&] {
    return std::array<V3W, 2>{GatherV3W(s.comOffX, s.comOffY, s.comOffZ, ia),
                              GatherV3W(s.comOffX, s.comOffY, s.comOffZ, ib)};
  };
  const PairOutcome<DoubleW> o = SphereSphereContact(model, frame, dt, armI, armJ, wi, wj, muR, offsets);
  Deliver<Rolling::cSums, kRecord>(pairs, live, lanes, MaskBitsW(inRange), dn, o, sink);
}

template <class Model, bool kRecord, bool kAlike, class Sink>
void PairPassWide(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                  const Model& model, Sink& sink) {
  ParticleStore& s = ioStore;
  PairList& pairs = ioPairs;
  const DoubleW dtW(dt);
  AlikePair alike;
  if constexpr (kAlike) alike = AlikePair(s, materials);
  ForEachLiveBatch<cLanes, kRecord, kAlike>(s, pairs, [&](const LiveRun& live, int lanes) {
    Batch<Model, kRecord, kAlike>(s, pairs, materials, alike, dtW, model, live, lanes, sink);
  });
}

}  // namespace

void ComputePairForcesWide(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials,
                           double dt, ContactFeatures features) {
  WithModel(features, [&](const auto& model, auto record, auto alike) {
    using Model = std::decay_t<decltype(model)>;
    // Its RunScatter writes the last run's sums when the sink goes out of scope.
    OntoSpheres<Model::RollingModel::cSums> sink(ioStore);
    PairPassWide<Model, decltype(record)::value, decltype(alike)::value>(ioStore, ioPairs, materials, dt, model, sink);
  });
}

void ComputePairForcesWideInRows(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                                 ContactFeatures features, SphereSums& ioSums) {
  WithModel(features, [&](const auto& model, auto record, auto alike) {
    using Model = std::decay_t<decltype(model)>;
    // Its held row is written back when the sink goes out of scope.
    OntoSumRows sink(ioSums);
    PairPassWide<Model, decltype(record)::value, decltype(alike)::value>(ioStore, ioPairs, materials, dt, model, sink);
  });
}

void ComputePairResultsWide(ParticleStore& ioStore, PairList& ioPairs, const MaterialTable& materials, double dt,
                            ContactFeatures features, PairRows& outRows) {
  DEM_ASSERT(!features.floatPairs && outRows.capacity >= ioPairs.count);
  for (std::int64_t p = 0; p < ioPairs.count; ++p) outRows.touching[p] = 0;
  WithModel(features, [&](const auto& model, auto record, auto alike) {
    using Model = std::decay_t<decltype(model)>;
    IntoRows sink{outRows};
    PairPassWide<Model, decltype(record)::value, decltype(alike)::value>(ioStore, ioPairs, materials, dt, model, sink);
  });
}

}  // namespace dem
