#include "step/integrate.h"

#include <cmath>

namespace dem {

void ResetForces(ParticleStore& ioStore, const Vec3& gravity, std::int64_t begin, std::int64_t end) {
  ParticleStore& s = ioStore;
  for (std::int64_t i = begin; i < end; ++i) {
    s.forceX[i] = s.mass[i] * gravity.x;
    s.forceY[i] = s.mass[i] * gravity.y;
    s.forceZ[i] = s.mass[i] * gravity.z;
    s.torqueX[i] = s.torqueY[i] = s.torqueZ[i] = 0.0;
  }
  if (s.rollSum != nullptr)
    for (std::int64_t i = begin; i < end; ++i) s.rollSum[i] = 0.0;
}

void Kick(ParticleStore& ioStore, double h, std::int64_t begin, std::int64_t end) {
  ParticleStore& s = ioStore;
  for (std::int64_t i = begin; i < end; ++i) {
    const double hm = h * s.invMass[i];
    s.velX[i] += hm * s.forceX[i];
    s.velY[i] += hm * s.forceY[i];
    s.velZ[i] += hm * s.forceZ[i];
    const double hi = h * s.invInertia[i];
    s.angX[i] += hi * s.torqueX[i];
    s.angY[i] += hi * s.torqueY[i];
    s.angZ[i] += hi * s.torqueZ[i];
  }
  if (s.rollSum == nullptr) return;
  // Constant directional torque M_r = -(sum mu_r |F_n| R_i) omega_hat (EDEM's rolling model).
  // No-reversal rule: over a half step the torque removes at most the spin the body has, so
  // omega shrinks along its own direction and stops at exactly zero instead of flipping sign
  // every step (the chatter of the naive form). omega_hat is taken after the contact torques.
  for (std::int64_t i = begin; i < end; ++i) {
    const double drop = h * s.invInertia[i] * s.rollSum[i];
    if (drop == 0.0) continue;
    const double spin2 = s.angX[i] * s.angX[i] + s.angY[i] * s.angY[i] + s.angZ[i] * s.angZ[i];
    if (spin2 == 0.0) continue;
    const double spin = std::sqrt(spin2);
    const double scale = spin > drop ? (spin - drop) / spin : 0.0;
    s.angX[i] *= scale;
    s.angY[i] *= scale;
    s.angZ[i] *= scale;
  }
}

double Drift(ParticleStore& ioStore, double dt, std::int64_t begin, std::int64_t end) {
  ParticleStore& s = ioStore;
  double maxMove2 = 0.0;
  for (std::int64_t i = begin; i < end; ++i) {
    s.posX[i] += dt * s.velX[i];
    s.posY[i] += dt * s.velY[i];
    s.posZ[i] += dt * s.velZ[i];
    const double dx = s.posX[i] - s.refX[i], dy = s.posY[i] - s.refY[i], dz = s.posZ[i] - s.refZ[i];
    const double move2 = dx * dx + dy * dy + dz * dz;
    // A NaN sticks, so the caller's rebuild runs and reports the grain that blew up.
    maxMove2 = (move2 > maxMove2 || move2 != move2) ? move2 : maxMove2;
  }
  return maxMove2;
}

}  // namespace dem
