// `repose pile`: the reader of a LIGGGHTS text dump takes the last snapshot, finds its columns by
// name, numbers multisphere bodies by their mol ids, and names the file and line of bad input.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.h"
#include "pile/dump_pile.h"

using namespace repose;

namespace {

std::string WriteDump(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("a LIGGGHTS dump's last snapshot gives the spheres and grains", "[host]") {
  const std::string path = WriteDump("repose_test_dump.txt",
                                     "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y z radius\n"
                                     "1 9 9 9 0.001\n"
                                     "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n3\nITEM: ATOMS id mol radius x y z\n"
                                     "4 7 0.0038 0.01 0.02 0.03\n5 7 0.0038 0.011 0.02 0.03\n6 2 0.0038 -0.01 0.004 0.0\n");
  std::int64_t grains = 0;
  const std::vector<PileSphere> spheres = ReadDumpSpheres(path, grains);
  REQUIRE(spheres.size() == 3);
  CHECK(grains == 2);
  CHECK(spheres[0].x == 0.01);
  CHECK(spheres[0].y == 0.02);
  CHECK(spheres[0].z == 0.03);
  CHECK(spheres[0].radius == 0.0038);
  CHECK(spheres[0].grain == spheres[1].grain);
  CHECK(spheres[2].grain != spheres[0].grain);
  std::filesystem::remove(path);
}

TEST_CASE("a dump without the columns or with a short row is an error naming file and line", "[host]") {
  const std::string noRadius = WriteDump("repose_test_dump_bad1.txt", "ITEM: ATOMS id x y z\n1 0 0 0\n");
  std::int64_t grains = 0;
  CHECK_THROWS_WITH(ReadDumpSpheres(noRadius, grains),
                    Catch::Contains("repose_test_dump_bad1.txt:1: the ATOMS columns must include x, y, z and radius"));
  const std::string shortRow = WriteDump("repose_test_dump_bad2.txt", "ITEM: ATOMS id x y z radius\n1 0 0 0 0.1\n2 0 0\n");
  CHECK_THROWS_WITH(ReadDumpSpheres(shortRow, grains), Catch::Contains("repose_test_dump_bad2.txt:3: expected 5 numbers, got 3"));
  CHECK_THROWS_AS(ReadDumpSpheres("/nonexistent/dump.txt", grains), InputError);
  std::filesystem::remove(noRadius);
  std::filesystem::remove(shortRow);
}
