#include "step/clump_motion.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "simd/lane_math.h"
#include "simd/simd.h"
#include "step/lane_loop.h"
#include "step/small_angle.h"
#include "store/kinematic_rows.h"

namespace dem {

namespace {

/// The rotation matrix of the unit quaternion (w, x, y, z), body to world, row-major.
template <class T>
DEM_ALWAYS_INLINE void RotationOf(const T& w, const T& x, const T& y, const T& z, T (&outM)[9]) {
  const T one(1.0), two(2.0);
  const T m[9] = {one - two * (y * y + z * z), two * (x * y - w * z), two * (x * z + w * y),
                  two * (x * y + w * z), one - two * (x * x + z * z), two * (y * z - w * x),
                  two * (x * z - w * y), two * (y * z + w * x), one - two * (x * x + y * y)};
  for (int k = 0; k < 9; ++k) outM[k] = m[k];
}

/// The rotation of the bodies at b from their stored orientation. The drift computed the pose
/// rows' matrix from the same stored numbers by the same expressions, so both have the same bits;
/// computing it costs less than the memory of nine arrays written and read every step.
template <class T>
DEM_ALWAYS_INLINE void BodyRotation(const ClumpStore& c, std::int64_t b, T (&outM)[9]) {
  RotationOf(LoadLanes<T>(c.qW + b), LoadLanes<T>(c.qX + b), LoadLanes<T>(c.qY + b), LoadLanes<T>(c.qZ + b), outM);
}

/// 1/M, 1/Ix, 1/Iy, 1/Iz of the bodies at b, from their templates' rows (ClumpTemplateTable).
template <class T>
DEM_ALWAYS_INLINE void LoadInverses(const ClumpStore& c, std::int64_t b, T (&outInverse)[cTemplateRow]) {
  if constexpr (std::is_same_v<T, double>) {
    const double* row = c.templates.inverseRows + cTemplateRow * static_cast<std::int64_t>(c.templateOf[b]);
    for (int k = 0; k < cTemplateRow; ++k) outInverse[k] = row[k];
  } else {
    LoadRowColumns4(c.templates.inverseRows, cTemplateRow, c.templateOf + b, outInverse);
  }
}

/// A body's sums of a step: the force with gravity, the torque about the centre of mass (world
/// frame) and the rolling size, as the gather makes them and the kicks take them.
template <class T>
struct BodySums {
  T force[3], torque[3], roll;
};

template <class T>
DEM_ALWAYS_INLINE BodySums<T> LoadBodySums(const ClumpStore& c, std::int64_t b) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + b); };
  return {{load(c.forceX), load(c.forceY), load(c.forceZ)},
          {load(c.torqueX), load(c.torqueY), load(c.torqueZ)},
          load(c.rollSum)};
}

template <class T>
DEM_ALWAYS_INLINE void StoreBodySums(ClumpStore& c, std::int64_t b, const BodySums<T>& sums) {
  const auto store = [&](double* p, const T& v) { StoreLanes<T>(p + b, v); };
  store(c.forceX, sums.force[0]), store(c.forceY, sums.force[1]), store(c.forceZ, sums.force[2]);
  store(c.torqueX, sums.torque[0]), store(c.torqueY, sums.torque[1]), store(c.torqueZ, sums.torque[2]);
  store(c.rollSum, sums.roll);
}

