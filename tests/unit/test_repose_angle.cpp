// The angle code on synthetic piles of known shape, with and without strays.
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "repose/repose_angle.h"

using namespace repose;

namespace {

/// A cone of spheres (radius r) with surface slope `alphaDeg`, apex centre at height `apex`, centred
/// at (cx, cz): rings of touching spheres on the surface and filling the inside, one grain each.
std::vector<PileSphere> Cone(double alphaDeg, double apex, double r, double cx, double cz) {
  std::vector<PileSphere> spheres;
  const double slope = std::tan(alphaDeg * std::numbers::pi / 180.0);
  std::int64_t grain = 0;
  for (double y = apex; y >= r - 1e-12; y -= 1.8 * r) {
    const double outer = (apex - y) / slope;  // surface radius at this height
    spheres.push_back({cx, y, cz, r, grain++});
    for (double rho = 1.8 * r; rho <= outer + 1e-12; rho += 1.8 * r) {
      const int around = std::max(6, static_cast<int>(std::ceil(2.0 * std::numbers::pi * rho / (1.8 * r))));
      for (int k = 0; k < around; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / around;
        spheres.push_back({cx + rho * std::cos(phi), y, cz + rho * std::sin(phi), r, grain++});
      }
    }
  }
  return spheres;
}

std::int64_t Grains(const std::vector<PileSphere>& s) { return s.empty() ? 0 : s.back().grain + 1; }

}  // namespace

TEST_CASE("a cone of known angle gives that angle", "[host][angle]") {
  const double alpha = GENERATE(8.0, 20.0, 30.0);
  const double r = 0.002;
  const auto spheres = Cone(alpha, 0.03, r, 0.05, -0.03);
  const PileAngles a = MeasurePileAngles(spheres, Grains(spheres), 0.1);
  INFO("alpha " << alpha << ": x " << a.alphaXDeg << " z " << a.alphaZDeg << " fit " << a.alphaFitDeg);
  CHECK(a.excludedGrains == 0);
  CHECK(a.x0 == Approx(0.05).margin(1e-9));
  CHECK(a.z0 == Approx(-0.03).margin(1e-9));
  // The max-coordinate rule measures atan(apex height / footprint radius) of the centres exactly.
  double baseRadius = 0.0;
  for (const auto& s : spheres) baseRadius = std::max(baseRadius, std::hypot(s.x - 0.05, s.z + 0.03));
  const double expected = std::atan(0.03 / baseRadius) * 180.0 / std::numbers::pi;
  CHECK(a.yMax == Approx(0.03));
  CHECK(a.xMax == Approx(baseRadius).epsilon(1e-9));
  CHECK(a.alphaXDeg == Approx(expected).epsilon(1e-9));
  CHECK(a.alphaZDeg == Approx(expected).epsilon(1e-3));  // ring points need not sit on the z axis
  // The fitted surface line recovers the cone's own slope.
  CHECK(a.fitRings >= 3);
  CHECK(a.alphaFitDeg == Approx(alpha).margin(0.6));
  // The other readings: to the top of the highest sphere, and from centres of mass (each sphere
  // its own grain here, so the same as alpha; a grain's centre below its spheres lowers it).
  const double top = 0.5 * (std::atan2(0.03 + r, a.xMax) + std::atan2(0.03 + r, a.zMax)) * 180.0 / std::numbers::pi;
  CHECK(a.alphaTopDeg == Approx(top).epsilon(1e-12));
  CHECK(a.alphaTopDeg > a.alphaDeg);
  CHECK(a.alphaComDeg == 0.0);
  std::vector<GrainCentre> centres;
  for (const auto& s : spheres) centres.push_back({s.x, s.y, s.z});
  CHECK(MeasurePileAngles(spheres, Grains(spheres), 0.1, &centres).alphaComDeg == Approx(a.alphaDeg).epsilon(1e-12));
  for (GrainCentre& c : centres) c.y -= 0.005;
  CHECK(MeasurePileAngles(spheres, Grains(spheres), 0.1, &centres).alphaComDeg < a.alphaDeg);
}

TEST_CASE("strays far from the pile are counted and left out", "[host][angle]") {
  const double r = 0.002;
  auto spheres = Cone(20.0, 0.03, r, 0.0, 0.0);
  const PileAngles clean = MeasurePileAngles(spheres, Grains(spheres), 0.1);
  std::int64_t grain = Grains(spheres);
  // Five lone grains rolled far out, and a pair of touching grains further still.
  for (int k = 0; k < 5; ++k) spheres.push_back({0.3 + 0.05 * k, r, 0.1 * k, r, grain++});
  spheres.push_back({-0.6, r, 0.0, r, grain++});
  spheres.push_back({-0.6 + 2.0 * r, r, 0.0, r, grain++});
  const PileAngles withStrays = MeasurePileAngles(spheres, grain, 0.1);
  CHECK(withStrays.excludedGrains == 7);
  CHECK(withStrays.alphaDeg == Approx(clean.alphaDeg).epsilon(1e-12));
  // With no exclusion at all (a huge gap links everything) the strays flatten the angle.
  const PileAngles linked = MeasurePileAngles(spheres, grain, 1000.0);
  CHECK(linked.excludedGrains == 0);
  CHECK(linked.alphaDeg < 0.5 * clean.alphaDeg);
}

TEST_CASE("a gap just outside the rule splits a grain from the pile", "[host][angle]") {
  const double r = 0.001;
  // Two grains, surface gap 0.09 r (linked) or 0.11 r (not) at gapRatio 0.1.
  for (double gap : {0.09, 0.11}) {
    std::vector<PileSphere> s{{0, r, 0, r, 0}, {2 * r + gap * r, r, 0, r, 1}};
    const PileAngles a = MeasurePileAngles(s, 2, 0.1);
    CHECK(a.excludedGrains == (gap < 0.1 ? 0 : 1));
  }
}
