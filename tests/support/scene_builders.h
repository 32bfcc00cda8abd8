#pragma once
/// Small scenes for the physics regression tests and the
/// step-by-step impact measurement the impact tests share. Only the public kernel API is used.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <new>
#include <vector>

#include "dem/world.h"
#include "support/hertz_theory.h"
#include "support/scenes.h"  // OwnedWorld

namespace dem::test {

// ---------------------------------------------------------------------------------------------
// Vector helpers (free functions, so they never collide with operators the kernel may add).

inline Vec3 Sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline double Dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double Length(const Vec3& a) { return std::sqrt(Dot(a, a)); }

// ---------------------------------------------------------------------------------------------
// Materials and contact laws.

/// The paper's grain (Table 1): soft, G = 3e7 Pa.
inline MaterialDesc SoftGrain() { return {"grain", 3.0e7, 0.31, 1180.0}; }
/// Steel, about 3000 times stiffer than the grain.
inline MaterialDesc Steel() { return {"steel", 8.0e10, 0.30, 7800.0}; }

inline MaterialProps Props(const MaterialDesc& m) {
  return {m.shearModulus, m.poisson, m.density};
}

/// Contact parameters of one pair (InteractionDesc without the material indices).
struct ContactLaw {
  double restitution = 1.0;
  double staticFriction = 0.0;
  double rollingFriction = 0.0;
};

inline InteractionDesc Interaction(int a, int b, const ContactLaw& law) {
  InteractionDesc i;
  i.materialA = a;
  i.materialB = b;
  i.restitution = law.restitution;
  i.staticFriction = law.staticFriction;
  i.rollingFriction = law.rollingFriction;
  return i;
}

inline BodyDesc Sphere(int material, double radius, Vec3 position, Vec3 velocity,
                       Vec3 angularVelocity = {}) {
  BodyDesc b;
  b.material = material;
  b.radius = radius;
  b.position = position;
  b.velocity = velocity;
  b.angularVelocity = angularVelocity;
  return b;
}

// ---------------------------------------------------------------------------------------------
// Scenes.

/// Two spheres of one material on the x axis, surfaces `gap` apart, approaching each other at
/// relative speed `approachSpeed` with zero total momentum (body 0 at negative x moves +x).
/// No gravity, no walls.
inline SceneDesc TwoSpheresHeadOn(const MaterialDesc& material, double r0, double r1,
                                  double approachSpeed, double gap, const ContactLaw& law,
                                  double dt) {
  SceneDesc s;
  s.materials = {material};
  s.interactions = {Interaction(0, 0, law)};
  s.gravity = {0.0, 0.0, 0.0};
  s.dt = dt;
  const double m0 = SphereMass(material.density, r0);
  const double m1 = SphereMass(material.density, r1);
  const double v0 = approachSpeed * m1 / (m0 + m1);
  const double v1 = -approachSpeed * m0 / (m0 + m1);
  const double half = 0.5 * (r0 + r1 + gap);
  s.bodies = {Sphere(0, r0, {-half, 0.0, 0.0}, {v0, 0.0, 0.0}),
              Sphere(0, r1, {half, 0.0, 0.0}, {v1, 0.0, 0.0})};
  return s;
}

/// One sphere (material 0) above the plane y = 0 (normal +y). The plane has material 1, or 0 when
/// `planeMaterial` has the same name as `sphereMaterial`. `law` is the sphere-plane interaction.
inline SceneDesc SphereAbovePlane(const MaterialDesc& sphereMaterial,
                                  const MaterialDesc& planeMaterial, double radius,
                                  double centreHeight, Vec3 velocity, Vec3 angularVelocity,
                                  const ContactLaw& law, Vec3 gravity, double dt) {
  SceneDesc s;
  s.materials = {sphereMaterial};
  int planeIndex = 0;
  if (planeMaterial.name != sphereMaterial.name) {
    s.materials.push_back(planeMaterial);
    planeIndex = 1;
  }
  s.interactions = {Interaction(0, planeIndex, law)};
  // The kernel wants an entry for every pair of particle materials as well (grain-grain could touch
  // in general); with one sphere it is never used.
  if (planeIndex != 0) s.interactions.push_back(Interaction(0, 0, law));
  s.gravity = gravity;
  s.dt = dt;
  s.bodies = {Sphere(0, radius, {0.0, centreHeight, 0.0}, velocity, angularVelocity)};
  WallDesc floor;
  floor.type = EWallType::Plane;
  floor.material = planeIndex;
  floor.point = {0.0, 0.0, 0.0};
  floor.normal = {0.0, 1.0, 0.0};
  s.walls = {floor};
  return s;
}

/// Deterministic generator for scene layouts (splitmix64), the same on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : mState(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (mState += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(Next() >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t mState;
};

