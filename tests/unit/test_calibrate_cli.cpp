// `repose calibrate` from the outside, on a small rig (two-sphere grains, a quarter-size tube, 1.4 s):
// a calibration of the static friction with cheap early runs, its files checked against each other
// and the cases' own result.json, a rerun that runs nothing, the iso-angle curve of two
// parameters, and the errors. A test of the machinery, not of the physics: the small rig's angles
// scatter by degrees.

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_repose.h"

#include "common/exit_codes.h"

namespace {

namespace fs = std::filesystem;
using namespace repose::test;


bool Has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// Whether no element of the SVG gives an attribute twice (which makes it malformed XML: a viewer
/// refuses the file).
bool NoRepeatedAttributes(const std::string& svg) {
  const std::regex attribute(R"(([A-Za-z_:][-A-Za-z0-9_:.]*)=")");
  std::size_t at = 0;
  while ((at = svg.find('<', at)) != std::string::npos) {
    const std::size_t end = svg.find('>', at);
    if (end == std::string::npos) return false;
    const std::string tag = svg.substr(at, end - at);
    std::set<std::string> names;
    for (auto it = std::sregex_iterator(tag.begin(), tag.end(), attribute); it != std::sregex_iterator(); ++it) {
      if (!names.insert((*it)[1]).second) return false;
    }
    at = end;
  }
  return true;
}

}  // namespace

TEST_CASE("a small calibration finds a value, writes consistent files, and a rerun runs nothing", "[host][calibrate][rig]") {
  TempDir dir("calibrate");
  const fs::path out = dir.path / "out";
  const std::string args = "calibrate --target 15 --param interactions.0.static_friction --range 0.05,0.6 --seeds 1,2 "
                           "--tolerance 0.5 --max-runs 24 --fidelity dt0.4 --jobs 2" + cSmallRig + " --out " + Quote(out);
  const Outcome first = RunRepose(args, dir.path);
  INFO(first.out << first.err);
  REQUIRE(first.exitCode == repose::cExitOk);
  CHECK(Has(first.out, "calibrate: early runs at dt0.4 (--fidelity dt0.4), 2 seed(s)"));
  CHECK(Has(first.out, "calibrate: interactions.0.static_friction = "));

  const nlohmann::json json = nlohmann::json::parse(ReadText(out / "calibration.json"));
  CHECK(json["status"] == "done");
  const nlohmann::json& answer = json["answer"];
  const double value = answer["value"].get<double>();
  CHECK(value > 0.05);
  CHECK(value < 0.6);
  CHECK(answer["interval_95"][0].get<double>() <= value);
  CHECK(answer["interval_95"][1].get<double>() >= value);
  CHECK(answer["interval_68"][0].get<double>() >= answer["interval_95"][0].get<double>());
  CHECK(answer["own_runs_deg"].size() == 2);  // the answer run at --seeds 1,2
  // Every run is a case of its own, with the case's own angle; cheap runs at dt 0.4 T_R.
  int cheap = 0, full = 0;
  for (const nlohmann::json& run : json["runs"]) {
    const fs::path caseDir = out / "cases" / run["case"].get<std::string>();
    const nlohmann::json result = nlohmann::json::parse(ReadText(caseDir / "result.json"));
    CHECK(result["alpha_deg"].get<double>() == run["alpha_deg"].get<double>());
    const std::string scene = ReadText(caseDir / "scene.toml");
    if (run["fidelity"] == "cheap") {
      ++cheap;
      CHECK(Has(scene, "dt_rayleigh_fraction = 0.4"));
    } else {
      ++full;
      CHECK_FALSE(Has(scene, "dt_rayleigh_fraction = 0.4"));
    }
  }
  CHECK(cheap >= 10);  // the grid: 5 values x 2 seeds
  CHECK(full >= 4);    // a round at the scene's own settings (one run a seed) and the answer's own runs
  CHECK(json["cost"]["cheap_runs"] == cheap);
  CHECK(json["cost"]["full_runs"] == full);
  // The calibrated scene is the scene with the value, ready for `repose run`.
  const std::string calibrated = ReadText(out / "calibrated.toml");
  CHECK(Has(calibrated, "d = 0.0038"));
  CHECK(Has(ReadText(out / "report.md"), "Run it: `repose run --set repose.d=0.0038"));
  CHECK(Has(ReadText(out / "curve.svg"), "</svg>"));
  CHECK(NoRepeatedAttributes(ReadText(out / "curve.svg")));

  const Outcome again = RunRepose(args, dir.path);
  INFO(again.out << again.err);
  REQUIRE(again.exitCode == repose::cExitOk);
  CHECK(Has(again.out, std::to_string(cheap + full) + " cases done, 0 to run"));
  CHECK(nlohmann::json::parse(ReadText(out / "calibration.json"))["answer"]["value"].get<double>() == value);
}

