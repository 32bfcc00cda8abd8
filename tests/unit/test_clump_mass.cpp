// Mass properties of the two-sphere union: the closed form against numerical integration.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "clump/mass_properties.h"

using namespace dem;

TEST_CASE("two-sphere union: closed form equals numerical integration", "[clump]") {
  const double r = 0.0038, rho = 1180.0;
  const double fraction = GENERATE(0.0, 0.25, 0.5, 0.75, 1.0);
  const double d = fraction * 2.0 * r;
  const MassProperties exact = TwoSphereUnion(r, d, rho);
  // Numerically, off-centre and tilted, so that the centre and the axes must be found too.
  const double s = std::sqrt(0.5);
  const Vec3 centre{0.001, -0.002, 0.0005}, axis{s, s, 0.0};
  const std::vector<ClumpSphere> spheres{
      {{centre.x - 0.5 * d * axis.x, centre.y - 0.5 * d * axis.y, centre.z}, r},
      {{centre.x + 0.5 * d * axis.x, centre.y + 0.5 * d * axis.y, centre.z}, r}};
  const MassProperties numeric = NumericalUnion(spheres, rho, 1000);
  INFO("d/dmax " << fraction);
  // Design.md's volume formula.
  const double lens = std::numbers::pi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
  CHECK(exact.volume == Approx(2.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r - lens).epsilon(1e-12));
  CHECK(numeric.mass == Approx(exact.mass).epsilon(1e-3));
  CHECK(std::hypot(numeric.centre.x - centre.x, numeric.centre.y - centre.y, numeric.centre.z - centre.z) < 1e-3 * r);
  // Principal moments, sorted: exact (axial, perp, perp); the eigen solver sorts ascending.
  double e[3] = {exact.inertia[0], exact.inertia[1], exact.inertia[2]};
  std::sort(e, e + 3);
  for (int k = 0; k < 3; ++k) CHECK(numeric.inertia[k] == Approx(e[k]).epsilon(1e-3));
  if (fraction == 0.0) CHECK(exact.inertia[0] == Approx(0.4 * exact.mass * r * r).epsilon(1e-12));
  // The kernel's choice for two equal spheres is the closed form, placed and turned.
  const MassProperties used = UnionMassProperties(spheres, rho);
  CHECK(used.mass == Approx(exact.mass).epsilon(1e-14));
  CHECK(used.centre.x == Approx(centre.x).epsilon(1e-12));
}

TEST_CASE("numerical union of three spheres is consistent", "[clump]") {
  // A chain of three touching-ish spheres: symmetric, so the centre is the middle sphere's.
  const double r = 0.002;
  const std::vector<ClumpSphere> chain{{{-0.003, 0, 0}, r}, {{0, 0, 0}, r}, {{0.003, 0, 0}, r}};
  const MassProperties p = NumericalUnion(chain, 1000.0, 600);
  CHECK(std::fabs(p.centre.x) < 1e-3 * r);
  CHECK(p.mass < 3.0 * 1000.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
  CHECK(p.inertia[1] == Approx(p.inertia[2]).epsilon(1e-3));
}
