// A column of spheres settles in a cylinder to rest without passing through a wall, and the same
// scene gives the same bits every run, compared step by step.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "support/scenes.h"

using namespace dem;

TEST_CASE("a column settles to rest in a cylinder without crossing a wall", "[determinism][regression]") {
  const double tubeRadius = 0.03;
  const SceneDesc scene = test::ColumnInCylinder(200, tubeRadius, 5);
  test::OwnedWorld world(scene);
  double peakEnergy = 0.0, worstRadial = 0.0, lowest = 1.0;
  const int chunks = 250;  // 250 x 100 steps of 2e-5 s = 0.5 s
  for (int k = 0; k < chunks; ++k) {
    REQUIRE(world->Step(100).Ok());
    peakEnergy = std::max(peakEnergy, world->KineticEnergy());
    for (std::int64_t id = 0; id < world->BodyCount(); ++id) {
      const BodyState b = world->Body(id);
      worstRadial = std::max(worstRadial, std::hypot(b.position.x, b.position.z));
      lowest = std::min(lowest, b.position.y);
    }
  }
  const double finalEnergy = world->KineticEnergy();
  INFO("peak kinetic energy " << peakEnergy << " J, final " << finalEnergy << " J");
  CHECK(finalEnergy < 1e-4 * peakEnergy);
  // Centres stay inside the tube and above the floor (a sphere that crossed would be outside).
  CHECK(worstRadial < tubeRadius);
  CHECK(lowest > 0.0);
}

TEST_CASE("the same scene gives identical bits, step by step", "[determinism]") {
  const SceneDesc scene = test::ColumnInCylinder(300, 0.03, 9);
  test::OwnedWorld first(scene);
  test::OwnedWorld second(scene);
  for (int k = 0; k < 100; ++k) {
    REQUIRE(first->Step(50).Ok());
    REQUIRE(second->Step(50).Ok());
    REQUIRE(test::StateHash(*first) == test::StateHash(*second));
  }
  CHECK(first->NeighbourRebuilds() == second->NeighbourRebuilds());
}
