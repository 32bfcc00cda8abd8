// The sphere-wall pass: one wall's candidate spheres (wall_candidates.h, or a part of them)
// cLanes at a time through the contact query of wall_geometry.h and the pair passes' contact
// model (contact_model.h: SphereWallContact for DoubleW), then each touching lane's force, torque
// and rolling size onto its sphere's sums row (sphere_sums.h). A sphere appears once per wall,
// walls go in scene order and candidates in slot order, so each sphere's sums are taken in one
// fixed order, with the same operations per touching lane (exact IEEE only) whatever the lane
// width: the same bits in every build. Padding lanes repeat the batch's first sphere and are
// dropped. A moving wall's pass also sums the power it puts in (ComputeWallForces), outside the
// state the step reads, so the bits are those of a pass without it.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "contact/contact_model.h"
#include "contact/contact_pass.h"
#include "contact/pair_params_gather.h"
#include "contact/sphere_sums.h"
#include "contact/wall_geometry.h"
#include "simd/simd.h"
#include "store/kinematic_rows.h"

namespace dem {

namespace {

using V3W = V3<DoubleW>;

/// One wall's contacts in an alike-sphere scene (SpheresAlike): every sphere's radius, mass,
/// law and mu_r against this wall, from sphere 0 (the same bits as the gathered lanes).
struct AlikeWall {
  DoubleW radius, mass, muR;
  ContactLaw<DoubleW> law;