/// Free rotation about principal axis k for time t: the body turns by theta = t omega_k about its
/// own axis k (q <- q (cos theta/2, sin theta/2 e_k)), and the body-frame angular momentum, fixed
/// in space, turns by -theta about that axis.
template <int k, class T>
inline void RotateAbout(const T& t, const T& invI, T& w, T& x, T& y, T& z, T (&mom)[3]) {
  const T theta = t * mom[k] * invI;
  T s, c;
  SmallAngleSinCos(T(0.5) * theta, s, c);
  // q (c, s e_k): the columns of the quaternion's left-multiplication matrix (NO_SQUISH's P_k q).
  T pw, px, py, pz;
  if constexpr (k == 0) pw = -x, px = w, py = z, pz = -y;
  else if constexpr (k == 1) pw = -y, px = -z, py = w, pz = x;
  else pw = -z, px = y, py = -x, pz = w;
  w = c * w + s * pw, x = c * x + s * px, y = c * y + s * py, z = c * z + s * pz;
  constexpr int a = (k + 1) % 3, b = (k + 2) % 3;
  // The full angle from the half angle, so each sub-rotation costs one sine and one cosine.
  const T ct = T(1.0) - T(2.0) * s * s, st = T(2.0) * s * c;
  const T la = mom[a], lb = mom[b];
  mom[a] = ct * la + st * lb;
  mom[b] = -st * la + ct * lb;
}

/// omega = R (I^-1 L) into angX/Y/Z and outAng; inv: LoadInverses.
template <class T>
inline void RefreshAngularVelocity(ClumpStore& c, std::int64_t b, const T (&r)[9], const T (&mom)[3],
                                   const T (&inv)[cTemplateRow], T (&outAng)[3]) {
  const T bx = mom[0] * inv[1], by = mom[1] * inv[2], bz = mom[2] * inv[3];
  outAng[0] = r[0] * bx + r[1] * by + r[2] * bz;
  outAng[1] = r[3] * bx + r[4] * by + r[5] * bz;
  outAng[2] = r[6] * bx + r[7] * by + r[8] * bz;
  StoreLanes<T>(c.angX + b, outAng[0]), StoreLanes<T>(c.angY + b, outAng[1]), StoreLanes<T>(c.angZ + b, outAng[2]);
}

/// The kick of bodies (cLanes of them for DoubleW, one for double) by their sums, on their
/// velocity and principal-frame angular momentum; r: the rotation of their orientation, inv: their
/// inverses (LoadInverses).
template <class T>
DEM_ALWAYS_INLINE void KickClumpValues(const T& h, const BodySums<T>& sums, const T (&r)[9],
                                       const T (&inv)[cTemplateRow], T (&ioVel)[3], T (&ioMom)[3]) {
  const T hm = h * inv[0];  // v += h F / M
  ioVel[0] = ioVel[0] + hm * sums.force[0];
  ioVel[1] = ioVel[1] + hm * sums.force[1];
  ioVel[2] = ioVel[2] + hm * sums.force[2];
  const T fx = sums.torque[0], fy = sums.torque[1], fz = sums.torque[2];
  // The torque in the principal frame: R^T T.
  T (&mom)[3] = ioMom;
  mom[0] = mom[0] + h * (r[0] * fx + r[3] * fy + r[6] * fz);
  mom[1] = mom[1] + h * (r[1] * fx + r[4] * fy + r[7] * fz);
  mom[2] = mom[2] + h * (r[2] * fx + r[5] * fy + r[8] * fz);
  // Rolling friction M_r = -(sum mu_r |F_n| R_i) omega_hat. No-reversal rule: the angular
  // momentum removed along omega_hat, L -= drop omega_hat, lowers omega's component along
  // omega_hat by drop (omega_hat . I^-1 omega_hat); drop is capped so that this component
  // stops at zero instead of flipping (for a sphere: |omega| shrinks and stops at 0).
  const T zero(0.0), one(1.0);
  const T invIx = inv[1], invIy = inv[2], invIz = inv[3];
  const T wx = mom[0] * invIx, wy = mom[1] * invIy, wz = mom[2] * invIz;
  const T spin2 = wx * wx + wy * wy + wz * wz;
  const T roll = sums.roll;
  const auto active = (roll > zero) & (spin2 > zero);  // spin2 > 0 exactly where sqrt(spin2) > 0
  // Where no lane of the group is active (nothing touches: the grains falling into the tube) the
  // momentum stays as it is: the same bits without the square root and the divisions.
  if (!AllZeroW(active)) {
    const T safeSpin = Select(active, Sqrt(spin2), one);
    const T ux = wx / safeSpin, uy = wy / safeSpin, uz = wz / safeSpin;
    const T compliance = Select(active, ux * ux * invIx + uy * uy * invIy + uz * uz * invIz, one);
    const T drop = Min(h * roll, safeSpin / compliance);
    mom[0] = Select(active, mom[0] - drop * ux, mom[0]);
    mom[1] = Select(active, mom[1] - drop * uy, mom[1]);
    mom[2] = Select(active, mom[2] - drop * uz, mom[2]);
  }
}

