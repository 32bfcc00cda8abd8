// The clump force gather sums each body's spheres onto it, sphere by sphere in id order, with the
// scalar expressions: checked bit for bit against those expressions written out here, on bodies
// of one, two and three spheres mixed within one lane group (the lanes whose body has no sphere k
// keep their sums) and past the last full group (the scalar tail), with the spheres in shuffled
// slots; every row read is restarted at zero.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "contact/sphere_sums.h"
#include "step/clump_motion.h"
#include "store/clump_store.h"
#include "store/kinematic_rows.h"
#include "store/particle_store.h"

using namespace dem;

TEST_CASE("clump gather: mixed sphere counts, shuffled slots, the scalar sums bit for bit", "[unit]") {
  constexpr int cBodies = 21;  // two full groups of 8 (one of 4 on AVX2) and a tail
  std::vector<std::int32_t> count(cBodies), first(cBodies);
  std::int32_t spheres = 0;
  for (int b = 0; b < cBodies; ++b) count[b] = 1 + (b * 7 + b / 3) % 3, first[b] = spheres, spheres += count[b];

  std::vector<std::byte> block(1 << 20);
  const auto misalign = reinterpret_cast<std::uintptr_t>(block.data()) % 64;  // the rows are 64-byte aligned
  Arena arena(block.data() + (64 - misalign) % 64, block.size() - 64);
  ParticleStore s;
  LayoutParticleStore(arena, spheres, 0, true, false, true, s, false);
  ClumpStore c;
  LayoutClumpStore(arena, cBodies, cBodies, 0, c);  // a template of its own mass for every body
  SphereSums sums;
  LayoutSphereSums(arena, spheres, sums);
  s.count = spheres, c.count = cBodies;

  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<std::int32_t> slots(static_cast<std::size_t>(spheres));
  for (std::int32_t i = 0; i < spheres; ++i) slots[i] = i;
  std::shuffle(slots.begin(), slots.end(), random);
  for (std::int32_t id = 0; id < spheres; ++id) {
    const std::int32_t slot = slots[id];
    s.id[slot] = id, s.slotOf[id] = slot;
    for (int e = 0; e < 4; ++e) s.placeRows[cPlaceRow * slot + e] = value(random);
    for (int e = 0; e < cSumsRow; ++e) sums.rows[cSumsRow * slot + e] = e < 7 ? value(random) : 0.0;
  }
  for (int b = 0; b < cBodies; ++b) {
    c.firstSphere[b] = first[b], c.sphereCount[b] = count[b];
    c.templateOf[b] = b;
    c.templates.mass[b] = 1.0 + value(random) * value(random);
    c.posX[b] = value(random), c.posY[b] = value(random), c.posZ[b] = value(random);
  }
  // Body 0 (one sphere, in a group with bodies of three) gets the force x -0 (m * -0 + -0): the
  // lanes without a sphere k must keep it (adding 0 would make it +0).
  REQUIRE(count[0] == 1);
  sums.rows[cSumsRow * slots[0] + 0] = -0.0;
  const Vec3 gravity{-0.0, -9.81, 0.2};
  struct Expected {
    double f[3], t[3], roll;
  };
  std::vector<Expected> expected(cBodies);
  for (int b = 0; b < cBodies; ++b) {
    Expected& e = expected[b];
    const double m = c.templates.mass[b];
    e = {{m * gravity.x, m * gravity.y, m * gravity.z}, {0.0, 0.0, 0.0}, 0.0};
    for (int k = 0; k < count[b]; ++k) {
      const std::int32_t i = s.slotOf[first[b] + k];
      const double* sum = sums.rows + cSumsRow * i;
      const double* place = s.placeRows + cPlaceRow * i;
      e.f[0] += sum[0], e.f[1] += sum[1], e.f[2] += sum[2];
      const double rx = place[0] - c.posX[b], ry = place[1] - c.posY[b], rz = place[2] - c.posZ[b];
      e.t[0] += sum[3] + (ry * sum[2] - rz * sum[1]);
      e.t[1] += sum[4] + (rz * sum[0] - rx * sum[2]);
      e.t[2] += sum[5] + (rx * sum[1] - ry * sum[0]);
      e.roll += sum[6];
    }
  }

  GatherClumpForces(c, s, sums, gravity, 0, cBodies);
  const auto bits = [](double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
  };
  for (int b = 0; b < cBodies; ++b) {
    INFO("body " << b << " of " << count[b] << " spheres");
    const Expected& e = expected[b];
    CHECK(bits(c.forceX[b]) == bits(e.f[0]));
    CHECK(bits(c.forceY[b]) == bits(e.f[1]));
    CHECK(bits(c.forceZ[b]) == bits(e.f[2]));
    CHECK(bits(c.torqueX[b]) == bits(e.t[0]));
    CHECK(bits(c.torqueY[b]) == bits(e.t[1]));
    CHECK(bits(c.torqueZ[b]) == bits(e.t[2]));
    CHECK(bits(c.rollSum[b]) == bits(e.roll));
  }
  for (std::int64_t k = 0; k < cSumsRow * spheres; ++k) REQUIRE(bits(sums.rows[k]) == 0);
}
