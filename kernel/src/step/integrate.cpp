#include "step/integrate.h"

#include <cmath>
#include <type_traits>

#include "contact/sphere_sums.h"
#include "simd/lane_math.h"
#include "simd/simd.h"
#include "step/lane_loop.h"
#include "store/kinematic_rows.h"

namespace dem {

namespace {

/// Forces of the spheres at i to m g, torques (and rollSum) to zero: where each step's sums start.
template <class T>
inline void ResetAt(ParticleStore& s, std::int64_t i, const Vec3& gravity) {
  const T m = LoadLanes<T>(s.mass + i), zero(0.0);
  StoreLanes<T>(s.forceX + i, m * T(gravity.x));
  StoreLanes<T>(s.forceY + i, m * T(gravity.y));
  StoreLanes<T>(s.forceZ + i, m * T(gravity.z));
  StoreLanes<T>(s.torqueX + i, zero), StoreLanes<T>(s.torqueY + i, zero), StoreLanes<T>(s.torqueZ + i, zero);
  if (s.rollSum != nullptr) StoreLanes<T>(s.rollSum + i, zero);
}

}  // namespace

void ResetForces(ParticleStore& ioStore, const Vec3& gravity, std::int64_t begin, std::int64_t end) {
  ForLaneGroups(begin, end, [&](std::int64_t i, auto lane) { ResetAt<decltype(lane)>(ioStore, i, gravity); });
}

namespace {

/// The step's sums of the spheres at i: force, torque and (rolling) rollSum.
template <class T>
struct SumsAt {
  T fx, fy, fz, tx, ty, tz, roll;
};

/// From the store's arrays.
template <class T, bool kRolling>
DEM_ALWAYS_INLINE SumsAt<T> LoadSums(const ParticleStore& s, std::int64_t i) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + i); };
  SumsAt<T> f{load(s.forceX), load(s.forceY), load(s.forceZ), load(s.torqueX), load(s.torqueY), load(s.torqueZ), T(0.0)};
  if constexpr (kRolling) f.roll = load(s.rollSum);
  return f;
}

/// From their rows (sphere_sums.h), which are restarted as ResetSphereSums would (force m g, the
/// rest zero) and, with kToStore, copied into the store's arrays (the state: a checkpoint and the
/// next half kick read them there). The rows are read once, where they were copying and
/// restarting passes of their own.
template <class T, bool kRolling, bool kToStore>
DEM_ALWAYS_INLINE SumsAt<T> TakeSums(ParticleStore& s, SphereSums& sums, std::int64_t i, const Vec3& gravity) {
  double* const rows = sums.rows + cSumsRow * i;
  T c[8];
  if constexpr (std::is_same_v<T, double>) {
    for (int k = 0; k < 7; ++k) c[k] = rows[k];
    const double m = s.mass[i];
    rows[0] = m * gravity.x, rows[1] = m * gravity.y, rows[2] = m * gravity.z;
    for (int k = 3; k < cSumsRow; ++k) rows[k] = 0.0;
  } else {
    Row8 in[cLanes];
    for (int k = 0; k < cLanes; ++k) in[k] = LoadRow8(rows + cSumsRow * k);
    RowsToColumns8(in, c);
    const T m = LoadLanes<T>(s.mass + i), zero(0.0);
    const T start[8] = {m * T(gravity.x), m * T(gravity.y), m * T(gravity.z), zero, zero, zero, zero, zero};
    Row8 out[cLanes];
    ColumnsToRows8(start, out);
    for (int k = 0; k < cLanes; ++k) StoreRow8(rows + cSumsRow * k, out[k]);
  }
  if constexpr (kToStore) {
    double* const columns[7] = {s.forceX, s.forceY, s.forceZ, s.torqueX, s.torqueY, s.torqueZ, s.rollSum};
    for (int k = 0; k < (kRolling ? 7 : 6); ++k) StoreLanes<T>(columns[k] + i, c[k]);
  }
  return {c[0], c[1], c[2], c[3], c[4], c[5], kRolling ? c[6] : T(0.0)};
}

