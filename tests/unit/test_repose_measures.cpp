// The fill's bulk density and height, the pile's top height and footprint, on synthetic grains
// whose values are known by construction.
#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdint>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "repose/repose_angle.h"
#include "repose/repose_measures.h"

using namespace repose;

namespace {

constexpr double cPi = std::numbers::pi;

/// A simple cubic lattice of touching spheres (radius r, one grain each, mass m) in a tube of
/// radius R on the floor: every lattice column whose sphere fits inside the tube, `layers` high.
struct Lattice {
  std::vector<PileSphere> spheres;
  std::vector<GrainMass> grains;
};

Lattice CubicFill(double r, double m, double tubeRadius, int layers) {
  Lattice out;
  const int n = static_cast<int>(tubeRadius / (2.0 * r)) + 1;
  for (int k = 0; k < layers; ++k)
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const double x = 2.0 * r * i, z = 2.0 * r * j, y = r + 2.0 * r * k;
        if (std::hypot(x, z) > tubeRadius - r) continue;
        out.spheres.push_back({x, y, z, r, static_cast<std::int64_t>(out.grains.size())});
        out.grains.push_back({x, y, z, m});
      }
  return out;
}

/// A cone of touching-ish spheres (radius r) standing on the floor: layers 1.8 r apart from
/// y = r, each a centre sphere and rings 1.8 r apart out to (apex - y) / tan(alpha).
std::vector<PileSphere> FloorCone(double alphaDeg, double apex, double r) {
  std::vector<PileSphere> spheres;
  const double slope = std::tan(alphaDeg * cPi / 180.0);
  const double step = 1.8 * r;
  std::int64_t grain = 0;
  for (double y = r; y <= apex + 1e-12; y += step) {
    const double outer = (apex - y) / slope;
    spheres.push_back({0.0, y, 0.0, r, grain++});
    for (double rho = step; rho <= outer + 1e-12; rho += step) {
      const int around = std::max(6, static_cast<int>(std::ceil(2.0 * cPi * rho / step)));
      for (int k = 0; k < around; ++k) {
        const double phi = 2.0 * cPi * k / around;
        spheres.push_back({rho * std::cos(phi), y, rho * std::sin(phi), r, grain++});
      }
    }
  }
  return spheres;
}

std::int64_t Grains(const std::vector<PileSphere>& s) { return s.empty() ? 0 : s.back().grain + 1; }

PileReading Extent(const std::vector<PileSphere>& spheres) {
  std::vector<std::uint8_t> inPile;
  MeasurePileAngles(spheres, Grains(spheres), 0.1, nullptr, &inPile);
  return MeasurePileExtent(spheres, inPile);
}

}  // namespace

TEST_CASE("a cubic lattice fill reads its height and the lattice's density", "[host][measures]") {
  const double r = 0.002, rho = 1180.0, m = rho * 4.0 / 3.0 * cPi * r * r * r;
  const double tubeRadius = 40.0 * r;
  const int layers = GENERATE(3, 10);
  const Lattice fill = CubicFill(r, m, tubeRadius, layers);
  const FillReading f = MeasureFill(fill.spheres, fill.grains, tubeRadius, 1.0);
  // Every grain is inside; the top of the top layer is 2 r x layers in every cell.
  CHECK(f.grains == static_cast<std::int64_t>(fill.grains.size()));
  CHECK(f.massKg == Approx(m * static_cast<double>(fill.grains.size())));
  CHECK(f.heightM == Approx(2.0 * r * layers).epsilon(1e-12));
  // Cells of 4 r over the disc of 0.8 R = 32 r: pi 32^2 / 16 = 201 of them, and the part-cells
  // the disc's rim cuts (about 50, half of whose area is outside).
  CHECK(f.cells >= 190);
  CHECK(f.cells <= 260);
  // Simple cubic packing is pi/6 solid; the columns stop one radius short of the wall.
  const double expected = rho * cPi / 6.0 * std::pow(1.0 - r / tubeRadius, 2);
  CHECK(f.bulkDensity == Approx(expected).epsilon(0.02));
  CHECK(f.bulkDensity == Approx(f.massKg / (cPi * tubeRadius * tubeRadius * f.heightM)));
}

