// Three spheres dropped on a floor, through the kernel's public API alone: describe the scene,
// size the world's one memory block, build the world in it, step, read the bodies back. Prints
// each sphere's rebound: the highest its centre climbs after the first impact, and the
// restitution that height implies, sqrt(h_rebound / h_drop), against the one asked for.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dem/capacity.h"
#include "dem/world.h"

int main() {
  constexpr double cRadius = 0.004;        // m
  constexpr double cDrop = 0.05;           // m of free fall to the floor
  const double restitutions[] = {0.3, 0.6, 0.9};

  dem::SceneDesc scene;
  scene.materials = {{"floor", 3.0e7, 0.31, 1180.0}};
  for (int k = 0; k < 3; ++k) scene.materials.push_back({"grain" + std::to_string(k), 3.0e7, 0.31, 1180.0});
  for (int k = 0; k < 3; ++k) {
    dem::InteractionDesc floorPair;
    floorPair.materialA = 1 + k;
    floorPair.materialB = 0;
    floorPair.restitution = restitutions[k];
    scene.interactions.push_back(floorPair);
    for (int j = k; j < 3; ++j) {
      dem::InteractionDesc grains;
      grains.materialA = 1 + k;
      grains.materialB = 1 + j;
      grains.restitution = 0.5;
      scene.interactions.push_back(grains);
    }
  }
  for (int k = 0; k < 3; ++k) {
    dem::BodyDesc sphere;
    sphere.material = 1 + k;
    sphere.radius = cRadius;
    sphere.position = {0.03 * k, cRadius + cDrop, 0.0};  // 3 cm apart: they never touch
    scene.bodies.push_back(sphere);
  }
  dem::WallDesc floor;
  floor.type = dem::EWallType::Plane;
  floor.material = 0;
  scene.walls.push_back(floor);
  scene.dtRayleighFraction = 0.1;  // fine enough that the damper gives its restitution closely

  // The world lives in one caller-owned block: nothing is allocated while it steps.
  const dem::Capacity capacity = dem::CapacityForScene(scene);
  const std::size_t bytes = dem::World::RequiredBytes(scene, capacity);
  const std::size_t rounded = (bytes + dem::World::cAlignment - 1) / dem::World::cAlignment * dem::World::cAlignment;
  void* block = std::aligned_alloc(dem::World::cAlignment, rounded);
  if (block == nullptr) return 1;
  dem::World* world = dem::World::Create(scene, capacity, block, rounded);

  std::vector<bool> hit(3, false);
  std::vector<double> apex(3, 0.0);
  const double fall = std::sqrt(2.0 * cDrop / 9.81);
  while (world->Time() < 2.5 * fall) {
    world->Step(10);
    for (int k = 0; k < 3; ++k) {
      const dem::BodyState b = world->Body(k);
      if (b.velocity.y > 0.0) hit[k] = true;  // on its way up: it has bounced
      if (hit[k]) apex[k] = std::max(apex[k], b.position.y - cRadius);
    }
  }
  std::printf("dem kernel %s: %lld steps of %.3g s, %zu bytes of world\n", dem::BuildConfigString(),
              static_cast<long long>(world->StepCount()), world->Dt(), world->ArenaBytes());
  int status = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::sqrt(apex[k] / cDrop);
    std::printf("sphere %d: dropped %.3f m, rebounds %.4f m: restitution %.3f (asked %.2f)\n", k, cDrop, apex[k], e,
                restitutions[k]);
    if (!(std::fabs(e - restitutions[k]) < 0.05)) status = 1;  // a rebound that far off means a broken build
  }
  world->~World();
  std::free(block);
  return status;
}
