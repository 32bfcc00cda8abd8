#pragma once
/// A vector turned by a unit quaternion, for the host's setup work (the fill, the overlap check);
/// the kernel has its own in its lanes.

#include "dem/vec3.h"

namespace repose {

/// q v q*, by v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z).
inline dem::Vec3 Rotate(const dem::Quat& q, const dem::Vec3& v) {
  const double tx = 2.0 * (q.y * v.z - q.z * v.y);
  const double ty = 2.0 * (q.z * v.x - q.x * v.z);
  const double tz = 2.0 * (q.x * v.y - q.y * v.x);
  return {v.x + q.w * tx + (q.y * tz - q.z * ty), v.y + q.w * ty + (q.z * tx - q.x * tz),
          v.z + q.w * tz + (q.x * ty - q.y * tx)};
}

}  // namespace repose
