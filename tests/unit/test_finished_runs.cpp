// Finished runs a batch takes instead of running a case again (batch/finished_runs.h): which runs
// may stand for another, what adopting one copies, and a sweep that takes a finished run of another
// sweep's directory and runs nothing.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_repose.h"

#include "batch/finished_runs.h"
#include "common/exit_codes.h"
#include "common/input_error.h"
#include "dem/physics_version.h"

namespace {

namespace fs = std::filesystem;
using namespace repose::test;

/// A run directory by hand: scene.toml and a result.json with the given end, build and version.
void FakeRun(const fs::path& dir, const std::string& scene, const std::string& end, const std::string& build,
             std::optional<int> physics) {
  fs::create_directories(dir);
  WriteText(dir / "scene.toml", scene);
  nlohmann::json result{{"end", end}, {"build", build}, {"alpha_deg", 12.5}};
  if (physics) result["physics_version"] = *physics;
  WriteText(dir / "result.json", result.dump());
}

const std::string cDeterministic = "simd=avx2 deterministic=on fp-contract=off";

}  // namespace

TEST_CASE("only a completed run of a deterministic build of this physics stands for another", "[host][batch]") {
  TempDir dir("finished_runs");
  const fs::path runs = dir.path / "runs";
  FakeRun(runs / "a", "scene A\n", "completed", cDeterministic, dem::cPhysicsVersion);
  FakeRun(runs / "nested" / "deeper" / "b", "scene B\n", "completed", cDeterministic, std::nullopt);  // before the stamp
  FakeRun(runs / "c", "scene C\n", "completed", cDeterministic, dem::cPhysicsVersion + 1);
  FakeRun(runs / "d", "scene D\n", "failed", cDeterministic, dem::cPhysicsVersion);
  FakeRun(runs / "e", "scene E\n", "completed", "simd=avx2 deterministic=off fp-contract=fast", dem::cPhysicsVersion);
  fs::create_directories(runs / "f");
  WriteText(runs / "f" / "scene.toml", "scene F\n");  // no result.json: stopped part way

  const repose::FinishedRuns index({runs});
  CHECK(index.Size() == 2);
  CHECK(index.Find("scene A\n") == runs / "a");
  CHECK(index.Find("scene B\n") == runs / "nested" / "deeper" / "b");
  CHECK_FALSE(index.Find("scene A"));  // byte for byte: the newline counts
  for (const char* other : {"scene C\n", "scene D\n", "scene E\n", "scene F\n"}) {
    INFO(other);
    CHECK_FALSE(index.Find(other));
  }
  CHECK_THROWS_WITH(repose::FinishedRuns({dir.path / "missing"}), Catch::Contains("--reuse") && Catch::Contains("missing"));
}

TEST_CASE("adopting a finished run copies its files, not its checkpoint, and says where from", "[host][batch]") {
  TempDir dir("adopt");
  const fs::path from = dir.path / "old" / "cases" / "d0_s1";
  FakeRun(from, "scene A\n", "completed", cDeterministic, dem::cPhysicsVersion);
  WriteText(from / "pile.svg", "<svg/>");
  WriteText(from / "checkpoint.bin", "stale");
  const fs::path caseDir = dir.path / "new" / "cases" / "x_s1";
  fs::create_directories(caseDir);
  WriteText(caseDir / "checkpoint.bin", "a stopped attempt of its own");

  repose::AdoptFinishedRun(from, caseDir);
  CHECK(ReadText(caseDir / "result.json") == ReadText(from / "result.json"));
  CHECK(ReadText(caseDir / "scene.toml") == "scene A\n");
  CHECK(ReadText(caseDir / "pile.svg") == "<svg/>");
  CHECK_FALSE(fs::exists(caseDir / "checkpoint.bin"));
  const std::optional<std::string> source = repose::ReusedFrom(caseDir);
  REQUIRE(source);
  CHECK(*source == "../../../old/cases/d0_s1");  // relative: a committed batch names it wherever it is cloned
  CHECK(fs::equivalent(caseDir / *source, from));
  CHECK_FALSE(repose::ReusedFrom(from));
}

TEST_CASE("a sweep takes a finished run of the same scene from --reuse and runs nothing", "[host][batch][rig]") {
  TempDir dir("reuse_sweep");
  const std::string sets = " --set repose.scale=0.15 --set repose.cylinder_height=1.0 --set repose.settle_time=0.1 "
                           "--set simulation.duration=0.25";
  const Outcome first = RunRepose("sweep --d 0 --seeds 1 --jobs 1" + sets + " --out " + Quote(dir.path / "a"), dir.path);
  INFO("first: " << first.out << first.err);
  REQUIRE(first.exitCode == repose::cExitOk);

  // Seeds 1 and 2: seed 1 is the first sweep's run, seed 2 must run.
  const Outcome second = RunRepose("sweep --d 0 --seeds 1,2 --jobs 1" + sets + " --reuse " + Quote(dir.path / "a") +
                                       " --out " + Quote(dir.path / "b"),
                                   dir.path);
  INFO("second: " << second.out << second.err);
  REQUIRE(second.exitCode == repose::cExitOk);
  CHECK(second.out.find("1 case taken from finished runs of the same scene") != std::string::npos);
  CHECK(second.out.find("1 case done, 1 to run") != std::string::npos);
  CHECK(second.out.find("(1 run now)") != std::string::npos);
  const fs::path taken = dir.path / "b" / "cases" / "d0_s1";
  CHECK(ReadText(taken / "result.json") == ReadText(dir.path / "a" / "cases" / "d0_s1" / "result.json"));
  CHECK(repose::ReusedFrom(taken).value_or("") == "../../../a/cases/d0_s1");
  CHECK_FALSE(repose::ReusedFrom(dir.path / "b" / "cases" / "d0_s2"));
  const nlohmann::json ran = nlohmann::json::parse(ReadText(dir.path / "b" / "cases" / "d0_s2" / "result.json"));
  CHECK(ran["physics_version"] == dem::cPhysicsVersion);

  // A scene that differs in any key is another run.
  const Outcome third = RunRepose("sweep --d 0 --seeds 1 --jobs 1" + sets + " --set simulation.duration=0.26 --reuse " +
                                      Quote(dir.path / "a") + " --out " + Quote(dir.path / "c"),
                                  dir.path);
  INFO("third: " << third.out << third.err);
  REQUIRE(third.exitCode == repose::cExitOk);
  CHECK(third.out.find("taken from finished runs") == std::string::npos);
  CHECK(third.out.find("(1 run now)") != std::string::npos);
}
