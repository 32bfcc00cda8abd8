// The sorted cell list finds exactly the pairs a brute-force search finds, on random
// configurations, including after many re-sorts of the store.
#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "grid/cell_list.h"
#include "store/particle_store.h"
#include "support/scenes.h"
#include "store/kinematic_rows.h"

using namespace dem;

namespace {

using PairSet = std::set<std::pair<int, int>>;

PairSet BruteForce(const ParticleStore& s, double skin) {
  PairSet pairs;
  for (std::int64_t a = 0; a < s.count; ++a)
    for (std::int64_t b = a + 1; b < s.count; ++b) {
      const double dx = s.posX[b] - s.posX[a], dy = s.posY[b] - s.posY[a], dz = s.posZ[b] - s.posZ[a];
      const double reach = s.radius[a] + s.radius[b] + skin;
      if (dx * dx + dy * dy + dz * dz < reach * reach)
        pairs.insert({std::min(s.id[a], s.id[b]), std::max(s.id[a], s.id[b])});
    }
  return pairs;
}

PairSet FromCellList(ParticleStore& s, const CellList& list, double skin, std::vector<std::int32_t>& a,
                     std::vector<std::int32_t>& b) {
  PackKinematicRows(s, 0, s.count);  // FindPairs reads positions and radii from the place rows
  const std::int64_t n = FindPairs(list, s.placeRows, nullptr, skin, a.data(), b.data(), static_cast<std::int64_t>(a.size()));
  REQUIRE(n <= static_cast<std::int64_t>(a.size()));
  PairSet pairs;
  for (std::int64_t p = 0; p < n; ++p) {
    const int ia = s.id[a[static_cast<std::size_t>(p)]], ib = s.id[b[static_cast<std::size_t>(p)]];
    const bool fresh = pairs.insert({std::min(ia, ib), std::max(ia, ib)}).second;
    REQUIRE(fresh);  // no pair twice
  }
  return pairs;
}

}  // namespace

TEST_CASE("cell list pairs equal brute-force pairs over many re-sorts", "[grid]") {
  const std::uint32_t seed = GENERATE(1u, 2u, 3u, 4u, 5u);
  std::mt19937 rng(seed);
  const int n = std::uniform_int_distribution<int>(2, 600)(rng);
  // A spread that is sometimes dense, sometimes sparse and elongated (grains rolling away).
  const double spreadX = std::uniform_real_distribution<double>(0.01, 0.5)(rng);
  const double spreadY = std::uniform_real_distribution<double>(0.005, 0.1)(rng);
  const double spreadZ = std::uniform_real_distribution<double>(0.01, 0.5)(rng);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> radii(0.001, 0.004);

  std::vector<std::byte> memory(1 << 22);
  Arena arena(memory.data() + (64 - reinterpret_cast<std::uintptr_t>(memory.data()) % 64) % 64, (1 << 22) - 64);
  ParticleStore store;
  LayoutParticleStore(arena, n, 0, false, false, false, store);
  CellList list;
  LayoutCellList(arena, n, n, list);
  auto* scratch = arena.Allocate<std::uint64_t>(store.capacity);
  double maxRadius = 0.0;
  for (int i = 0; i < n; ++i) {
    store.posX[i] = spreadX * unit(rng), store.posY[i] = spreadY * unit(rng), store.posZ[i] = spreadZ * unit(rng);
    store.radius[i] = radii(rng);
    maxRadius = std::max(maxRadius, store.radius[i]);
    store.id[i] = i;
    store.slotOf[i] = i;
  }
  const double skin = 0.3 * maxRadius;
  list.cellSize = 2.0 * maxRadius + skin;
  std::vector<std::int32_t> a(static_cast<std::size_t>(n) * n / 2 + 1), b(a.size());

  for (int round = 0; round < 40; ++round) {
    REQUIRE(BuildCellList(store.posX, store.posY, store.posZ, store.id, n, list).Ok());
    INFO("seed " << seed << " round " << round << " n " << n);
    // Without re-sorting the cell list works through its order indirection ...
    CHECK(FromCellList(store, list, skin, a, b) == BruteForce(store, skin));
    // ... and after re-sorting the store by cell, directly.
    PermuteParticleStore(store, list.order, scratch);
    for (int k = 0; k < n; ++k) list.order[k] = k;
    for (int k = 0; k < n; ++k) REQUIRE(store.slotOf[store.id[k]] == k);
    CHECK(FromCellList(store, list, skin, a, b) == BruteForce(store, skin));
    for (int i = 0; i < n; ++i) {
      store.posX[i] += 0.2 * maxRadius * unit(rng);
      store.posY[i] += 0.2 * maxRadius * unit(rng);
      store.posZ[i] += 0.2 * maxRadius * unit(rng);
    }
  }
}

TEST_CASE("the world's contacts are exactly the overlapping pairs, however far grains spread", "[grid]") {
  SceneDesc scene = test::ColumnInCylinder(400, 0.04, 11);
  scene.recordContacts = true;
  // Lift the tube out of the way at once so grains spread over the floor.
  scene.walls[1].moving = true;
  scene.walls[1].motion.velocity = {0.0, 2.0, 0.0};
  test::OwnedWorld world(scene);
  std::vector<ContactRecord> contacts(20000);
  for (int round = 0; round < 10; ++round) {
    REQUIRE(world->Step(1500).Ok());
    const std::int64_t n = world->Contacts(contacts.data(), static_cast<std::int64_t>(contacts.size()));
    REQUIRE(n <= static_cast<std::int64_t>(contacts.size()));
    std::set<std::pair<std::int64_t, std::int64_t>> fromWorld, brute;
    for (std::int64_t k = 0; k < n; ++k) {
      const ContactRecord& c = contacts[static_cast<std::size_t>(k)];
      if (c.bodyB >= 0) fromWorld.insert({std::min(c.bodyA, c.bodyB), std::max(c.bodyA, c.bodyB)});
    }
    for (std::int64_t i = 0; i < world->BodyCount(); ++i)
      for (std::int64_t j = i + 1; j < world->BodyCount(); ++j) {
        const BodyState bi = world->Body(i), bj = world->Body(j);
        const double dx = bj.position.x - bi.position.x, dy = bj.position.y - bi.position.y,
                     dz = bj.position.z - bi.position.z;
        const double reach = bi.radius + bj.radius;
        if (dx * dx + dy * dy + dz * dz < reach * reach) brute.insert({i, j});
      }
    INFO("round " << round);
    CHECK(fromWorld == brute);
  }
}