TEST_CASE("the fill height is the surface over the inner disc, the mass only what is in the tube", "[host][measures]") {
  const double r = 0.002, m = 1.0e-4, tubeRadius = 30.0 * r;
  Lattice fill = CubicFill(r, m, tubeRadius, 4);
  const FillReading plain = MeasureFill(fill.spheres, fill.grains, tubeRadius, 1.0);
  REQUIRE(plain.heightM == Approx(8.0 * r));
  // A grain heaped at the wall (outside 0.8 R) changes the mass but not the height.
  const auto add = [&](double x, double y, double z) {
    fill.spheres.push_back({x, y, z, r, static_cast<std::int64_t>(fill.grains.size())});
    fill.grains.push_back({x, y, z, m});
  };
  add(0.9 * tubeRadius, 9.0 * r, 0.0);
  const FillReading wall = MeasureFill(fill.spheres, fill.grains, tubeRadius, 1.0);
  CHECK(wall.massKg == Approx(plain.massKg + m));
  CHECK(wall.heightM == Approx(plain.heightM).epsilon(1e-12));
  // Grains outside the tube or above its top count for nothing.
  add(1.2 * tubeRadius, r, 0.0);
  add(0.0, 2.0, 0.0);
  const FillReading outside = MeasureFill(fill.spheres, fill.grains, tubeRadius, 1.0);
  CHECK(outside.massKg == Approx(wall.massKg));
  CHECK(outside.heightM == Approx(plain.heightM).epsilon(1e-12));
  // One grain on top at the axis raises its cell by 2 r: the mean by 2 r / cells.
  add(0.0, 9.0 * r, 0.0);
  const FillReading bump = MeasureFill(fill.spheres, fill.grains, tubeRadius, 1.0);
  CHECK(bump.heightM == Approx(plain.heightM + 2.0 * r / static_cast<double>(plain.cells)).epsilon(1e-12));
  CHECK(bump.bulkDensity < wall.bulkDensity);
}

TEST_CASE("a cone's top height and footprint come out of its construction", "[host][measures]") {
  const double alpha = GENERATE(15.0, 30.0);
  const double r = 0.002, apex = 0.04, step = 1.8 * r;
  const std::vector<PileSphere> cone = FloorCone(alpha, apex, r);
  const PileReading p = Extent(cone);
  // The highest grains near the axis: the apex sphere and the first ring of the layer below it
  // (or the apex layer's own ring), whichever are highest; from the construction:
  std::vector<double> tops;
  for (const PileSphere& s : cone)
    if (std::hypot(s.x, s.z) <= 4.0 * r) tops.push_back(s.y + r);
  std::sort(tops.begin(), tops.end(), std::greater<>());
  const double expectedTop = (tops[0] + tops[1] + tops[2]) / 3.0;
  CHECK(p.topGrains == 3);
  CHECK(p.topHeightM == Approx(expectedTop).epsilon(1e-12));
  CHECK(p.topHeightM <= tops[0]);
  CHECK(p.topHeightM > tops[0] - 2.0 * step);
  // The bottom layer's rings reach K step; their centres cover the disc to (K + 1/2) step, and
  // the grains' edge lies r further out. The 90% quantile falls on a ring, so the reading of the
  // radius is off by at most half a ring over sqrt(0.9); without the sqrt(0.9) it would read
  // 2.5 rings short at 15 deg, and the 90% quantile of all the pile's grains a fifth short.
  const double outer = (apex - r) / std::tan(alpha * cPi / 180.0);
  const double reach = std::floor(outer / step + 1e-9) * step;
  const double edge = reach + 0.5 * step + r;
  INFO("alpha " << alpha << ": footprint " << p.footprintDiameterM << ", expected about " << 2.0 * edge);
  CHECK(0.5 * p.footprintDiameterM == Approx(edge).margin(0.5 * step / std::sqrt(0.9) + 1e-9));
  CHECK(p.bottomSpheres > 50);
  CHECK(p.centreX == Approx(0.0).margin(1e-9));
  CHECK(p.centreZ == Approx(0.0).margin(1e-9));
}

TEST_CASE("a pile's thin toe and its strays leave the footprint and the top alone", "[host][measures]") {
  const double r = 0.002, apex = 0.04, step = 1.8 * r;
  std::vector<PileSphere> cone = FloorCone(20.0, apex, r);
  const PileReading plain = Extent(cone);
  double reach = 0.0;
  for (const PileSphere& s : cone) reach = std::max(reach, std::hypot(s.x, s.z));
  // A toe: a chain of 6 grains on the floor from the base outward, each touching the last.
  std::int64_t grain = Grains(cone);
  for (int k = 1; k <= 6; ++k) cone.push_back({reach + 2.0 * r * k, r, 0.0, r, grain++});
  // A stray: far off, high above the floor, not linked to the pile.
  cone.push_back({0.0, apex + 20.0 * r, 0.0, r, grain++});
  std::vector<std::uint8_t> inPile;
  const PileAngles a = MeasurePileAngles(cone, Grains(cone), 0.1, nullptr, &inPile);
  REQUIRE(a.excludedGrains == 1);
  // The smallest circle grows with the toe by about half its length; the footprint barely moves.
  CHECK(a.footprintRadius > reach + 5.0 * r);
  const PileReading toe = MeasurePileExtent(cone, inPile);
  CHECK(toe.footprintDiameterM == Approx(plain.footprintDiameterM).margin(step));
  CHECK(toe.topHeightM == Approx(plain.topHeightM).margin(0.5 * r));
}
