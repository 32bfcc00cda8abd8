// World::DeepestOverlap, the watchdog's probe: the contact of largest overlap / smaller radius at
// the current positions, over the neighbour pairs and the walls, and nothing when nothing touches.

#include <catch2/catch.hpp>

#include "support/scene_builders.h"

namespace {

using namespace dem;
using namespace dem::test;

}  // namespace

TEST_CASE("DeepestOverlap finds the deepest sphere pair relative to the smaller radius", "[contact]") {
  // Surfaces 1 mm into each other (gap -1 mm), radii 4 and 2 mm: 0.5 of the smaller.
  const SceneDesc scene = TwoSpheresHeadOn(SoftGrain(), 0.004, 0.002, 0.0, -0.001, ContactLaw{}, 1.0e-6);
  OwnedWorld world(scene);
  const DeepestContact c = world->DeepestOverlap();
  CHECK(c.bodyA + c.bodyB == 1);  // bodies 0 and 1, in either order
  CHECK(c.overlap == Approx(0.001));
  CHECK(c.radius == Approx(0.002));
}

TEST_CASE("DeepestOverlap counts a centre under a floor as deeper than its radius", "[contact]") {
  const SceneDesc scene =
      SphereAbovePlane(SoftGrain(), SoftGrain(), 0.004, -0.001, {}, {}, ContactLaw{}, {0.0, 0.0, 0.0}, 1.0e-6);
  OwnedWorld world(scene);
  const DeepestContact c = world->DeepestOverlap();
  CHECK(c.bodyA == 0);
  CHECK(c.bodyB == -1);  // wall 0
  CHECK(c.overlap == Approx(0.005));
  CHECK(c.overlap / c.radius == Approx(1.25));
}

TEST_CASE("DeepestOverlap reports nothing when nothing touches", "[contact]") {
  const SceneDesc scene = TwoSpheresHeadOn(SoftGrain(), 0.004, 0.004, 0.0, 0.001, ContactLaw{}, 1.0e-6);
  OwnedWorld world(scene);
  CHECK(world->DeepestOverlap().bodyA == -1);
}
