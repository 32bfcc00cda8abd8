// A re-sort between two steps moves the spheres to other slots while their sums rows already hold
// the next force pass's start (m g of each slot's sphere, in a sphere scene of the double law).
// Spheres of unequal masses falling freely, without a contact, each in its own lane along x while
// they pass one another along z (so the cell order changes again and again): each must keep
// v_y = -g t to rounding, and the run must have the bits of one that re-sorts only at Create.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#include "support/scene_builders.h"

using namespace dem;

namespace {

constexpr int cSpheres = 8;
constexpr double cVz[cSpheres] = {0.7, -0.3, 0.1, -0.9, 0.5, -0.6, 0.2, -0.1};  // (unit: m/s)

SceneDesc PassingSpheres(int threads, int resortEvery) {
  SceneDesc scene;
  scene.materials = {test::SoftGrain()};
  scene.interactions = {test::Interaction(0, 0, {0.5, 0.3, 0.0})};
  for (int i = 0; i < cSpheres; ++i) {
    // Radii 1 and 2 mm (masses 1:8), lanes 10 mm apart along x: never a contact.
    const double radius = i % 2 == 0 ? 0.001 : 0.002;
    scene.bodies.push_back(test::Sphere(0, radius, {0.01 * i, 1.0, 0.0}, {0.0, 0.0, cVz[i]}));
  }
  scene.threads = threads;
  scene.resortEvery = resortEvery;
  return scene;
}

std::uint64_t Bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

}  // namespace

TEST_CASE("a re-sort leaves every sphere its own gravity (unequal masses, double law)", "[regression]") {
  for (int threads : {1, 2}) {
    INFO(threads << " thread(s)");
    test::OwnedWorld resorting(PassingSpheres(threads, 1)), once(PassingSpheres(threads, 1 << 30));
    const Vec3 g = PassingSpheres(threads, 1).gravity;
    for (int chunk = 0; chunk < 20; ++chunk) {
      REQUIRE(resorting->Step(100).Ok());
      REQUIRE(once->Step(100).Ok());
      const double t = resorting->Time();
      for (std::int64_t b = 0; b < cSpheres; ++b) {
        INFO("body " << b << " at t = " << t);
        const BodyState s = resorting->Body(b);
        CHECK(s.velocity.y == Approx(g.y * t).epsilon(1e-9));
        CHECK(s.velocity.z == cVz[b]);
        CHECK(Bits(s.position.y) == Bits(once->Body(b).position.y));
        CHECK(Bits(s.velocity.y) == Bits(once->Body(b).velocity.y));
      }
    }
    // The skin (0.2 mm) is crossed every twenty steps or so: many re-sorts, in changing orders.
    CHECK(resorting->NeighbourRebuilds() > 50);
  }
}