/// KickClumpValues on the store's arrays, and the world angular velocity from the new momentum.
template <class T>
DEM_ALWAYS_INLINE void KickClumpAt(ClumpStore& c, std::int64_t b, const T& h, const BodySums<T>& sums) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + b); };
  const auto store = [&](double* p, const T& v) { StoreLanes<T>(p + b, v); };
  T r[9], inv[cTemplateRow];
  BodyRotation(c, b, r);
  LoadInverses(c, b, inv);
  T vel[3] = {load(c.velX), load(c.velY), load(c.velZ)}, mom[3] = {load(c.momX), load(c.momY), load(c.momZ)};
  KickClumpValues<T>(h, sums, r, inv, vel, mom);
  store(c.velX, vel[0]), store(c.velY, vel[1]), store(c.velZ, vel[2]);
  store(c.momX, mom[0]), store(c.momY, mom[1]), store(c.momZ, mom[2]);
  T ang[3];
  RefreshAngularVelocity(c, b, r, mom, inv, ang);
}

/// The pose rows of the bodies at b (cLanes of them for DoubleW, one for double): the rotation
/// and angular velocity as computed, the position and velocity from their arrays.
template <class T>
DEM_ALWAYS_INLINE void PackPoseRowsAt(ClumpStore& c, std::int64_t b, const T (&r)[9], const T (&ang)[3]) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + b); };
  const T zero(0.0);
  const T columns[cPoseRow] = {r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8],
                               load(c.posX), load(c.posY), load(c.posZ), load(c.velX), load(c.velY), load(c.velZ),
                               ang[0], ang[1], ang[2], zero, zero};
  double* const row = c.poseRows + cPoseRow * b;
  if constexpr (std::is_same_v<T, double>) {
    for (int k = 0; k < cPoseRow; ++k) row[k] = columns[k];
  } else {
    for (int g = 0; g < cPoseRow; g += 4) {
      const DoubleW four[4] = {columns[g], columns[g + 1], columns[g + 2], columns[g + 3]};
      StoreRows4<cPoseRow>(row + g, four);
    }
  }
}

/// Where a body's gather reads its spheres' step sums.
struct SphereSource {
  const ParticleStore& spheres;
  SphereSums& sums;
  Vec3 gravity;
};

/// What a drift starts with: nothing (DriftClumps), or the gather from the spheres' sums and the
/// two kicks of a step's end and the next step's start (GatherKickKickDriftClumps), with the
/// rolling sums where the scene has rolling friction.
struct DriftAlone {};
template <bool kRolling>
struct KicksFrom {
  static constexpr bool cRolling = kRolling;
  SphereSource source;
};

