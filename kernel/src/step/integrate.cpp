#include "step/integrate.h"

#include <cmath>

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

/// The kick of the spheres at i (cLanes of them for DoubleW, one for double), with the scalar
/// expressions in every lane. Rolling friction: a constant directional torque
/// M_r = -(sum mu_r |F_n| R_i) omega_hat (EDEM's rolling model) with the no-reversal rule: over a
/// half step it removes at most the spin the body has, so omega shrinks along its own direction
/// and stops at exactly zero instead of flipping sign every step (the chatter of the naive
/// form); omega_hat is taken after the contact torques. Branch-free: a sphere without rolling
/// torque or without spin is scaled by exactly 1, which leaves its bits as they are.
template <class T, bool kRolling>
inline void KickAt(ParticleStore& s, std::int64_t i, const T& h) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + i); };
  const auto store = [&](double* p, const T& v) { StoreLanes<T>(p + i, v); };
  KickTranslation(s, i, h);
  const T hi = h * load(s.invInertia);
  T wx = load(s.angX) + hi * load(s.torqueX);
  T wy = load(s.angY) + hi * load(s.torqueY);
  T wz = load(s.angZ) + hi * load(s.torqueZ);
  if constexpr (kRolling) {
    const T zero(0.0), one(1.0);
    const T drop = hi * load(s.rollSum);
    const T spin2 = wx * wx + wy * wy + wz * wz;
    const T spin = Sqrt(spin2);
    const T slowed = Select(spin > drop, (spin - drop) / spin, zero);
    const T scale = Select((drop == zero) | (spin2 == zero), one, slowed);
    wx = wx * scale, wy = wy * scale, wz = wz * scale;
  }
  store(s.angX, wx);
  store(s.angY, wy);
  store(s.angZ, wz);
}

/// x += dt v for the spheres at i, their moves folded into ioLargest.
template <class T>
inline void DriftAt(ParticleStore& s, std::int64_t i, const T& dt, MoveSinceBuild& ioLargest) {
  const auto load = [&](const double* p) { return LoadLanes<T>(p + i); };
  const T x = load(s.posX) + dt * load(s.velX);
  const T y = load(s.posY) + dt * load(s.velY);
  const T z = load(s.posZ) + dt * load(s.velZ);
  StoreLanes<T>(s.posX + i, x), StoreLanes<T>(s.posY + i, y), StoreLanes<T>(s.posZ + i, z);
  ioLargest.Fold(s, i, x, y, z);
}

/// The first half kick, the drift and the kinematic rows in one sweep (kDrift), or the second
/// half kick alone.
template <bool kRolling, bool kDrift>
double KickRange(ParticleStore& s, double h, double dt, std::int64_t begin, std::int64_t end) {
  MoveSinceBuild largest;
  ForLaneGroups(begin, end, [&](std::int64_t i, auto lane) DEM_INLINE_LAMBDA {
    using T = decltype(lane);
    KickAt<T, kRolling>(s, i, T(h));
    if constexpr (kDrift) {
      DriftAt<T>(s, i, T(dt), largest);
      PackRowsAt<T>(s, i);  // the pair pass reads the new state from the rows
    }
  });
  return largest.Value();
}

}  // namespace

void Kick(ParticleStore& ioStore, double h, std::int64_t begin, std::int64_t end) {
  if (ioStore.rollSum != nullptr) KickRange<true, false>(ioStore, h, 0.0, begin, end);
  else KickRange<false, false>(ioStore, h, 0.0, begin, end);
}

double KickDrift(ParticleStore& ioStore, double h, double dt, std::int64_t begin, std::int64_t end) {
  if (ioStore.rollSum != nullptr) return KickRange<true, true>(ioStore, h, dt, begin, end);
  return KickRange<false, true>(ioStore, h, dt, begin, end);
}

}  // namespace dem