  AlikeWall() = default;
  AlikeWall(const ParticleStore& s, const MaterialTable& materials, const Wall& wall) {
    const PairParams& p = materials.Pair(s.material[0], wall.material);
    radius = DoubleW(s.radius[0]), mass = DoubleW(s.mass[0]), muR = DoubleW(p.muR);
    law = LawOf<DoubleW>(p);
  }
};

/// A batch's wall histories (zero where a lane does not touch) and, kRecord, its magnitudes.
template <bool kRecord, bool kDense>
DEM_ALWAYS_INLINE void StoreWallHistory(ParticleStore& s, int w, const std::int32_t (&slot)[cLanes], int lanes,
                                        unsigned touching, const MaskW& touches, const DoubleW& dn,
                                        const ContactForce<DoubleW>& c) {
  double* hx = s.wallHistX[w];
  double* hy = s.wallHistY[w];
  double* hz = s.wallHistZ[w];
  if constexpr (kDense) {
    // Lane k is slot[0] + k: a lane that does not touch gets zero history.
    const DoubleW zero(0.0);
    StoreW(hx + slot[0], Select(touches, c.history.x, zero)), StoreW(hy + slot[0], Select(touches, c.history.y, zero));
    StoreW(hz + slot[0], Select(touches, c.history.z, zero));
  } else {
    alignas(64) double history[3][cLanes], overlap[cLanes], normalTotal[cLanes], ft[3][cLanes];
    StoreW(history[0], c.history.x), StoreW(history[1], c.history.y), StoreW(history[2], c.history.z);
    if constexpr (kRecord) {
      StoreW(overlap, dn), StoreW(normalTotal, c.normalTotal);
      StoreW(ft[0], c.tangential.x), StoreW(ft[1], c.tangential.y), StoreW(ft[2], c.tangential.z);
    }
    for (int k = 0; k < lanes; ++k) {
      const std::int32_t i = slot[k];
      const bool on = touching >> k & 1u;
      hx[i] = on ? history[0][k] : 0.0, hy[i] = on ? history[1][k] : 0.0;
      hz[i] = on ? history[2][k] : 0.0;
      if constexpr (kRecord) {
        s.wallOverlap[w][i] = on ? overlap[k] : 0.0;
        if (!on) continue;
        const V3<double> t{ft[0][k], ft[1][k], ft[2][k]};
        s.wallNormalForce[w][i] = normalTotal[k];
        s.wallTangentialForce[w][i] = std::sqrt(Dot(t, t));
      }
    }
  }
}

/// kDense: the batch's cLanes slots are consecutive (a bed's floor layer, which the cell order
/// stores first), so every per-sphere array is one plain load and the histories go back with
/// plain stores. The kinematics come from the rows (the spheres' state within a call: the arrays
/// lag behind them, StepPlan::rowsAreState).
/// The power F . v_wall of a batch's touching lanes, added onto ioPower lane by lane: in slot
/// order, as the candidates come, so the sum does not depend on the lane width.
DEM_ALWAYS_INLINE void AddWallPower(const V3W& force, const V3W& wallVel, int lanes, unsigned touching,
                                    double& ioPower) {
  alignas(64) double power[cLanes];
  StoreW(power, Dot(force, wallVel));
  double sum = ioPower;
  for (int k = 0; k < lanes; ++k)
    if (touching >> k & 1u) sum += power[k];
  ioPower = sum;
}

/// kMoving: the wall moves, and the batch adds its power onto ioPower (AddWallPower).
template <class Model, bool kRecord, bool kAlike, bool kDense, bool kMoving>
void WallBatch(ParticleStore& s, SphereSums& sums, const Wall& wall, int w, const MaterialTable& materials,
               const AlikeWall& alike, DoubleW dt, const Model& model, const std::int32_t* listed, int lanes,
               double& ioPower) {
  static_assert(!(kDense && kRecord), "recording scenes take the lane loop");
  using Rolling = typename Model::RollingModel;
  alignas(64) std::int32_t slot[cLanes];
  for (int k = 0; k < cLanes; ++k) slot[k] = listed[k < lanes ? k : 0];
  const IntW index = LoadIntW(slot);
  const auto gather = [&](const double* p) {
    if constexpr (kDense) return LoadW(p + slot[0]);
    else return GatherW(p, index);
  };
  const auto gather3 = [&](const double* x, const double* y, const double* z) {
    return V3W{gather(x), gather(y), gather(z)};
  };
  const DoubleW radius = kAlike ? alike.radius : gather(s.radius);
  // The kinematic rows (kinematic_rows.h; packed before the forces): a load per row and a
  // transpose where scattered slots would take three gathers per vector.
  const V3W position = LoadRowsV3(s.placeRows, cPlaceRow, slot);
  const WallTouch<DoubleW> touch = WallContact(wall, position, radius);
  const unsigned touching = MaskBitsW(touch.touching & TailMaskW(lanes));
  if (touching == 0) {
    for (int k = 0; k < lanes; ++k) {
      s.wallHistX[w][slot[k]] = s.wallHistY[w][slot[k]] = s.wallHistZ[w][slot[k]] = 0.0;
      if constexpr (kRecord) s.wallOverlap[w][slot[k]] = 0.0;
    }
    return;
  }
  const V3W& n = touch.n;
  const DoubleW dn = radius - touch.dist;
  const DoubleW arm = radius - DoubleW(0.5) * dn;
  const V3W wallVel{DoubleW(wall.vx), DoubleW(wall.vy), DoubleW(wall.vz)};
  const V3W spin = LoadRowsV3(s.motionRows + 4, cMotionRow, slot);
  const V3W velocity = LoadRowsV3(s.motionRows, cMotionRow, slot);
  const V3W vRel = wallVel - (velocity + arm * Cross(spin, n));
  // A wall has infinite radius and mass: R* = R_i, m* = m_i.
  ContactFrame<DoubleW> frame{n, dn, vRel, radius, {}, {}, gather3(s.wallHistX[w], s.wallHistY[w], s.wallHistZ[w])};
  DoubleW muR;
  if constexpr (kAlike) {
    frame.mStar = alike.mass, muR = alike.muR, frame.law = alike.law;
  } else {
    frame.mStar = gather(s.mass);
    const IntW param = ParamRowW(materials, GatherIntW(s.material, index), IntW(wall.material));
    frame.law = GatherLawW(materials, param);
    if constexpr (Rolling::cAny) muR = GatherParamW(materials, offsetof(PairParams, muR), param);
  }
  const auto offset = [&] { return gather3(s.comOffX, s.comOffY, s.comOffZ); };
  const WallOutcome<DoubleW> o = SphereWallContact(model, frame, dt, arm, spin, muR, offset);
  StoreWallHistory<kRecord, kDense>(s, w, slot, lanes, touching, touch.touching, dn, o.c);
  if constexpr (kMoving) AddWallPower(o.c.force, wallVel, lanes, touching, ioPower);
  // The touching lanes' force, torque and rolling size onto their spheres' sums rows, as the
  // pair pass left them (sphere_sums.h): element by element the additions ApplyToSphere made.
  const DoubleW zero(0.0);
  const DoubleW onSphere[8] = {o.c.force.x, o.c.force.y, o.c.force.z, o.torque.x, o.torque.y, o.torque.z, o.roll, zero};
  Row8 rows[cLanes];
  ColumnsToRows8(onSphere, rows);
  double* const sumRows = sums.rows;
  for (int k = 0; k < lanes; ++k) {
    if (!(touching >> k & 1u)) continue;
    double* onto = sumRows + cSumsRow * slot[k];
    StoreRow8(onto, LoadRow8(onto) + rows[k]);
  }
}

template <class Model, bool kRecord, bool kAlike, bool kMoving>
void WallPass(ParticleStore& s, SphereSums& sums, const WallStore& walls, const WallCandidates& candidates,
              const MaterialTable& materials, double dt, const Model& model, int w, std::int64_t slotBegin,
              std::int64_t slotEnd, double& ioPower) {
  const DoubleW dtW(dt);
  const std::int32_t* listed = candidates.slots + static_cast<std::int64_t>(w) * candidates.stride;
  const std::int32_t* listEnd = listed + candidates.count[w];
  // The candidates are in ascending slot order: those of the range are one stretch of them.
  const std::int64_t first = std::lower_bound(listed, listEnd, slotBegin) - listed;
  const std::int64_t last = std::lower_bound(listed, listEnd, slotEnd) - listed;
  AlikeWall alike;
  if constexpr (kAlike) alike = AlikeWall(s, materials, walls.walls[w]);
  for (std::int64_t k = first; k < last; k += cLanes) {
    const int lanes = static_cast<int>(last - k < cLanes ? last - k : cLanes);
    // Ascending distinct slots: cLanes of them span cLanes - 1 only when consecutive.
    const bool dense = !kRecord && lanes == cLanes && listed[k + cLanes - 1] - listed[k] == cLanes - 1;
    if (dense) {
      WallBatch<Model, false, kAlike, true, kMoving>(s, sums, walls.walls[w], w, materials, alike, dtW, model,
                                                     listed + k, lanes, ioPower);
    } else {
      WallBatch<Model, kRecord, kAlike, false, kMoving>(s, sums, walls.walls[w], w, materials, alike, dtW, model,
                                                        listed + k, lanes, ioPower);
    }
  }
}

}  // namespace

void ComputeWallForces(ParticleStore& ioStore, const WallStore& walls, const WallCandidates& candidates,
                       const MaterialTable& materials, double dt, ContactFeatures features, int wall,
                       std::int64_t slotBegin, std::int64_t slotEnd, SphereSums& ioSums, double& ioWallPower) {
  WithModel(features, [&](const auto& model, auto record, auto alike) {
    using Model = std::decay_t<decltype(model)>;
    constexpr bool kRecord = decltype(record)::value, kAlike = decltype(alike)::value;
    // A flag of the pass, not a branch per contact: a standing wall runs code without the power.
    if (walls.walls[wall].moving) {
      WallPass<Model, kRecord, kAlike, true>(ioStore, ioSums, walls, candidates, materials, dt, model, wall, slotBegin,
                                             slotEnd, ioWallPower);
    } else {
      WallPass<Model, kRecord, kAlike, false>(ioStore, ioSums, walls, candidates, materials, dt, model, wall,
                                              slotBegin, slotEnd, ioWallPower);
    }
  });
}

}  // namespace dem
