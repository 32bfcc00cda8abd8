// The coverage tables' text of a Wilson interval (stats/proportion.h).

#include <catch2/catch.hpp>

#include "stats/proportion.h"

TEST_CASE("WilsonPercentText95 prints the interval in percent with one decimal", "[stats]") {
  CHECK(repose::WilsonPercentText95(95, 100) == "88.8-97.8");
  CHECK(repose::WilsonPercentText95(0, 0) == "0.0-100.0");
}
