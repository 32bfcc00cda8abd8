// The bodies of a clump scene follow their first spheres at every re-sort: each work block then
// moves the bodies whose spheres it holds. The order, the blocks and the owners are checked on a
// small store by hand.
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "store/clump_store.h"
#include "store/particle_store.h"

using namespace dem;

TEST_CASE("bodies take the order of their first spheres, and owners follow them", "[unit]") {
  // Bodies 0, 1, 2 of 2, 1 and 2 spheres: stable sphere ids 0-1, 2, 3-4.
  const std::int32_t sphereCount[3] = {2, 1, 2}, firstSphere[3] = {0, 2, 3};
  std::vector<std::byte> block(1 << 16);
  Arena arena(block.data(), block.size());
  ParticleStore spheres;
  LayoutParticleStore(arena, 5, 0, false, false, true, spheres, false);
  ClumpStore bodies;
  LayoutClumpStore(arena, 3, 2, 5, bodies);
  for (std::int32_t b = 0; b < 3; ++b) {
    bodies.id[b] = bodies.slotOf[b] = b;
    bodies.firstSphere[b] = firstSphere[b], bodies.sphereCount[b] = sphereCount[b];
    bodies.templateOf[b] = sphereCount[b] - 1;  // the one-sphere template 0, the two-sphere template 1
    bodies.posX[b] = 10.0 * b;
    for (std::int32_t k = 0; k < sphereCount[b]; ++k) {
      const std::int32_t i = firstSphere[b] + k;
      spheres.id[i] = spheres.slotOf[i] = i, spheres.owner[i] = b, spheres.posX[i] = 10.0 * b + k;
      spheres.component[i] = sphereCount[b] == 1 ? 0 : 1 + k;  // the rows of templates 0 and 1
    }
  }
  // The spheres' new order (new slot k takes old slot order[k]): 4, 2, 0, 3, 1; two blocks of
  // sphere slots [0, 2) and [2, 5).
  const std::int32_t sphereOrder[5] = {4, 2, 0, 3, 1};
  const std::int64_t sphereBlock[3] = {0, 2, 5};
  std::int32_t bodyOrder[3];
  std::int64_t bodyBlock[3];
  OrderBodiesBySpheres(bodies, spheres, sphereOrder, sphereBlock, 2, bodyOrder, bodyBlock);
  // First spheres land at new slots: body 1's (id 2) at 1, body 0's (id 0) at 2, body 2's (id 3) at 3.
  CHECK(std::vector<std::int32_t>(bodyOrder, bodyOrder + 3) == std::vector<std::int32_t>{1, 0, 2});
  CHECK(std::vector<std::int64_t>(bodyBlock, bodyBlock + 3) == std::vector<std::int64_t>{0, 1, 3});

  std::vector<std::uint64_t> scratch(8);
  RelabelOwners(spheres, bodies.id);
  PermuteParticleArrays(spheres, sphereOrder, scratch.data(), 0, 1);
  IndexSlotsById(spheres);
  for (int part = 0; part < 2; ++part) PermuteClumpArrays(bodies, bodyOrder, scratch.data(), part, 2);
  IndexBodySlotsById(bodies);
  RelabelOwners(spheres, bodies.slotOf);
  for (std::int32_t id = 0; id < 3; ++id) {
    const std::int32_t slot = bodies.slotOf[id];
    CHECK(bodies.id[slot] == id);
    CHECK(bodies.posX[slot] == 10.0 * id);
    CHECK(bodies.firstSphere[slot] == firstSphere[id]);
    CHECK(bodies.sphereCount[slot] == sphereCount[id]);
    CHECK(bodies.templateOf[slot] == sphereCount[id] - 1);
  }
  // Every sphere's owner slot holds the body it belongs to, and its data moved with it.
  for (std::int32_t i = 0; i < 5; ++i) {
    const std::int32_t slot = spheres.slotOf[i], owner = bodies.id[spheres.owner[slot]];
    CHECK(i >= firstSphere[owner]);
    CHECK(i < firstSphere[owner] + sphereCount[owner]);
    CHECK(spheres.posX[slot] == 10.0 * owner + (i - firstSphere[owner]));
    CHECK(spheres.component[slot] == (sphereCount[owner] == 1 ? 0 : 1 + i - firstSphere[owner]));
  }
}