/// The gather of the bodies at b (cLanes of them for DoubleW, one for double), sphere k of every
/// body of the group at a time: in each lane the scalar expressions, in the scalar order. A lane
/// whose body has no sphere k keeps its sums (Select, not + 0, which would turn a -0 into +0)
/// and reads its first sphere's rows again, which are not written.
template <class T, bool kRolling>
DEM_ALWAYS_INLINE BodySums<T> GatherBodiesAt(const ClumpStore& c, const SphereSource& from, std::int64_t b) {
  const ParticleStore& s = from.spheres;
  SphereSums& ioSums = from.sums;
  const Vec3& gravity = from.gravity;
  constexpr int cGroup = std::is_same_v<T, double> ? 1 : cLanes;
  const auto load = [&](const double* p) { return LoadLanes<T>(p + b); };
  const T mass = GatherLanes<T>(c.templates.mass, LoadIndexLanes<T>(c.templateOf + b)), zero(0.0);
  T fx = mass * T(gravity.x), fy = mass * T(gravity.y), fz = mass * T(gravity.z);
  T tx = zero, ty = zero, tz = zero, roll = zero;
  const T px = load(c.posX), py = load(c.posY), pz = load(c.posZ);
  int most = 0;
  for (int l = 0; l < cGroup; ++l) most = std::max(most, static_cast<int>(c.sphereCount[b + l]));
  alignas(64) std::int32_t slot[cGroup];
  alignas(64) double has[cGroup];
  alignas(64) static constexpr double cZeroRow[cSumsRow] = {};
  for (int k = 0; k < most; ++k) {
    for (int l = 0; l < cGroup; ++l) {
      const bool on = k < c.sphereCount[b + l];
      has[l] = on ? 1.0 : 0.0;
      slot[l] = s.slotOf[c.firstSphere[b + l] + (on ? k : 0)];
    }
    // The spheres' sums (force, torque, rollSum: one row each) and place rows (x, y, z, R).
    T sum[cSumsRow], place[4];
    if constexpr (std::is_same_v<T, double>) {
      for (int e = 0; e < cSumsRow; ++e) sum[e] = ioSums.rows[cSumsRow * slot[0] + e];
      for (int e = 0; e < 4; ++e) place[e] = s.placeRows[cPlaceRow * slot[0] + e];
    } else {
      Row8 rows[cLanes];
      for (int l = 0; l < cLanes; ++l) rows[l] = LoadRow8(ioSums.rows + cSumsRow * slot[l]);
      RowsToColumns8(rows, sum);
      LoadRowColumns4(s.placeRows, cPlaceRow, slot, place);
    }
    const auto on = LoadLanes<T>(has) > zero;
    fx = Select(on, fx + sum[0], fx), fy = Select(on, fy + sum[1], fy), fz = Select(on, fz + sum[2], fz);
    // The lever arm from the centre of mass to the sphere centre turns the sphere's force.
    const T rx = place[0] - px, ry = place[1] - py, rz = place[2] - pz;
    tx = Select(on, tx + (sum[3] + (ry * sum[2] - rz * sum[1])), tx);
    ty = Select(on, ty + (sum[4] + (rz * sum[0] - rx * sum[2])), ty);
    tz = Select(on, tz + (sum[5] + (rx * sum[1] - ry * sum[0])), tz);
    if constexpr (kRolling) roll = Select(on, roll + sum[6], roll);
    for (int l = 0; l < cGroup; ++l)
      if (has[l] != 0.0) StoreRow8(ioSums.rows + cSumsRow * slot[l], LoadRow8(cZeroRow));
  }
  return {{fx, fy, fz}, {tx, ty, tz}, roll};
}

