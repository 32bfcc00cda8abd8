// World::SaveState / RestoreState: a world stopped, saved, and restored into a new world (on another
// thread count) steps on to the same bits as the world that never stopped. The host's checkpoint
// files (host/run/checkpoint.cpp) wrap this image.
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#include "support/scenes.h"

using namespace dem;

namespace {

SceneDesc Column(bool clumps, int threads) {
  SceneDesc scene = test::MiniRepose(clumps);
  scene.threads = threads;
  return scene;
}

}  // namespace

TEST_CASE("a world restored from its state image steps on to the same bits, on any thread count", "[determinism]") {
  for (const bool clumps : {false, true}) {
    for (const auto& [saveThreads, restoreThreads] : {std::pair{1, 1}, std::pair{2, 1}, std::pair{1, 2}}) {
      INFO("clumps " << clumps << ", saved on " << saveThreads << " thread(s), restored on " << restoreThreads);
      test::OwnedWorld straight(Column(clumps, 1));
      test::OwnedWorld first(Column(clumps, saveThreads));
      REQUIRE(straight->Step(700).Ok());
      REQUIRE(first->Step(700).Ok());
      std::vector<std::byte> image(first->StateBytes());
      first->SaveState(image.data(), image.size());

      test::OwnedWorld resumed(Column(clumps, restoreThreads));
      REQUIRE(resumed->StateBytes() == image.size());
      resumed->RestoreState(image.data(), image.size());
      CHECK(resumed->StepCount() == 700);
      CHECK(resumed->Time() == first->Time());
      CHECK(test::StateHash(*resumed) == test::StateHash(*straight));
      // On across neighbour rebuilds and the tube's motion.
      REQUIRE(straight->Step(600).Ok());
      REQUIRE(resumed->Step(600).Ok());
      CHECK(test::StateHash(*resumed) == test::StateHash(*straight));
      CHECK(resumed->NeighbourRebuilds() == straight->NeighbourRebuilds());
      CHECK(resumed->KineticEnergy() == straight->KineticEnergy());
    }
  }
}

TEST_CASE("a state image of another layout is refused and leaves the world as it was", "[determinism]") {
  test::OwnedWorld spheres(Column(false, 1)), clumps(Column(true, 1));
  std::vector<std::byte> image(clumps->StateBytes());
  clumps->SaveState(image.data(), image.size());
  REQUIRE(spheres->Step(10).Ok());
  const std::uint64_t before = test::StateHash(*spheres);
  CHECK_THROWS_WITH(spheres->RestoreState(image.data(), image.size()),
                    Catch::Contains("the image is of another layout"));
  std::vector<std::byte> garbage(image.size(), std::byte{7});
  CHECK_THROWS_WITH(spheres->RestoreState(garbage.data(), garbage.size()), Catch::Contains("magic"));
  CHECK_THROWS_WITH(spheres->RestoreState(image.data(), 8), Catch::Contains("shorter than its header"));
  std::vector<std::byte> small(4);
  CHECK_THROWS_WITH(spheres->SaveState(small.data(), small.size()), Catch::Contains("the state needs"));
  CHECK(test::StateHash(*spheres) == before);
  CHECK(spheres->StepCount() == 10);
}
