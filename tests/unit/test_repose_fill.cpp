// The fill: non-overlapping, inside the tube, deterministic per seed, and a clear error when full.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "common/input_error.h"
#include "repose/repose_fill.h"

using namespace repose;

namespace {

struct Centre {
  double x, y, z, r;
};

std::vector<Centre> Spheres(const std::vector<dem::BodyDesc>& bodies) {
  std::vector<Centre> out;
  for (const auto& b : bodies) {
    if (b.spheres.empty()) {
      out.push_back({b.position.x, b.position.y, b.position.z, b.radius});
      continue;
    }
    const dem::Quat q = b.orientation;
    for (const auto& s : b.spheres) {
      // Rotate the offset by q (v' = q v q*).
      const dem::Vec3 v = s.offset;
      const double tx = 2 * (q.y * v.z - q.z * v.y), ty = 2 * (q.z * v.x - q.x * v.z), tz = 2 * (q.x * v.y - q.y * v.x);
      out.push_back({b.position.x + v.x + q.w * tx + (q.y * tz - q.z * ty),
                     b.position.y + v.y + q.w * ty + (q.z * tx - q.x * tz),
                     b.position.z + v.z + q.w * tz + (q.x * ty - q.y * tx), s.radius});
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the fill places grains without overlap inside the tube", "[host][fill]") {
  const double d = GENERATE(0.0, 0.0038, 0.0076);
  const FillRegion region{0.05, 0.2, 1e-5};
  const auto bodies = FillCylinder(TwoSphereGrain(0.0038, d), 400, region, 0, 7);
  REQUIRE(bodies.size() == 400);
  const auto spheres = Spheres(bodies);
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Centre& a = spheres[i];
    REQUIRE(std::hypot(a.x, a.z) + a.r <= region.radius);
    REQUIRE(a.y - a.r >= 0.0);
    REQUIRE(a.y + a.r <= region.height);
    for (std::size_t j = i + 1; j < spheres.size(); ++j) {
      const Centre& b = spheres[j];
      if ((d > 0.0) && i % 2 == 0 && j == i + 1) continue;  // the two spheres of one grain
      REQUIRE(std::hypot(a.x - b.x, a.y - b.y, a.z - b.z) >= a.r + b.r);
    }
  }
}

TEST_CASE("the fill is the same for a seed and differs between seeds", "[host][fill]") {
  const FillRegion region{0.05, 0.2, 1e-5};
  const auto a = FillCylinder(TwoSphereGrain(0.0038, 0.002), 300, region, 0, 1);
  const auto b = FillCylinder(TwoSphereGrain(0.0038, 0.002), 300, region, 0, 1);
  const auto c = FillCylinder(TwoSphereGrain(0.0038, 0.002), 300, region, 0, 2);
  bool same = true, differ = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = same && a[i].position.x == b[i].position.x && a[i].position.y == b[i].position.y &&
           a[i].orientation.w == b[i].orientation.w;
    differ = differ || a[i].position.x != c[i].position.x;
  }
  CHECK(same);
  CHECK(differ);
}

TEST_CASE("the paper's 20,500 spheres fit the full-size tube", "[host][fill]") {
  const auto bodies = FillCylinder(TwoSphereGrain(0.0038, 0.0), 20500, FillRegion{0.1, 0.75, 1e-5}, 0, 1);
  CHECK(bodies.size() == 20500);
}

TEST_CASE("asking for more than the tube holds is a clear error", "[host][fill]") {
  CHECK_THROWS_AS(FillCylinder(TwoSphereGrain(0.0038, 0.0), 5000, FillRegion{0.03, 0.1, 1e-5}, 0, 1), InputError);
  CHECK_THROWS_WITH(FillCylinder(TwoSphereGrain(0.0038, 0.0), 5000, FillRegion{0.03, 0.1, 1e-5}, 0, 1),
                    Catch::Contains("repose.total_mass") && Catch::Contains("holds only"));
}

TEST_CASE("a small tube that random insertion cannot fill gets the rest in a column above it", "[host][fill]") {
  // scale 0.25 of the paper's rig, d = 7.6 mm: the tube holds only about 156 of the 160 grains by
  // random insertion, though they fit once settled.
  const FillRegion region{0.025, 0.1875, 1e-5};
  const auto bodies = FillCylinder(TwoSphereGrain(0.0038, 0.0076), 160, region, 0, 1);
  REQUIRE(bodies.size() == 160);
  std::size_t above = 0;
  for (const dem::BodyDesc& b : bodies) {
    if (b.position.y > region.height) ++above;
    CHECK(std::hypot(b.position.x, b.position.z) < region.radius);
  }
  CHECK(above > 0);
  CHECK(above < 20);
}