/// The drift of N lane groups of bodies from b on (groups of cLanes bodies for DoubleW, of one for
/// double): translation and the NO_SQUISH free-rotor sequence. Each sub-rotation is a chain of
/// dependent multiplications (the series of small_angle.h) much longer than a group's other
/// work, so each is taken for all N groups before the next: N independent chains side by side,
/// where one group after another left the CPU waiting on one chain. Every group gets the same
/// expressions as alone: the same bits. Started with KicksFrom (GatherKickKickDriftClumps): first
/// the groups' sums, gathered from their spheres and kept in registers, then the kicks of a step's
/// end and the next step's start by them, each for all N groups before the next; their angular
/// velocity is left to the drift, which sets it.
template <class T, int N, class Start>
DEM_ALWAYS_INLINE void DriftClumpsAt(ClumpStore& c, const Start& start, std::int64_t b, const T& dt) {
  constexpr bool kKicks = !std::is_same_v<Start, DriftAlone>;
  constexpr std::int64_t cGroup = std::is_same_v<T, double> ? 1 : cLanes;
  const T h = T(0.5) * dt;
  T w[N], x[N], y[N], z[N], vel[N][3], mom[N][3], inv[N][cTemplateRow];
  for (int u = 0; u < N; ++u) {
    const std::int64_t at = b + u * cGroup;
    const auto load = [&](const double* p) { return LoadLanes<T>(p + at); };
    w[u] = load(c.qW), x[u] = load(c.qX), y[u] = load(c.qY), z[u] = load(c.qZ);
    vel[u][0] = load(c.velX), vel[u][1] = load(c.velY), vel[u][2] = load(c.velZ);
    mom[u][0] = load(c.momX), mom[u][1] = load(c.momY), mom[u][2] = load(c.momZ);
    LoadInverses(c, at, inv[u]);
  }
  if constexpr (kKicks) {
    // The kicks on the values in registers, from the rotation of the stored orientation.
    BodySums<T> sums[N];
    for (int u = 0; u < N; ++u) sums[u] = GatherBodiesAt<T, Start::cRolling>(c, start.source, b + u * cGroup);
    T r[N][9];
    for (int u = 0; u < N; ++u) RotationOf(w[u], x[u], y[u], z[u], r[u]);
    for (int kick = 0; kick < 2; ++kick)
      for (int u = 0; u < N; ++u) KickClumpValues<T>(h, sums[u], r[u], inv[u], vel[u], mom[u]);
  }
  for (int u = 0; u < N; ++u) {
    const std::int64_t at = b + u * cGroup;
    const auto load = [&](const double* p) { return LoadLanes<T>(p + at); };
    const auto store = [&](double* p, const T& v) { StoreLanes<T>(p + at, v); };
    if constexpr (kKicks) store(c.velX, vel[u][0]), store(c.velY, vel[u][1]), store(c.velZ, vel[u][2]);
    store(c.posX, load(c.posX) + dt * vel[u][0]);
    store(c.posY, load(c.posY) + dt * vel[u][1]);
    store(c.posZ, load(c.posZ) + dt * vel[u][2]);
  }
  for (int u = 0; u < N; ++u) RotateAbout<2>(h, inv[u][3], w[u], x[u], y[u], z[u], mom[u]);
  for (int u = 0; u < N; ++u) RotateAbout<1>(h, inv[u][2], w[u], x[u], y[u], z[u], mom[u]);
  for (int u = 0; u < N; ++u) RotateAbout<0>(dt, inv[u][1], w[u], x[u], y[u], z[u], mom[u]);
  for (int u = 0; u < N; ++u) RotateAbout<1>(h, inv[u][2], w[u], x[u], y[u], z[u], mom[u]);
  for (int u = 0; u < N; ++u) RotateAbout<2>(h, inv[u][3], w[u], x[u], y[u], z[u], mom[u]);
  for (int u = 0; u < N; ++u) {
    const std::int64_t at = b + u * cGroup;
    const auto store = [&](double* p, const T& v) { StoreLanes<T>(p + at, v); };
    const T norm = T(1.0) / Sqrt(w[u] * w[u] + x[u] * x[u] + y[u] * y[u] + z[u] * z[u]);
    const T qw = w[u] * norm, qx = x[u] * norm, qy = y[u] * norm, qz = z[u] * norm;
    store(c.qW, qw), store(c.qX, qx), store(c.qY, qy), store(c.qZ, qz);
    store(c.momX, mom[u][0]), store(c.momY, mom[u][1]), store(c.momZ, mom[u][2]);
    T r[9], ang[3];
    RotationOf(qw, qx, qy, qz, r);
    RefreshAngularVelocity(c, at, r, mom[u], inv[u], ang);
    PackPoseRowsAt<T>(c, at, r, ang);  // the pose is final for the step: the sphere placement reads it
  }
}

}  // namespace

