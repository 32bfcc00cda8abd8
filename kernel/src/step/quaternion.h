#pragma once
/// Quaternion arithmetic of the setup and the facade (the scene's body frames against the
/// principal frames the step moves); the step's own rotations are in clump_motion.cpp.

#include <cmath>

#include "dem/vec3.h"

namespace dem {

inline Quat Multiply(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

inline Quat Conjugate(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }

inline Vec3 Rotate(const Quat& q, const Vec3& v) {
  const Quat r = Multiply(Multiply(q, {0.0, v.x, v.y, v.z}), Conjugate(q));
  return {r.x, r.y, r.z};
}

inline Quat Normalised(const Quat& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

}  // namespace dem
