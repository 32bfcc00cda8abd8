#pragma once
// Scenes shared by tests and benchmarks, and a world that owns its block.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>

#include "dem/world.h"

namespace dem::test {

/// A world and the aligned block it lives in (allocated once, at setup).
class OwnedWorld {
 public:
  OwnedWorld(const SceneDesc& scene, const Capacity& cap) {
    const std::size_t bytes = World::RequiredBytes(scene, cap);
    mBlock = std::aligned_alloc(World::cAlignment, (bytes + World::cAlignment - 1) / World::cAlignment * World::cAlignment);
    try {
      mWorld = World::Create(scene, cap, mBlock, bytes);
    } catch (...) {
      std::free(mBlock);  // a constructor that throws runs no destructor
      throw;
    }
  }
  explicit OwnedWorld(const SceneDesc& scene) : OwnedWorld(scene, CapacityForScene(scene)) {}
  ~OwnedWorld() {
    if (mWorld) mWorld->~World();
    std::free(mBlock);
  }
  OwnedWorld(const OwnedWorld&) = delete;
  OwnedWorld& operator=(const OwnedWorld&) = delete;
  World* operator->() const { return mWorld; }
  World& operator*() const { return *mWorld; }
  const World& Get() const { return *mWorld; }

 private:
  void* mBlock = nullptr;
  World* mWorld = nullptr;
};

/// The paper's grain, cylinder steel and floor concrete (Tables 1 and 2), as materials 0, 1, 2.
inline void AddPaperMaterials(SceneDesc& scene) {
  scene.materials = {{"grain", 3.0e7, 0.31, 1180.0}, {"steel", 1.0e6, 0.3, 7500.0}, {"concrete", 1.0e6, 0.2, 2400.0}};
  scene.interactions = {{0, 0, 0.1, 0.2, 0.01}, {0, 1, 0.1, 0.2, 0.01}, {0, 2, 0.1, 0.53, 0.01}};
}

/// A column of `count` grains (R = 3.8 mm) on a jittered lattice inside a steel tube of the given
/// inner radius standing on a concrete floor, at rest; seeded.
inline SceneDesc ColumnInCylinder(int count, double tubeRadius, std::uint32_t seed) {
  SceneDesc scene;
  AddPaperMaterials(scene);
  const double r = 0.0038, pitch = 2.3 * r;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.1 * r, 0.1 * r);
  const int across = static_cast<int>(std::floor((2.0 * (tubeRadius - 1.2 * r)) / pitch)) + 1;
  int placed = 0;
  for (int layer = 0; placed < count; ++layer)
    for (int a = 0; a < across && placed < count; ++a)
      for (int b = 0; b < across && placed < count; ++b) {
        const double x = -tubeRadius + 1.2 * r + a * pitch, z = -tubeRadius + 1.2 * r + b * pitch;
        if (std::hypot(x, z) > tubeRadius - 1.2 * r) continue;
        BodyDesc body;
        body.material = 0;
        body.radius = r;
        body.position = {x + jitter(rng), 1.2 * r + layer * pitch, z + jitter(rng)};
        scene.bodies.push_back(body);
        ++placed;
      }
  WallDesc floor;
  floor.type = EWallType::Plane;
  floor.material = 2;
  WallDesc tube;
  tube.type = EWallType::Cylinder;
  tube.material = 1;
  tube.radius = tubeRadius;
  tube.height = 1.0;
  scene.walls = {floor, tube};
  return scene;
}

/// ColumnInCylinder(count, 0.03, 9) whose tube starts lifting at 0.01 s, at 0.5 m/s.
inline SceneDesc LiftedColumn(int count) {
  SceneDesc scene = ColumnInCylinder(count, 0.03, 9);
  scene.walls[1].moving = true;
  scene.walls[1].motion = {0.01, {0.0, 0.5, 0.0}};
  return scene;
}

/// A mini repose scene: a column of 300 spheres settles in a tube that starts lifting at 0.01 s;
/// with `clumps`, every third body a two-sphere grain (the golden hashes' and the checkpoints' scene).
inline SceneDesc MiniRepose(bool clumps) {
  SceneDesc scene = LiftedColumn(300);
  if (clumps)
    for (std::size_t k = 0; k < scene.bodies.size(); k += 3) {
      BodyDesc& b = scene.bodies[k];
      b.spheres = {{{-0.001, 0, 0}, 0.0038}, {{0.001, 0, 0}, 0.0038}};
      b.position.y += 0.05;  // room for the longer grain above the lattice
    }
  return scene;
}

/// A column of 150 long grains (two spheres touching in one point, d = 2R), standing upright on
/// the mini scene's lattice stretched to twice its height, in a tube that starts lifting at
/// 0.01 s: a grain's spheres sit in different cells, so after a re-sort they lie far apart in the
/// store, which the clump phases' gather and placement must follow (MiniRepose's short grains
/// keep both spheres in one cell).
inline SceneDesc LongGrainRepose() {
  SceneDesc scene = LiftedColumn(150);
  for (BodyDesc& b : scene.bodies) {
    b.spheres = {{{0, -0.0038, 0}, 0.0038}, {{0, 0.0038, 0}, 0.0038}};
    b.position.y = 2.0 * b.position.y + 0.0038;  // layers 17.5 mm apart for grains 15.2 mm tall
  }
  return scene;
}

/// FNV-1a over the bits of every body's position and velocity, by stable id.
inline std::uint64_t StateHash(const World& world) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    for (int k = 0; k < 8; ++k) h = (h ^ ((bits >> (8 * k)) & 0xff)) * 1099511628211ull;
  };
  for (std::int64_t id = 0; id < world.BodyCount(); ++id) {
    const BodyState b = world.Body(id);
    for (double v : {b.position.x, b.position.y, b.position.z, b.velocity.x, b.velocity.y, b.velocity.z,
                     b.angularVelocity.x, b.angularVelocity.y, b.angularVelocity.z})
      mix(v);
  }
  return h;
}

}  // namespace dem::test
