#pragma once
/// Plain 3-vector and quaternion used at the kernel's interface (scene description, body state).
/// The kernel's hot loops work on structure-of-arrays, never on these.

namespace dem {

/// A 3-vector of doubles (unit: whatever the field says).
struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

/// A unit quaternion w + xi + yj + zk, body-to-world.
struct Quat {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

}  // namespace dem
