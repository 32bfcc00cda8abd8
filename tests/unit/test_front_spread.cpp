// The front's spread while the tube lifts (repose/front_spread.h), on floor layers and fronts
// whose radius and half time are known by construction.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "repose/front_spread.h"

using namespace repose;

namespace {

constexpr double cPi = std::numbers::pi;

/// Spheres of radius r on the floor spread evenly over a disc of radius `disc` about the axis (a
/// sunflower lattice: equal area per centre), `n` of them, at height `y`.
std::vector<PileSphere> FloorDisc(double disc, double r, int n, double y) {
  std::vector<PileSphere> spheres;
  const double golden = cPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double rho = disc * std::sqrt((k + 0.5) / n), phi = golden * k;
    spheres.push_back({rho * std::cos(phi), y, rho * std::sin(phi), r, k});
  }
  return spheres;
}

}  // namespace

TEST_CASE("the front radius reads the disc the floor layer covers, out to the spheres' edge", "[host][measures]") {
  const double r = 0.0038;
  for (const double disc : {0.1, 0.25}) {
    INFO("disc " << disc);
    const std::vector<PileSphere> layer = FloorDisc(disc, r, 4000, r);
    // An even disc's 90% quantile radius is sqrt(0.9) of its radius: the reading gives it back
    // to the lattice's granularity, plus one sphere radius.
    CHECK(FrontRadius(layer) == Approx(disc + r).epsilon(2e-3));
  }
  // Spheres above the floor layer (a column still in the tube, grains in flight) do not count.
  std::vector<PileSphere> both = FloorDisc(0.25, r, 4000, r);
  for (const PileSphere& s : FloorDisc(0.05, r, 4000, 10.0 * r)) both.push_back(s);
  CHECK(FrontRadius(both) == Approx(0.25 + r).epsilon(2e-3));
  CHECK(FrontRadius(FloorDisc(0.05, r, 10, 1.6 * r)) == 0.0);
}

TEST_CASE("the half time is where the front first passes halfway, linear between samples", "[host][measures]") {
  // R_f(t) = 0.1 + 0.2 (1 - exp(-t / 0.4)) reaches halfway at t = 0.4 ln 2 when its end is 0.3; sampled
  // every 0.05 s to 3 s, the linear reading is good to the curve's bend over one interval.
  std::vector<FrontSample> samples;
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.05 * k;
    samples.push_back({t, 0.1 + 0.2 * (1.0 - std::exp(-t / 0.4))});
  }
  const double end = samples.back().radiusM, halfway = 0.1 + 0.5 * (end - 0.1);
  const std::optional<double> half = SpreadHalfTime(samples);
  REQUIRE(half);
  CHECK(*half == Approx(-0.4 * std::log(1.0 - (halfway - 0.1) / 0.2)).margin(3e-3));
  // On a front that moves at constant speed the linear reading is exact.
  const std::vector<FrontSample> steady{{0.0, 0.1}, {0.5, 0.2}, {1.0, 0.3}, {1.5, 0.4}};
  CHECK(*SpreadHalfTime(steady) == Approx(0.75));
  // The first crossing counts, not a later one after the front fell back.
  const std::vector<FrontSample> back{{0.0, 0.1}, {0.5, 0.35}, {1.0, 0.2}, {1.5, 0.3}};
  CHECK(*SpreadHalfTime(back) == Approx(0.5 * (0.2 - 0.1) / 0.25));
  // No reading without an advance or with one sample.
  CHECK_FALSE(SpreadHalfTime({{0.0, 0.2}, {1.0, 0.2}}));
  CHECK_FALSE(SpreadHalfTime({{0.0, 0.2}}));
}