/// A busy scene: `count` polydisperse grains (radius 0.8 .. 1.2 x 3.8 mm) on a jittered lattice,
/// thrown down with random horizontal velocities and spins into an open box of five planes
/// (floor y = 0, side walls at x, z = +-halfWidth). Material 0 is the grain, material 1 the box.
/// Gravity on, dt from the Rayleigh fraction (the kernel's default).
inline SceneDesc PouredBox(int count, std::uint64_t seed, const ContactLaw& grainGrain,
                           const ContactLaw& grainWall, double halfWidth = 0.025) {
  SceneDesc s;
  s.materials = {SoftGrain(), {"box", 7.0e9, 0.25, 2500.0}};
  s.interactions = {Interaction(0, 0, grainGrain), Interaction(0, 1, grainWall)};
  const double r = 0.0038;
  const double spacing = 2.6 * r;
  const int perRow = static_cast<int>((2.0 * halfWidth - 2.0 * 1.2 * r) / spacing) + 1;
  SplitMix64 rng(seed);
  for (int i = 0; i < count; ++i) {
    const int layer = i / (perRow * perRow);
    const int inLayer = i % (perRow * perRow);
    const double x0 = -0.5 * (perRow - 1) * spacing;
    const double jitter = 0.1 * r;
    const Vec3 p{x0 + (inLayer % perRow) * spacing + rng.Uniform(-jitter, jitter),
                 2.0 * r + layer * spacing + rng.Uniform(-jitter, jitter),
                 x0 + (inLayer / perRow) * spacing + rng.Uniform(-jitter, jitter)};
    const Vec3 v{rng.Uniform(-0.5, 0.5), rng.Uniform(-1.5, -0.5), rng.Uniform(-0.5, 0.5)};
    const Vec3 w{rng.Uniform(-60.0, 60.0), rng.Uniform(-60.0, 60.0), rng.Uniform(-60.0, 60.0)};
    s.bodies.push_back(Sphere(0, r * rng.Uniform(0.8, 1.2), p, v, w));
  }
  const Vec3 normals[5] = {{0, 1, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& n : normals) {
    WallDesc w;
    w.type = EWallType::Plane;
    w.material = 1;
    w.normal = n;
    w.point = {-halfWidth * n.x, 0.0, -halfWidth * n.z};
    s.walls.push_back(w);
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Impact measurement.

/// What one binary impact looked like, sampled once per step.
struct ImpactMeasurement {
  bool ok = true;              ///< every step returned cStepOk
  bool started = false;        ///< the overlap became positive
  bool ended = false;          ///< ... and negative again
  double maxOverlap = 0.0;     ///< from body positions (unit: m)
  double maxRecordedForce = 0.0;    ///< max |F_n + F_nd| over World::Contacts (unit: N)
  double maxRecordedOverlap = 0.0;  ///< max overlap over World::Contacts (unit: m)
  double start = 0.0;          ///< interpolated time the overlap crossed zero upwards (unit: s)
  double end = 0.0;            ///< interpolated time it crossed zero downwards (unit: s)
  BodyState body0;             ///< body 0 two steps after separation (velocities final)
  BodyState body1;             ///< body 1 then, if the scene has one
  std::int64_t steps = 0;
};

/// Steps `world` one step at a time until the contact has ended (plus two steps, so that the
/// velocities no longer hold a half kick from the contact), or `maxSteps`. `overlap` gives the
/// current overlap from the body states. Contact start and end are interpolated linearly between
/// the two steps around each zero crossing.
inline ImpactMeasurement MeasureImpact(World& world,
                                       const std::function<double(const World&)>& overlap,
                                       std::int64_t maxSteps) {
  ImpactMeasurement m;
  std::vector<ContactRecord> records(8);
  double prevOverlap = overlap(world);
  double prevTime = world.Time();
  std::int64_t endStep = -1;
  for (std::int64_t step = 0; step < maxSteps; ++step) {
    if (!world.Step(1).Ok()) {
      m.ok = false;
      break;
    }
    m.steps = step + 1;
    const double d = overlap(world);
    const double t = world.Time();
    if (!m.started && d > 0.0 && prevOverlap <= 0.0) {
      m.started = true;
      m.start = prevTime + (t - prevTime) * (-prevOverlap) / (d - prevOverlap);
    }
    if (m.started && !m.ended) {
      if (d > m.maxOverlap) m.maxOverlap = d;
      const std::int64_t n = world.Contacts(records.data(), std::int64_t(records.size()));
      for (std::int64_t i = 0; i < n && i < std::int64_t(records.size()); ++i) {
        if (records[i].normalForce > m.maxRecordedForce) m.maxRecordedForce = records[i].normalForce;
        if (records[i].overlap > m.maxRecordedOverlap) m.maxRecordedOverlap = records[i].overlap;
      }
      if (d <= 0.0 && prevOverlap > 0.0) {
        m.ended = true;
        m.end = prevTime + (t - prevTime) * prevOverlap / (prevOverlap - d);
        endStep = step;
      }
    }
    if (m.ended && step == endStep + 2) {
      m.body0 = world.Body(0);
      if (world.BodyCount() > 1) m.body1 = world.Body(1);
      break;
    }
    prevOverlap = d;
    prevTime = t;
  }
  return m;
}

/// Overlap of bodies 0 and 1 (single spheres of radii r0, r1) from their centres. (unit: m)
inline std::function<double(const World&)> SphereSphereOverlap(double r0, double r1) {
  return [r0, r1](const World& w) {
    return r0 + r1 - Length(Sub(w.Body(1).position, w.Body(0).position));
  };
}

/// Overlap of body 0 (a single sphere of radius r) with the plane y = 0. (unit: m)
inline std::function<double(const World&)> SpherePlaneOverlap(double r) {
  return [r](const World& w) { return r - w.Body(0).position.y; };
}

/// Relative error |measured / expected - 1|.
inline double RelError(double measured, double expected) {
  return std::fabs(measured / expected - 1.0);
}

}  // namespace dem::test
