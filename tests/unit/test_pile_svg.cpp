// pile.svg from a synthetic pile: a cone of spheres and one far stray, drawn with both panels, the
// rule's lines and the fitted line with their angles.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "report/pile_svg.h"
#include "repose/repose_angle.h"

using namespace repose;

namespace {

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("pile.svg draws the profile, the footprint, the rule's lines and the fitted line", "[host][pile]") {
  // A cone of touching spheres 20 mm high and 60 mm wide, and one stray 0.5 m away.
  const double r = 0.002;
  std::vector<PileSphere> spheres;
  std::int64_t grain = 0;
  for (double x = -0.06; x <= 0.06; x += 2 * r) {
    for (double z = -0.06; z <= 0.06; z += 2 * r) {
      const double rho = std::hypot(x, z);
      if (rho > 0.06) continue;
      for (double y = r; y <= 0.02 * (1.0 - rho / 0.06) + r; y += 2 * r) spheres.push_back({x, y, z, r, grain++});
    }
  }
  spheres.push_back({0.5, r, 0.0, r, grain++});
  std::vector<std::uint8_t> inPile;
  const PileAngles a = MeasurePileAngles(spheres, grain, 0.1, nullptr, &inPile);
  REQUIRE(inPile.size() == spheres.size());
  CHECK(inPile.back() == 0);
  CHECK(a.excludedGrains == 1);
  REQUIRE(a.fitRings >= 3);
  CHECK(a.fitSlope < 0.0);
  CHECK(a.fitIntercept > 0.0);

  const std::string svg = PileSvgText(spheres, inPile, a, "a cone & a stray");
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("a cone &amp; a stray") != std::string::npos);
  CHECK(svg.find(">Side profile</text>") != std::string::npos);
  CHECK(svg.find(">Top view</text>") != std::string::npos);
  CHECK(svg.find("#c0392b\" stroke-width=\"2\" stroke-dasharray") != std::string::npos);  // alpha_z's line
  CHECK(svg.find("fitted surface line") != std::string::npos);
  CHECK(svg.find("1 strays (grey)") != std::string::npos);
  CHECK(svg.find("spheres beyond this panel") != std::string::npos);  // the stray is off both panels
  CHECK(Count(svg, "<circle") > 10);
  CHECK(Count(svg, "<circle") < spheres.size() * 2 + 2);  // hidden spheres are left out
}
