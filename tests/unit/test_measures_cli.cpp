// The repose test's other measurements through the binary, on a small rig: the fill's bulk
// density and height before the lift, the pile's top, footprint and stray share at the end.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_repose.h"

namespace {

namespace fs = std::filesystem;
using namespace repose::test;

const std::string cOneThreadRig = cSmallRig + " --set simulation.threads=1";

}  // namespace

TEST_CASE("a small repose run writes the fill's density and the pile's extent", "[host][measures][rig]") {
  TempDir dir("measures");
  const Outcome outcome = RunRepose("run" + cOneThreadRig + " --out " + Quote(dir.path / "out"), dir.path);
  INFO("stderr: " << outcome.err);
  REQUIRE(outcome.exitCode == 0);
  const nlohmann::json result = nlohmann::json::parse(ReadText(dir.path / "out" / "result.json"));
  for (const char* key : {"bulk_density_kg_m3", "fill_height_m", "fill_mass_kg", "pile_top_height_m",
                          "pile_footprint_diameter_m", "stray_share", "spread_half_time_s"}) {
    INFO("key " << key);
    REQUIRE(result.contains(key));
    REQUIRE(result[key].is_number());
  }
  const nlohmann::json& repose = result["scene"]["repose"];
  const double scale = repose["scale"].get<double>();
  const double tubeDiameter = repose["cylinder_diameter"].get<double>() * scale;
  const double tubeHeight = repose["cylinder_height"].get<double>() * scale;
  const double r = repose["sphere_radius"].get<double>();
  const double grainDensity = result["scene"]["materials"]["grain"]["density"].get<double>();
  const double density = result["bulk_density_kg_m3"].get<double>();
  const double fillHeight = result["fill_height_m"].get<double>();
  const double fillMass = result["fill_mass_kg"].get<double>();
  const double top = result["pile_top_height_m"].get<double>();
  const double footprint = result["pile_footprint_diameter_m"].get<double>();
  INFO("density " << density << " fill height " << fillHeight << " mass " << fillMass << " top " << top
                  << " footprint " << footprint << " strays " << result["stray_share"]);
  // A poured fill of grains of 1180 kg/m^3: looser than the solid, denser than the random start.
  CHECK(grainDensity == 1180.0);
  CHECK(density > 400.0);
  CHECK(density < grainDensity);
  // Every grain sits in the tube before the lift, below its top, and the reading holds together.
  CHECK(fillMass == Approx(repose["total_mass"].get<double>() * scale * scale * scale).epsilon(0.01));
  CHECK(fillHeight > 2.0 * r);
  CHECK(fillHeight < tubeHeight);
  CHECK(density == Approx(fillMass / (3.141592653589793 * 0.25 * tubeDiameter * tubeDiameter * fillHeight)));
  // The pile: lower than the fill was, wider than the tube, never past its own highest sphere top.
  CHECK(top > 0.0);
  CHECK(top < fillHeight);
  CHECK(top <= result["pile_height_m"].get<double>() + r);
  CHECK(footprint > tubeDiameter);
  CHECK(footprint <= 2.0 * result["pile_radius_m"].get<double>() + 2.0 * r);
  // The front: from about the tube's radius at the lift's start to the footprint's edge or past it
  // (strays count in the front, not in the footprint), its half time inside the lift.
  const nlohmann::json& front = result["front_radius_by_time"];
  REQUIRE(front.size() >= 3);
  CHECK(front[0][0].get<double>() == Approx(0.0).margin(1e-4));
  CHECK(front[0][1].get<double>() == Approx(0.5 * tubeDiameter).epsilon(0.15));
  CHECK(front.back()[1].get<double>() >= 0.45 * footprint);
  const double half = result["spread_half_time_s"].get<double>();
  CHECK(half > 0.0);
  CHECK(half < front.back()[0].get<double>());
  // The stray share is the angle's own excluded grains over all grains.
  CHECK(result["stray_share"].get<double>() ==
        Approx(result["excluded_grains"].get<double>() / result["grains"].get<double>()));
}