// The loops below work on a copy of the store (its array pointers): vector stores may alias
// anything (the intrinsics' types are may_alias), so through the caller's reference the compiler
// reloads every pointer after every store.

void KickClumps(ClumpStore& ioBodies, double h, std::int64_t begin, std::int64_t end) {
  ClumpStore c = ioBodies;
  ForLaneGroups(begin, end, [&](std::int64_t b, auto lane) {
    using T = decltype(lane);
    KickClumpAt<T>(c, b, T(h), LoadBodySums<T>(c, b));
  });
}

namespace {

template <class Start>
void DriftRange(ClumpStore& ioBodies, const Start& start, double dt, std::int64_t begin, std::int64_t end) {
  ClumpStore c = ioBodies;
  // Lane groups whose sub-rotations run side by side: four measured best with AVX-512's 32
  // registers (bench/results/epyc_zen5_avx512/7e5eefa/), two are kept where there are 16.
  constexpr int cSideBySide = cVectorRegisters >= 32 ? 4 : 2;
  std::int64_t b = begin;
  for (; b + cSideBySide * cLanes <= end; b += cSideBySide * cLanes)
    DriftClumpsAt<DoubleW, cSideBySide>(c, start, b, DoubleW(dt));
  for (; b + cLanes <= end; b += cLanes) DriftClumpsAt<DoubleW, 1>(c, start, b, DoubleW(dt));
  for (; b < end; ++b) DriftClumpsAt<double, 1>(c, start, b, dt);
}

template <bool kRolling>
void GatherBodies(ClumpStore& ioBodies, const SphereSource& from, std::int64_t begin, std::int64_t end) {
  ClumpStore c = ioBodies;  // a copy of the pointers, as above
  ForLaneGroups(begin, end, [&](std::int64_t b, auto lane) DEM_INLINE_LAMBDA {
    using T = decltype(lane);
    StoreBodySums<T>(c, b, GatherBodiesAt<T, kRolling>(c, from, b));
  });
}

}  // namespace

void DriftClumps(ClumpStore& ioBodies, double dt, std::int64_t begin, std::int64_t end) {
  DriftRange(ioBodies, DriftAlone{}, dt, begin, end);
}

void GatherKickKickDriftClumps(ClumpStore& ioBodies, const ParticleStore& spheres, SphereSums& ioSums,
                               const Vec3& gravity, double dt, std::int64_t begin, std::int64_t end) {
  const SphereSource from{spheres, ioSums, gravity};
  if (spheres.rollSum != nullptr) DriftRange(ioBodies, KicksFrom<true>{from}, dt, begin, end);
  else DriftRange(ioBodies, KicksFrom<false>{from}, dt, begin, end);
}

void GatherClumpForces(ClumpStore& ioBodies, const ParticleStore& spheres, SphereSums& ioSums, const Vec3& gravity,
                       std::int64_t begin, std::int64_t end) {
  const SphereSource from{spheres, ioSums, gravity};
  if (spheres.rollSum != nullptr) GatherBodies<true>(ioBodies, from, begin, end);
  else GatherBodies<false>(ioBodies, from, begin, end);
}

void RefreshClumpFrames(ClumpStore& ioBodies) {
  ClumpStore& c = ioBodies;
  for (std::int64_t b = 0; b < c.count; ++b) {
    double r[9];
    BodyRotation(c, b, r);
    const double ang[3] = {c.angX[b], c.angY[b], c.angZ[b]};
    PackPoseRowsAt<double>(c, b, r, ang);
  }
}

Vec3 ClumpAngularVelocity(const ClumpStore& bodies, std::int64_t b) {
  return {bodies.angX[b], bodies.angY[b], bodies.angZ[b]};
}

}  // namespace dem
