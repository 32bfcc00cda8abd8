#include "step/clump_motion.h"

#include <cmath>

namespace dem {

namespace {

/// The body's rotation matrix as stored in the ClumpStore.
struct Rotation {
  double m[9];
  Rotation(const ClumpStore& c, std::int64_t b) {
    for (int k = 0; k < 9; ++k) m[k] = c.rot[k][b];
  }
  void Apply(double x, double y, double z, double& ox, double& oy, double& oz) const {
    ox = m[0] * x + m[1] * y + m[2] * z;
    oy = m[3] * x + m[4] * y + m[5] * z;
    oz = m[6] * x + m[7] * y + m[8] * z;
  }
  void ApplyTransposed(double x, double y, double z, double& ox, double& oy, double& oz) const {
    ox = m[0] * x + m[3] * y + m[6] * z;
    oy = m[1] * x + m[4] * y + m[7] * z;
    oz = m[2] * x + m[5] * y + m[8] * z;
  }
};

/// Stores the rotation matrix of the unit quaternion (w, x, y, z), body to world.
void StoreRotation(ClumpStore& c, std::int64_t b) {
  const double w = c.qW[b], x = c.qX[b], y = c.qY[b], z = c.qZ[b];
  c.rot[0][b] = 1 - 2 * (y * y + z * z), c.rot[1][b] = 2 * (x * y - w * z), c.rot[2][b] = 2 * (x * z + w * y);
  c.rot[3][b] = 2 * (x * y + w * z), c.rot[4][b] = 1 - 2 * (x * x + z * z), c.rot[5][b] = 2 * (y * z - w * x);
  c.rot[6][b] = 2 * (x * z - w * y), c.rot[7][b] = 2 * (y * z + w * x), c.rot[8][b] = 1 - 2 * (x * x + y * y);
}

/// Free rotation about principal axis k for time t: the body turns by theta = t omega_k about its
/// own axis k (q <- q (cos theta/2, sin theta/2 e_k)), and the body-frame angular momentum, fixed
/// in space, turns by -theta about that axis.
void RotateAbout(int k, double t, double invI, double& w, double& x, double& y, double& z, double* mom) {
  const double theta = t * mom[k] * invI;
  const double c = std::cos(0.5 * theta), s = std::sin(0.5 * theta);
  // q (c, s e_k): the columns of the quaternion's left-multiplication matrix (NO_SQUISH's P_k q).
  double pw, px, py, pz;
  if (k == 0) pw = -x, px = w, py = z, pz = -y;
  else if (k == 1) pw = -y, px = -z, py = w, pz = x;
  else pw = -z, px = y, py = -x, pz = w;
  w = c * w + s * pw, x = c * x + s * px, y = c * y + s * py, z = c * z + s * pz;
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  // The full angle from the half angle, so each sub-rotation costs one sine and one cosine.
  const double ct = 1.0 - 2.0 * s * s, st = 2.0 * s * c;
  const double la = mom[a], lb = mom[b];
  mom[a] = ct * la + st * lb;
  mom[b] = -st * la + ct * lb;
}

void RefreshAngularVelocity(ClumpStore& c, std::int64_t b, const Rotation& r) {
  r.Apply(c.momX[b] * c.invIx[b], c.momY[b] * c.invIy[b], c.momZ[b] * c.invIz[b], c.angX[b], c.angY[b], c.angZ[b]);
}

}  // namespace

void KickClumps(ClumpStore& ioBodies, double h, std::int64_t begin, std::int64_t end) {
  ClumpStore& c = ioBodies;
  for (std::int64_t b = begin; b < end; ++b) {
    const double hm = h * c.invMass[b];
    c.velX[b] += hm * c.forceX[b];
    c.velY[b] += hm * c.forceY[b];
    c.velZ[b] += hm * c.forceZ[b];
    const Rotation r(c, b);
    double tx, ty, tz;
    r.ApplyTransposed(c.torqueX[b], c.torqueY[b], c.torqueZ[b], tx, ty, tz);
    c.momX[b] += h * tx;
    c.momY[b] += h * ty;
    c.momZ[b] += h * tz;
    // Rolling friction M_r = -(sum mu_r |F_n| R_i) omega_hat. No-reversal rule: the angular
    // momentum removed along omega_hat, L -= drop omega_hat, lowers omega's component along
    // omega_hat by drop (omega_hat . I^-1 omega_hat); drop is capped so that this component
    // stops at zero instead of flipping (for a sphere: |omega| shrinks and stops at 0).
    if (c.rollSum[b] > 0.0) {
      const double wx = c.momX[b] * c.invIx[b], wy = c.momY[b] * c.invIy[b], wz = c.momZ[b] * c.invIz[b];
      const double spin = std::sqrt(wx * wx + wy * wy + wz * wz);
      if (spin > 0.0) {
        const double ux = wx / spin, uy = wy / spin, uz = wz / spin;
        const double compliance = ux * ux * c.invIx[b] + uy * uy * c.invIy[b] + uz * uz * c.invIz[b];
        const double drop = std::fmin(h * c.rollSum[b], spin / compliance);
        c.momX[b] -= drop * ux;
        c.momY[b] -= drop * uy;
        c.momZ[b] -= drop * uz;
      }
    }
    RefreshAngularVelocity(c, b, r);
  }
}

void DriftClumps(ClumpStore& ioBodies, double dt, std::int64_t begin, std::int64_t end) {
  ClumpStore& c = ioBodies;
  const double h = 0.5 * dt;
  for (std::int64_t b = begin; b < end; ++b) {
    c.posX[b] += dt * c.velX[b];
    c.posY[b] += dt * c.velY[b];
    c.posZ[b] += dt * c.velZ[b];
    double w = c.qW[b], x = c.qX[b], y = c.qY[b], z = c.qZ[b];
    double mom[3] = {c.momX[b], c.momY[b], c.momZ[b]};
    const double invI[3] = {c.invIx[b], c.invIy[b], c.invIz[b]};
    RotateAbout(2, h, invI[2], w, x, y, z, mom);
    RotateAbout(1, h, invI[1], w, x, y, z, mom);
    RotateAbout(0, dt, invI[0], w, x, y, z, mom);
    RotateAbout(1, h, invI[1], w, x, y, z, mom);
    RotateAbout(2, h, invI[2], w, x, y, z, mom);
    const double norm = 1.0 / std::sqrt(w * w + x * x + y * y + z * z);
    c.qW[b] = w * norm, c.qX[b] = x * norm, c.qY[b] = y * norm, c.qZ[b] = z * norm;
    c.momX[b] = mom[0], c.momY[b] = mom[1], c.momZ[b] = mom[2];
    StoreRotation(c, b);
    RefreshAngularVelocity(c, b, Rotation(c, b));
  }
}

double PlaceClumpSpheres(ParticleStore& ioSpheres, const ClumpStore& bodies, std::int64_t begin, std::int64_t end) {
  ParticleStore& s = ioSpheres;
  double maxMove2 = 0.0;
  for (std::int64_t i = begin; i < end; ++i) {
    const std::int32_t b = s.owner[i];
    double rx, ry, rz;
    Rotation(bodies, b).Apply(s.offX[i], s.offY[i], s.offZ[i], rx, ry, rz);
    s.posX[i] = bodies.posX[b] + rx;
    s.posY[i] = bodies.posY[b] + ry;
    s.posZ[i] = bodies.posZ[b] + rz;
    const double wx = bodies.angX[b], wy = bodies.angY[b], wz = bodies.angZ[b];
    s.velX[i] = bodies.velX[b] + (wy * rz - wz * ry);
    s.velY[i] = bodies.velY[b] + (wz * rx - wx * rz);
    s.velZ[i] = bodies.velZ[b] + (wx * ry - wy * rx);
    s.angX[i] = wx, s.angY[i] = wy, s.angZ[i] = wz;
    const double dx = s.posX[i] - s.refX[i], dy = s.posY[i] - s.refY[i], dz = s.posZ[i] - s.refZ[i];
    const double move2 = dx * dx + dy * dy + dz * dz;
    maxMove2 = (move2 > maxMove2 || move2 != move2) ? move2 : maxMove2;
  }
  return maxMove2;
}

void GatherClumpForces(ClumpStore& ioBodies, const ParticleStore& spheres, const Vec3& gravity, std::int64_t begin,
                       std::int64_t end) {
  ClumpStore& c = ioBodies;
  const ParticleStore& s = spheres;
  for (std::int64_t b = begin; b < end; ++b) {
    double fx = c.mass[b] * gravity.x, fy = c.mass[b] * gravity.y, fz = c.mass[b] * gravity.z;
    double tx = 0.0, ty = 0.0, tz = 0.0, roll = 0.0;
    const std::int32_t first = c.firstSphere[b];
    for (std::int32_t k = 0; k < c.sphereCount[b]; ++k) {
      const std::int32_t i = s.slotOf[first + k];
      fx += s.forceX[i], fy += s.forceY[i], fz += s.forceZ[i];
      // The lever arm from the centre of mass to the sphere centre turns the sphere's force.
      const double rx = s.posX[i] - c.posX[b], ry = s.posY[i] - c.posY[b], rz = s.posZ[i] - c.posZ[b];
      tx += s.torqueX[i] + (ry * s.forceZ[i] - rz * s.forceY[i]);
      ty += s.torqueY[i] + (rz * s.forceX[i] - rx * s.forceZ[i]);
      tz += s.torqueZ[i] + (rx * s.forceY[i] - ry * s.forceX[i]);
      if (s.rollSum != nullptr) roll += s.rollSum[i];
    }
    c.forceX[b] = fx, c.forceY[b] = fy, c.forceZ[b] = fz;
    c.torqueX[b] = tx, c.torqueY[b] = ty, c.torqueZ[b] = tz;
    c.rollSum[b] = roll;
  }
}

void RefreshClumpFrames(ClumpStore& ioBodies) {
  for (std::int64_t b = 0; b < ioBodies.count; ++b) StoreRotation(ioBodies, b);
}

Vec3 ClumpAngularVelocity(const ClumpStore& bodies, std::int64_t b) {
  return {bodies.angX[b], bodies.angY[b], bodies.angZ[b]};
}

}  // namespace dem