/// The kick of the spheres at i (cLanes of them for DoubleW, one for double) by their sums f,
/// with the scalar expressions in every lane. Rolling friction: a constant directional torque
/// M_r = -(sum mu_r |F_n| R_i) omega_hat (EDEM's rolling model) with the no-reversal rule: over a
/// half step it removes at most the spin the body has, so omega shrinks along its own direction
/// and stops at exactly zero instead of flipping sign every step (the chatter of the naive
/// form); omega_hat is taken after the contact torques. Branch-free: a sphere without rolling
/// torque or without spin is scaled by exactly 1, which leaves its bits as they are.
template <class T, bool kRolling>
DEM_ALWAYS_INLINE void KickValues(const ParticleStore& s, std::int64_t i, const T& h, const SumsAt<T>& f, T (&ioVel)[3],
                                  T (&ioSpin)[3]) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + i); };
  const T hm = h * load(s.invMass);
  ioVel[0] = ioVel[0] + hm * f.fx;
  ioVel[1] = ioVel[1] + hm * f.fy;
  ioVel[2] = ioVel[2] + hm * f.fz;
  const T hi = h * load(s.invInertia);
  T wx = ioSpin[0] + hi * f.tx;
  T wy = ioSpin[1] + hi * f.ty;
  T wz = ioSpin[2] + hi * f.tz;
  if constexpr (kRolling) {
    const T zero(0.0), one(1.0);
    const T drop = hi * f.roll;
    const T spin2 = wx * wx + wy * wy + wz * wz;
    const auto slows = (drop != zero) & (spin2 != zero);
    // Where no lane slows (no lane touches anything: the grains falling into the tube) the scale
    // is 1: the same bits without the square root and the division.
    if (!AllZeroW(slows)) {
      const T spin = Sqrt(spin2);
      const T slowed = Select(spin > drop, (spin - drop) / spin, zero);
      const T scale = Select(slows, slowed, one);
      wx = wx * scale, wy = wy * scale, wz = wz * scale;
    }
  }
  ioSpin[0] = wx, ioSpin[1] = wy, ioSpin[2] = wz;
}

/// KickValues on the store's arrays.
template <class T, bool kRolling>
DEM_ALWAYS_INLINE void KickAt(ParticleStore& s, std::int64_t i, const T& h, const SumsAt<T>& f) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + i); };
  const auto store = [&](double* p, const T& v) { StoreLanes<T>(p + i, v); };
  T vel[3] = {load(s.velX), load(s.velY), load(s.velZ)}, spin[3] = {load(s.angX), load(s.angY), load(s.angZ)};
  KickValues<T, kRolling>(s, i, h, f, vel, spin);
  store(s.velX, vel[0]), store(s.velY, vel[1]), store(s.velZ, vel[2]);
  store(s.angX, spin[0]), store(s.angY, spin[1]), store(s.angZ, spin[2]);
}

/// x += dt v for the spheres at i, their moves folded into ioLargest.
template <class T>
DEM_ALWAYS_INLINE void DriftAt(ParticleStore& s, std::int64_t i, const T& dt, MoveSinceBuild& ioLargest) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + i); };
  const T x = load(s.posX) + dt * load(s.velX);
  const T y = load(s.posY) + dt * load(s.velY);
  const T z = load(s.posZ) + dt * load(s.velZ);
  StoreLanes<T>(s.posX + i, x), StoreLanes<T>(s.posY + i, y), StoreLanes<T>(s.posZ + i, z);
  ioLargest.Fold(s, i, x, y, z);
}

/// Which kicks a sweep over the spheres takes, and where their sums come from.
enum class EKickSweep {
  kKickDrift,      ///< the first half kick by the store's sums, the drift and the kinematic rows
  kKick,           ///< the second half kick by the sums rows (TakeSums, which gives the store its sums)
  kKickKickDrift,  ///< both: the second half kick of a step and the first of the next by the same
                   ///< sums, taken from their rows, then the drift and the rows
};

/// The second half kick of N lane groups from i on (groups of cLanes spheres for DoubleW, of one
/// for double), the next step's first half kick by the same sums, the drift and the rows. Each
/// kick's rolling part is a chain of a square root and a division; with the second kick right
/// behind the first one group after another would leave the CPU waiting on one chain, so each
/// kick is taken for all N groups before the next. Every group gets the expressions of two
/// separate sweeps: the same bits. The kinematics are read from the rows and written to them;
/// without kRowsOnly also to the store's arrays (StepPlan::rowsAreState).
template <class T, bool kRolling, bool kRowsOnly, int N>
DEM_ALWAYS_INLINE void KickKickDriftAt(ParticleStore& s, SphereSums& sums, std::int64_t i, const Vec3& gravity,
                                       const T& h, const T& dt, MoveSinceBuild& ioLargest) {
  constexpr std::int64_t cGroup = std::is_same_v<T, double> ? 1 : cLanes;
  // The store's sums are not written: the next force pass replaces them unread.
  SumsAt<T> f[N];
  for (int u = 0; u < N; ++u) f[u] = TakeSums<T, kRolling, false>(s, sums, i + u * cGroup, gravity);
  // The rows hold the state in every scene (the arrays may lag: StepPlan::rowsAreState).
  T place[N][cPlaceRow], vel[N][3], spin[N][3];
  for (int u = 0; u < N; ++u) LoadRowState<T>(s, i + u * cGroup, place[u], vel[u], spin[u]);
  for (int kick = 0; kick < 2; ++kick)
    for (int u = 0; u < N; ++u) KickValues<T, kRolling>(s, i + u * cGroup, h, f[u], vel[u], spin[u]);
  for (int u = 0; u < N; ++u) {
    const std::int64_t at = i + u * cGroup;
    for (int k = 0; k < 3; ++k) place[u][k] = place[u][k] + dt * vel[u][k];  // x += dt v, as DriftAt
    ioLargest.Fold(s, at, place[u][0], place[u][1], place[u][2]);
    PackRowsFrom<T>(s, at, place[u], vel[u], spin[u]);
    if constexpr (!kRowsOnly) StoreKinematicsAt<T>(s, at, place[u], vel[u], spin[u]);
  }
}