TEST_CASE("two parameters trace the iso-angle curve", "[host][calibrate][rig]") {
  TempDir dir("calibrate_iso");
  const fs::path out = dir.path / "out";
  const Outcome run = RunRepose("calibrate --target 15 --param interactions.0.static_friction --range 0.05,0.6 "
                                "--param interactions.0.rolling_friction --range 0.005,0.05 --iso-points 2 --seeds 1 "
                                "--tolerance 2 --max-runs 10 --fidelity none --jobs 2" + cSmallRig + " --out " + Quote(out),
                                dir.path);
  INFO(run.out << run.err);
  REQUIRE(run.exitCode == repose::cExitOk);
  CHECK(Has(run.out, "calibrate: the 15.00 deg curve has "));
  const nlohmann::json json = nlohmann::json::parse(ReadText(out / "calibration.json"));
  REQUIRE(json["curves"].size() == 2);
  CHECK(json["curves"][0]["secondary"].get<double>() == 0.005);
  CHECK(json["curves"][1]["secondary"].get<double>() == 0.05);
  for (const nlohmann::json& c : json["curves"]) CHECK((c["answer"].is_object() || c["error"].is_string()));
  CHECK(Has(ReadText(out / "iso.svg"), "</svg>"));
  CHECK(NoRepeatedAttributes(ReadText(out / "iso.svg")));
  CHECK(NoRepeatedAttributes(ReadText(out / "curve.svg")));
  CHECK(fs::exists(out / "cases" / "full_interactions.0.static_friction_0.05_interactions.0.rolling_friction_0.005_s1"));
}

TEST_CASE("bad calibration input exits 2 with one line naming it, before any run", "[host][calibrate]") {
  TempDir dir("calibrate_bad");
  const std::string out = " --out " + Quote(dir.path / "out");
  const std::string param = " --param interactions.0.static_friction";
  const Outcome ranges = RunRepose("calibrate --target 15" + param + " --range 0.1" + out, dir.path);
  CHECK(ranges.exitCode == repose::cExitBadInput);
  CHECK(Has(ranges.err, "--range: give LO,HI (two numbers), got \"0.1\""));
  const Outcome order = RunRepose("calibrate --target 15" + param + " --range 0.6,0.1" + out, dir.path);
  CHECK(Has(order.err, "--range: LO must be below HI"));
  const Outcome key = RunRepose("calibrate --target 15 --param interactions.0.static_frict --range 0.1,0.6" + out, dir.path);
  CHECK(key.exitCode == repose::cExitBadInput);
  CHECK(Has(key.err, "static_frict"));
  const Outcome target = RunRepose("calibrate --target 95" + param + " --range 0.1,0.6" + out, dir.path);
  CHECK(Has(target.err, "--target: must be an angle in (0, 90) deg"));
  const Outcome seed = RunRepose("calibrate --target 15" + param + " --range 0.1,0.6 --set simulation.seed=3" + out, dir.path);
  CHECK(Has(seed.err, "use --seeds"));
  const Outcome fidelity = RunRepose("calibrate --target 15" + param + " --range 0.1,0.6 --fidelity G2" + out, dir.path);
  CHECK(Has(fidelity.err, "--fidelity: no variant \"G2\" in the fidelity ladder of this scene"));
  const Outcome count = RunRepose("calibrate --target 15" + param + " --range 0.1,0.6 --range 0.1,0.2" + out, dir.path);
  CHECK(Has(count.err, "--range: give one LO,HI per --param"));
  CHECK_FALSE(fs::exists(dir.path / "out"));
}

TEST_CASE("a target the range cannot reach is an error after the grid, and the files show the curve", "[host][calibrate][rig]") {
  TempDir dir("calibrate_unreachable");
  const fs::path out = dir.path / "out";
  const Outcome run = RunRepose("calibrate --target 60 --param interactions.0.static_friction --range 0.05,0.6 --seeds 1 "
                                "--grid 3 --fidelity none --jobs 2" + cSmallRig + " --out " + Quote(out),
                                dir.path);
  CHECK(run.exitCode == repose::cExitBadInput);
  CHECK(Has(run.err, "the target 60.00 deg lies outside the angles over the range"));
  CHECK(Has(run.err, "widen --range"));
  const nlohmann::json json = nlohmann::json::parse(ReadText(out / "calibration.json"));
  CHECK(json["status"] == "error");
  CHECK(json["curves"][0]["values"].size() == 3);  // the grid's values; an end near the target may have more seeds
  CHECK(Has(ReadText(out / "report.md"), "**No value:**"));
}

TEST_CASE("a coarse-grained cheap level scales the grain's d with its radius, whether d is the parameter or not",
          "[host][calibrate][rig]") {
  TempDir dir("calibrate_coarse");
  const fs::path out = dir.path / "out";
  const Outcome run = RunRepose("calibrate --target 15 --param interactions.0.static_friction --range 0.05,0.6 --seeds 1 "
                                "--grid 3 --max-runs 6 --fidelity cg1.5 --jobs 2" + cSmallRig + " --out " + Quote(out),
                                dir.path);
  INFO(run.out << run.err);
  const fs::path cheap = out / "cases" / "cheap_interactions.0.static_friction_0.05_s1";
  REQUIRE(fs::exists(cheap / "scene.toml"));
  const std::string scene = ReadText(cheap / "scene.toml");
  CHECK(Has(scene, "d = 0.0057"));              // 1.5 x 3.8 mm
  CHECK(Has(scene, "sphere_radius = 0.0057"));  // 1.5 x 3.8 mm
}
