// Fixed memory: the world lives in one block; stepping never allocates; a capacity that runs out
// stops the step and names itself with the value needed.
#include <atomic>
#include <cstdlib>
#include <new>

#include <catch2/catch.hpp>

#include "support/scenes.h"

namespace {
std::atomic<long> gAllocations{0};
}

// Counting global allocator for this test binary: every form forwards to malloc and free, so
// that no pair of new and delete can mismatch (AddressSanitizer checks that).
namespace {
void* CountedAllocate(std::size_t bytes) {
  ++gAllocations;
  return std::malloc(bytes ? bytes : 1);
}
}  // namespace
void* operator new(std::size_t bytes) {
  if (void* p = CountedAllocate(bytes)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t bytes) {
  if (void* p = CountedAllocate(bytes)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept { return CountedAllocate(bytes); }
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept { return CountedAllocate(bytes); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace dem;

TEST_CASE("stepping a busy scene allocates nothing", "[arena]") {
  const SceneDesc scene = test::ColumnInCylinder(300, 0.04, 7);
  test::OwnedWorld world(scene);
  world->Step(10);  // warm up
  const long before = gAllocations.load();
  const StepStatus status = world->Step(2000);
  const long after = gAllocations.load();
  REQUIRE(status.Ok());
  CHECK(world->NeighbourRebuilds() > 1);
  CHECK(after - before == 0);
}

TEST_CASE("the block is exactly what RequiredBytes measured, and aligned", "[arena]") {
  const SceneDesc scene = test::ColumnInCylinder(100, 0.03, 1);
  const Capacity cap = CapacityForScene(scene);
  const std::size_t bytes = World::RequiredBytes(scene, cap);
  test::OwnedWorld world(scene, cap);
  CHECK(world->ArenaBytes() == bytes);
  CHECK(bytes % World::cAlignment == 0);
}

TEST_CASE("a block that is too small is refused with the size needed", "[arena]") {
  const SceneDesc scene = test::ColumnInCylinder(10, 0.03, 1);
  const Capacity cap = CapacityForScene(scene);
  const std::size_t bytes = World::RequiredBytes(scene, cap);
  void* block = std::aligned_alloc(World::cAlignment, bytes);
  CHECK_THROWS_WITH(World::Create(scene, cap, block, bytes - 64),
                    Catch::Contains("need " + std::to_string(bytes)));
  std::free(block);
}

TEST_CASE("running out of pairs stops the step and names maxPairs with the value needed", "[arena]") {
  SceneDesc scene = test::ColumnInCylinder(200, 0.03, 3);
  Capacity cap = CapacityForScene(scene);
  cap.maxPairs = 64;
  // Packed closer than the cutoff, the initial build already needs more than 64 pairs: Create
  // refuses with the same message.
  SceneDesc packed = scene;
  for (auto& b : packed.bodies) b.position = {0.92 * b.position.x, 0.92 * b.position.y, 0.92 * b.position.z};
  CHECK_THROWS_WITH(test::OwnedWorld(packed, cap), Catch::Contains("maxPairs") && Catch::Contains("needed"));

  // A loose start that fits, then packs denser as it settles, runs out during a step: on one
  // thread and on two (whose pair search runs in parts), at the same step, needing as many.
  for (auto& b : scene.bodies) b.position.y *= 3.0;
  cap = CapacityForScene(scene);
  cap.maxPairs = 200;
  std::int64_t stopStep[2] = {}, needed[2] = {};
  for (int threads = 1; threads <= 2; ++threads) {
    scene.threads = threads;
    test::OwnedWorld world(scene, cap);
    StepStatus status;
    for (int k = 0; k < 20000 && status.Ok(); ++k) status = world->Step(1);
    REQUIRE(status.bits == cStepPairsFull);
    CHECK(status.needed > 200);
    CHECK_THAT(Describe(status), Catch::Contains("maxPairs") && Catch::Contains(std::to_string(status.needed)));
    stopStep[threads - 1] = world->StepCount(), needed[threads - 1] = status.needed;
  }
  CHECK(stopStep[0] == stopStep[1]);
  CHECK(needed[0] == needed[1]);
}

TEST_CASE("a grain that leaves the indexable domain stops the run naming it", "[arena]") {
  SceneDesc scene = test::ColumnInCylinder(20, 0.03, 3);
  scene.bodies[5].velocity = {1.0e7, 0.0, 0.0};  // flies 2^20 cells away within a few steps
  scene.gravity = {0, 0, 0};
  test::OwnedWorld world(scene);
  StepStatus status;
  for (int k = 0; k < 100 && status.Ok(); ++k) status = world->Step(100);
  REQUIRE(status.bits == cStepParticleLeftDomain);
  CHECK(status.body == 5);
  CHECK_THAT(Describe(status), Catch::Contains("body 5"));
}

TEST_CASE("bad scenes are refused naming the field", "[arena]") {
  SceneDesc scene = test::ColumnInCylinder(10, 0.03, 1);
  SECTION("radius") {
    scene.bodies[3].radius = -1.0;
    CHECK_THROWS_WITH(test::OwnedWorld(scene), Catch::Contains("bodies[3].radius"));
  }
  SECTION("missing interaction") {
    scene.interactions.pop_back();
    CHECK_THROWS_WITH(test::OwnedWorld(scene), Catch::Contains("concrete"));
  }
  SECTION("restitution") {
    scene.interactions[0].restitution = 0.0;
    CHECK_THROWS_WITH(test::OwnedWorld(scene), Catch::Contains("interactions[0].restitution"));
  }
}
