// A finished run's scene read back as a calibration's point (calibrate_params.h): the parse that
// the one-parameter and the joint calibration share for --reuse.

#include <catch2/catch.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/calibrate_params.h"

namespace {

const char* const cScene = R"(
[simulation]
seed = 4

[[interactions]]
rolling_friction = 0.01
static_friction = 0.2
)";

}  // namespace

TEST_CASE("ReadReusedPoint reads each parameter's value and the seed", "[calibrate]") {
  const std::vector<repose::CalibrateParam> params{{"interactions.0.rolling_friction", 0.002, 0.05},
                                                    {"interactions.0.static_friction", 0.05, 0.6}};
  const std::optional<repose::ReusedPoint> point = repose::ReadReusedPoint(cScene, params);
  REQUIRE(point);
  REQUIRE(point->values.size() == 2);
  CHECK(point->values[0] == 0.01);
  CHECK(point->values[1] == 0.2);
  CHECK(point->seed == 4);
}

TEST_CASE("ReadReusedPoint takes no scene that no run of the calibration has", "[calibrate]") {
  const repose::CalibrateParam rolling{"interactions.0.rolling_friction", 0.002, 0.05};
  CHECK_FALSE(repose::ReadReusedPoint("not = [toml", {rolling}));
  CHECK_FALSE(repose::ReadReusedPoint(cScene, {{"interactions.0.rolling_friction", 0.02, 0.05}}));  // outside the range
  CHECK_FALSE(repose::ReadReusedPoint(cScene, {{"repose.d", 0.001, 0.01}}));                        // no such key
  CHECK_FALSE(repose::ReadReusedPoint("[[interactions]]\nrolling_friction = 0.01\n", {rolling}));    // no seed
  CHECK_FALSE(repose::ReadReusedPoint("[simulation]\nseed = -1\n[[interactions]]\nrolling_friction = 0.01\n", {rolling}));
}

TEST_CASE("a size distribution's keys are parameters of an own-grain scene; the absent d is not", "[calibrate][grain]") {
  repose::CalibrateOptions options;
  // DEM_TEST_DATA_DIR is <source>/tests/data (which need not exist): go up lexically.
  options.scenePath =
      (std::filesystem::path(DEM_TEST_DATA_DIR).parent_path().parent_path() / "host" / "scenes" / "wheat_repose.toml").string();
  options.overrides = {"repose.size.distribution=lognormal", "repose.size.spread=0.1"};
  options.params = {{"repose.size.spread", 0.05, 0.3}, {"repose.size.median", 0.8, 1.2}};
  CHECK_NOTHROW(repose::CheckParamKeys(options));
  options.params = {{"repose.d", 0.001, 0.005}};
  CHECK_THROWS_WITH(repose::CheckParamKeys(options), Catch::Contains("repose.d"));
}
