// World::Step(count) fuses a step's second half kick with the next step's first (one sweep between
// the steps of one call, KickKickDrift), so how the host cuts a run into calls must not change a
// bit: one step per call, one call, and calls of other lengths give the same state, and the state
// left between calls (the store's sums, which the next call's first half kick reads) steps on alike.
#include <catch2/catch.hpp>

#include "support/scenes.h"

using namespace dem;

TEST_CASE("a run cut into calls of any length gives the bits of one call, on any thread count", "[determinism]") {
  for (const bool clumps : {false, true}) {
    for (const int threads : {1, 2}) {
      INFO("clumps " << clumps << ", " << threads << " thread(s)");
      SceneDesc scene = test::MiniRepose(clumps);
      scene.threads = threads;
      test::OwnedWorld whole(scene), single(scene), uneven(scene);
      REQUIRE(whole->Step(700).Ok());
      for (int k = 0; k < 700; ++k) REQUIRE(single->Step(1).Ok());
      for (const int count : {3, 250, 1, 446}) REQUIRE(uneven->Step(count).Ok());
      CHECK(single->StepCount() == 700);
      CHECK(uneven->StepCount() == 700);
      const std::uint64_t hash = test::StateHash(*whole);
      CHECK(test::StateHash(*single) == hash);
      CHECK(test::StateHash(*uneven) == hash);
      CHECK(single->KineticEnergy() == whole->KineticEnergy());
      // On across the tube's lift and neighbour rebuilds, each from the state its calls left.
      REQUIRE(whole->Step(600).Ok());
      REQUIRE(single->Step(600).Ok());
      for (int k = 0; k < 6; ++k) REQUIRE(uneven->Step(100).Ok());
      CHECK(test::StateHash(*single) == test::StateHash(*whole));
      CHECK(test::StateHash(*uneven) == test::StateHash(*whole));
      CHECK(single->NeighbourRebuilds() == whole->NeighbourRebuilds());
    }
  }
}
