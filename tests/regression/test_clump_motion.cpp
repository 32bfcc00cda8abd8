// Rigid clumps in motion: torque-free precession (NO_SQUISH), a grain dropped on a plane, and
// grains settling in a tube.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "clump/mass_properties.h"
#include "support/scenes.h"

using namespace dem;

namespace {

Vec3 Rotate(const Quat& q, const Vec3& v) {
  const double tx = 2 * (q.y * v.z - q.z * v.y), ty = 2 * (q.z * v.x - q.x * v.z), tz = 2 * (q.x * v.y - q.y * v.x);
  return {v.x + q.w * tx + (q.y * tz - q.z * ty), v.y + q.w * ty + (q.z * tx - q.x * tz),
          v.z + q.w * tz + (q.x * ty - q.y * tx)};
}
double Dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

BodyDesc Grain(double d, const Vec3& at) {
  BodyDesc b;
  b.material = 0;
  b.spheres = {{{-0.5 * d, 0, 0}, 0.0038}, {{0.5 * d, 0, 0}, 0.0038}};
  b.position = at;
  return b;
}

}  // namespace

TEST_CASE("torque-free axisymmetric clump: energy, momentum and precession", "[clump][regression]") {
  SceneDesc scene;
  test::AddPaperMaterials(scene);
  scene.gravity = {0, 0, 0};
  scene.dt = 1e-5;
  BodyDesc grain = Grain(0.0057, {0, 0, 0});
  grain.angularVelocity = {20.0, 7.0, -4.0};  // mostly about the axis x, tilted off it
  scene.bodies = {grain};
  test::OwnedWorld world(scene);
  const MassProperties p = TwoSphereUnion(0.0038, 0.0057, 1180.0);
  const double axial = p.inertia[0], perp = p.inertia[1];
  auto momentum = [&](const BodyState& b) {
    const Vec3 a = Rotate(b.orientation, {1, 0, 0});
    const double along = Dot(a, b.angularVelocity);
    return Vec3{perp * b.angularVelocity.x + (axial - perp) * along * a.x,
                perp * b.angularVelocity.y + (axial - perp) * along * a.y,
                perp * b.angularVelocity.z + (axial - perp) * along * a.z};
  };
  const BodyState start = world->Body(0);
  const Vec3 l0 = momentum(start);
  const double e0 = world->KineticEnergy(), lNorm = std::sqrt(Dot(l0, l0));
  const Vec3 lHat{l0.x / lNorm, l0.y / lNorm, l0.z / lNorm};
  // Track the axis's angle around L.
  auto azimuth = [&](const Vec3& a) {
    const Vec3 u = std::fabs(lHat.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const double ul = Dot(u, lHat);
    Vec3 e1{u.x - ul * lHat.x, u.y - ul * lHat.y, u.z - ul * lHat.z};
    const double n1 = std::sqrt(Dot(e1, e1));
    e1 = {e1.x / n1, e1.y / n1, e1.z / n1};
    const Vec3 e2{lHat.y * e1.z - lHat.z * e1.y, lHat.z * e1.x - lHat.x * e1.z, lHat.x * e1.y - lHat.y * e1.x};
    return std::atan2(Dot(a, e2), Dot(a, e1));
  };
  double swept = 0.0, last = azimuth(Rotate(start.orientation, {1, 0, 0}));
  double worstEnergy = 0.0, worstMomentum = 0.0;
  const int chunks = 1000, perChunk = 100;  // 10^5 steps
  for (int k = 0; k < chunks; ++k) {
    REQUIRE(world->Step(perChunk).Ok());
    const BodyState b = world->Body(0);
    const Vec3 l = momentum(b);
    worstMomentum = std::max(worstMomentum, std::hypot(l.x - l0.x, l.y - l0.y, l.z - l0.z) / lNorm);
    worstEnergy = std::max(worstEnergy, std::fabs(world->KineticEnergy() - e0) / e0);
    const double now = azimuth(Rotate(b.orientation, {1, 0, 0}));
    double step = now - last;
    if (step > std::numbers::pi) step -= 2 * std::numbers::pi;
    if (step < -std::numbers::pi) step += 2 * std::numbers::pi;
    swept += step;
    last = now;
  }
  const double rate = swept / (chunks * perChunk * scene.dt);
  const double theory = lNorm / perp;  // the symmetry axis precesses about L at |L| / I_perp
  std::printf("MEASURED: torque-free clump: energy drift %.3e, momentum drift %.3e, precession %.6f rad/s "
              "(theory %.6f, err %.3e)\n", worstEnergy, worstMomentum, rate, theory, std::fabs(rate / theory - 1));
  CHECK(worstEnergy < 1e-6);
  CHECK(worstMomentum < 1e-6);
  CHECK(rate == Approx(theory).epsilon(0.005));
}

TEST_CASE("a two-sphere grain dropped on a plane comes to rest lying down", "[clump][regression]") {
  SceneDesc scene;
  test::AddPaperMaterials(scene);
  BodyDesc grain = Grain(0.0076, {0.0, 0.03, 0.0});
  const double s = std::sqrt(0.5);
  grain.orientation = {std::cos(0.6), 0.0, s * std::sin(0.6), s * std::sin(0.6)};  // tilted
  grain.angularVelocity = {3.0, -2.0, 5.0};
  scene.bodies = {grain};
  WallDesc floor;
  floor.material = 2;
  scene.walls = {floor};
  test::OwnedWorld world(scene);
  REQUIRE(world->Step(static_cast<std::int64_t>(1.0 / world->Dt())).Ok());
  const BodyState rest = world->Body(0);
  REQUIRE(world->Step(static_cast<std::int64_t>(0.3 / world->Dt())).Ok());
  const BodyState later = world->Body(0);
  const Vec3 axis = Rotate(later.orientation, {1, 0, 0});
  const double drift = std::hypot(later.position.x - rest.position.x, later.position.y - rest.position.y,
                                  later.position.z - rest.position.z);
  std::printf("MEASURED: dropped grain: axis tilt |a_y| %.2e, height %.6f m, speed %.2e m/s, spin %.2e rad/s, "
              "drift over 0.3 s %.2e m\n", std::fabs(axis.y), later.position.y,
              std::sqrt(Dot(later.velocity, later.velocity)), std::sqrt(Dot(later.angularVelocity, later.angularVelocity)), drift);
  CHECK(std::fabs(axis.y) < 1e-3);                          // lying down: both spheres on the floor
  CHECK(later.position.y == Approx(0.0038).margin(5e-5));   // resting on its spheres
  CHECK(std::sqrt(Dot(later.velocity, later.velocity)) < 1e-4);
  CHECK(drift < 1e-5);
}

TEST_CASE("two-sphere grains stacked in a tube settle and stay put", "[clump][regression][heavy]") {
  SceneDesc scene = test::ColumnInCylinder(240, 0.035, 4);
  // Turn every second lattice site's sphere into a two-sphere grain lying along x or z.
  std::vector<BodyDesc> grains;
  for (std::size_t k = 0; k < scene.bodies.size(); k += 2) {
    BodyDesc g = Grain(0.0038, scene.bodies[k].position);
    if (k % 4 == 0) g.orientation = {std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0};
    grains.push_back(g);
  }
  // Lattice pitch 2.3 R leaves room for grains 2R + d = 3 R long only every second site.
  for (std::size_t k = 0; k < grains.size(); ++k) {
    grains[k].position.y *= 1.6;
  }
  scene.bodies = grains;
  test::OwnedWorld world(scene);
  double peak = 0.0;
  for (int k = 0; k < 80; ++k) {
    REQUIRE(world->Step(500).Ok());  // 0.8 s in all
    peak = std::max(peak, world->KineticEnergy());
  }
  std::vector<Vec3> before;
  for (std::int64_t b = 0; b < world->BodyCount(); ++b) before.push_back(world->Body(b).position);
  REQUIRE(world->Step(10000).Ok());  // 0.2 s more
  double moved = 0.0, radial = 0.0;
  for (std::int64_t b = 0; b < world->BodyCount(); ++b) {
    const Vec3 p = world->Body(b).position;
    moved = std::max(moved, std::hypot(p.x - before[static_cast<std::size_t>(b)].x, p.y - before[static_cast<std::size_t>(b)].y,
                                       p.z - before[static_cast<std::size_t>(b)].z));
  }
  for (std::int64_t s = 0; s < world->SphereCount(); ++s) {
    const SphereState sp = world->Sphere(s);
    radial = std::max(radial, std::hypot(sp.position.x, sp.position.z));
  }
  std::printf("MEASURED: clump column: kinetic energy %.3e of peak %.3e, largest move over 0.2 s %.2e m\n",
              world->KineticEnergy(), peak, moved);
  CHECK(world->KineticEnergy() < 1e-4 * peak);
  CHECK(moved < 1e-4);
  CHECK(radial < 0.035);
}