template <bool kRolling, EKickSweep kSweep, bool kRowsOnly = false>
double KickRange(ParticleStore& ioStore, SphereSums* sums, const Vec3& gravity, double h, double dt,
                 std::int64_t begin, std::int64_t end) {
  // A copy of the array pointers that no store can reach: vector stores may alias anything
  // (the intrinsics' types are may_alias), so through ioStore every one of them made the compiler
  // reload the pointers it had already loaded.
  ParticleStore s = ioStore;
  MoveSinceBuild largest;
  std::int64_t from = begin;
  if constexpr (kSweep == EKickSweep::kKickKickDrift) {
    constexpr int cSideBySide = 2;  // lane groups whose kicks run side by side
    const DoubleW hW(h), dtW(dt);
    for (; from + cSideBySide * cLanes <= end; from += cSideBySide * cLanes)
      KickKickDriftAt<DoubleW, kRolling, kRowsOnly, cSideBySide>(s, *sums, from, gravity, hW, dtW, largest);
  }
  ForLaneGroups(from, end, [&](std::int64_t i, auto lane) DEM_INLINE_LAMBDA {
    using T = decltype(lane);
    if constexpr (kSweep == EKickSweep::kKickKickDrift) {
      KickKickDriftAt<T, kRolling, kRowsOnly, 1>(s, *sums, i, gravity, T(h), T(dt), largest);
    } else {
      if constexpr (kSweep == EKickSweep::kKickDrift) KickAt<T, kRolling>(s, i, T(h), LoadSums<T, kRolling>(s, i));
      else KickAt<T, kRolling>(s, i, T(h), TakeSums<T, kRolling, true>(s, *sums, i, gravity));
      if constexpr (kSweep == EKickSweep::kKickDrift) {
        DriftAt<T>(s, i, T(dt), largest);
        PackRowsAt<T>(s, i);  // the pair pass reads the new state from the rows
      }
    }
  });
  return largest.Value();
}

}  // namespace

void KickFromSums(ParticleStore& ioStore, SphereSums& ioSums, const Vec3& gravity, double h, std::int64_t begin,
                  std::int64_t end) {
  DEM_ASSERT(end <= ioSums.capacity);
  if (ioStore.rollSum != nullptr) KickRange<true, EKickSweep::kKick>(ioStore, &ioSums, gravity, h, 0.0, begin, end);
  else KickRange<false, EKickSweep::kKick>(ioStore, &ioSums, gravity, h, 0.0, begin, end);
}

double KickDrift(ParticleStore& ioStore, double h, double dt, std::int64_t begin, std::int64_t end) {
  if (ioStore.rollSum != nullptr) return KickRange<true, EKickSweep::kKickDrift>(ioStore, nullptr, {}, h, dt, begin, end);
  return KickRange<false, EKickSweep::kKickDrift>(ioStore, nullptr, {}, h, dt, begin, end);
}

double KickKickDrift(ParticleStore& ioStore, SphereSums& ioSums, const Vec3& gravity, double h, double dt,
                     bool rowsOnly, std::int64_t begin, std::int64_t end) {
  DEM_ASSERT(end <= ioSums.capacity);
  constexpr EKickSweep cSweep = EKickSweep::kKickKickDrift;
  if (rowsOnly) {
    if (ioStore.rollSum != nullptr) return KickRange<true, cSweep, true>(ioStore, &ioSums, gravity, h, dt, begin, end);
    return KickRange<false, cSweep, true>(ioStore, &ioSums, gravity, h, dt, begin, end);
  }
  if (ioStore.rollSum != nullptr) return KickRange<true, cSweep>(ioStore, &ioSums, gravity, h, dt, begin, end);
  return KickRange<false, cSweep>(ioStore, &ioSums, gravity, h, dt, begin, end);
}

}  // namespace dem
