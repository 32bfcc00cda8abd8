// The batch commands with a scene of its own grain ([repose.grain]): it has no d axis, so `repose
// sweep` runs its seeds as one case group and reports their mean angle, `repose fidelity` maps the
// one group and coarse-grains the grain's own spheres, and a --d beside it is an error naming the
// conflict; an own grain's table3.csv reads back as another such sweep's --compare baseline. Every
// case is a tiny tube stopped a moment after the lift starts.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_repose.h"

#include "common/exit_codes.h"
#include "fidelity/fidelity_plan.h"
#include "scene/scene_file.h"

namespace {

namespace fs = std::filesystem;
using namespace repose::test;

const std::string cReduced =
    " --set repose.scale=0.15 --set repose.cylinder_height=1.0 --set repose.settle_time=0.1 --set simulation.duration=0.25";

const char* const cGrain = "\n[repose.grain]\nspheres = [[-0.002, 0.0, 0.0, 0.0038], [0.002, 0.0, 0.0, 0.003]]\n";

/// The paper's scene with an own grain of two unequal spheres in place of d and sphere_radius.
std::string OwnGrainScene() {
  std::string text(repose::DefaultSceneText());
  for (const char* key : {"\nd = ", "\nsphere_radius = "}) {
    const std::size_t at = text.find(key);
    REQUIRE(at != std::string::npos);
    text.erase(at + 1, text.find('\n', at + 1) - at);
  }
  return text + cGrain;
}

fs::path WriteScene(const fs::path& dir) {
  const fs::path scene = dir / "own_grain.toml";
  WriteText(scene, OwnGrainScene());
  return scene;
}

nlohmann::json ReadJson(const fs::path& path) { return nlohmann::json::parse(ReadText(path)); }

}  // namespace

TEST_CASE("a sweep of a scene of its own grain runs its seeds as one group, and a rerun runs nothing", "[host][sweep][grain]") {
  TempDir dir("own_grain_sweep");
  const fs::path out = dir.path / "out";
  const std::string command = "sweep " + Quote(WriteScene(dir.path)) + " --seeds 1,2 --jobs 2" + cReduced + " --out " + Quote(out);
  const Outcome first = RunRepose(command, dir.path);
  INFO("stdout: " << first.out << "\nstderr: " << first.err);
  REQUIRE(first.exitCode == repose::cExitOk);
  CHECK(first.out.find("0 cases done, 2 to run") != std::string::npos);
  CHECK(first.out.find("own grain, seed 2: alpha ") != std::string::npos);
  CHECK(first.out.find("angle: ") != std::string::npos);

  std::vector<double> angles;
  for (const char* name : {"grain_s1", "grain_s2"}) {
    const nlohmann::json result = ReadJson(out / "cases" / name / "result.json");
    CHECK(result["end"] == "completed");
    angles.push_back(result["alpha_deg"].get<double>());
    // The case runs the scene's grain: no repose.d was set on it.
    CHECK(ReadText(out / "cases" / name / "scene.toml").find("\nd = ") == std::string::npos);
  }
  CHECK_FALSE(fs::exists(out / "cases" / "d0_s1"));

  // table3.csv: a row a seed, d_mm and d_over_dmax empty (the grain has no d).
  const std::string table = ReadText(out / "table3.csv");
  CHECK(LineCount(table) == 3);
  CHECK(table.find("\n,,") != std::string::npos);

  const nlohmann::json fit = ReadJson(out / "fit.json");
  CHECK(fit["case"] == "grain");
  CHECK_FALSE(fit.contains("a2"));
  CHECK(fit["n"] == 2);
  CHECK(fit["mean_deg"].get<double>() == Approx((angles[0] + angles[1]) / 2.0).margin(1e-9));
  CHECK(fit["se_deg"].is_number());
  CHECK(fit["model"].get<std::string>().find("no quadratic") != std::string::npos);

  const std::string report = ReadText(out / "report.md");
  CHECK(report.find("Runs finished: 2 of 2.") != std::string::npos);
  CHECK(report.find("## The angle over the seeds") != std::string::npos);
  CHECK(report.find("Quadratic fit") == std::string::npos);
  CHECK(report.find("| centres (the paper's rule) | 2 |") != std::string::npos);
  CHECK(report.find("--d") == std::string::npos);
  const std::string svg = ReadText(out / "plot.svg");
  CHECK(svg.find("seed by seed") != std::string::npos);
  CHECK(svg.find("</svg>") != std::string::npos);

  const auto stamp = fs::last_write_time(out / "cases" / "grain_s1" / "result.json");
  const Outcome second = RunRepose(command, dir.path);
  INFO("second stdout: " << second.out);
  CHECK(second.exitCode == repose::cExitOk);
  CHECK(second.out.find("2 cases done, 0 to run") != std::string::npos);
  CHECK(fs::last_write_time(out / "cases" / "grain_s1" / "result.json") == stamp);

  // Its table3.csv reads back as another own-grain sweep's baseline: the same runs against
  // themselves differ by nothing (to the table's rounding), in one row for the group.
  const std::string table3 = (out / "table3.csv").string();
  const Outcome compared = RunRepose(command + " --compare " + Quote(table3), dir.path);
  INFO("compare stdout: " << compared.out << "\nstderr: " << compared.err);
  CHECK(compared.exitCode == repose::cExitOk);
  const std::string against = ReadText(out / "report.md");
  CHECK(against.find("## Against another sweep") != std::string::npos);
  CHECK(against.find("| own grain | 2 / 2 |") != std::string::npos);
  INFO(against);  // table3.csv keeps 3 decimals, so the mean read back differs by less than 0.0005
  CHECK((against.find("| +0.000 ± ") != std::string::npos || against.find("| -0.000 ± ") != std::string::npos));
}

TEST_CASE("a --d, a --set repose.d or a table by d beside a scene of its own grain is an error naming the conflict",
          "[host][sweep][fidelity][grain]") {
  TempDir dir("own_grain_d");
  const std::string scene = Quote(WriteScene(dir.path));
  const std::string out = " --out " + Quote(dir.path / "out");
  for (const char* command : {"sweep ", "fidelity "}) {
    const Outcome run = RunRepose(command + scene + " --d 0,7.6" + out, dir.path);
    INFO(command << run.err);
    CHECK(run.exitCode == repose::cExitBadInput);
    CHECK(run.err.find("--d: sets repose.d") != std::string::npos);
    CHECK(run.err.find("[repose.grain]") != std::string::npos);
  }
  // A table of the paper's grain (by d) is no baseline for an own grain, and says so.
  const fs::path byD = dir.path / "by_d.csv";
  WriteText(byD, "d_mm,d_over_dmax,alpha_x_deg,alpha_z_deg,alpha_mean_deg,repetition\n3.8,0.5,20,21,20.5,1\n");
  const Outcome compare = RunRepose("sweep " + scene + " --compare " + Quote(byD) + out, dir.path);
  CHECK(compare.exitCode == repose::cExitBadInput);
  CHECK(compare.err.find("--compare") != std::string::npos);
  CHECK(compare.err.find("a table of the paper's grain by d") != std::string::npos);
  // repose.d is not a key of such a scene: the error names its grain table, not --d.
  for (const char* command : {"sweep ", "fidelity "}) {
    const Outcome run = RunRepose(command + scene + " --set repose.d=0.003" + out, dir.path);
    INFO(command << run.err);
    CHECK(run.exitCode == repose::cExitBadInput);
    CHECK(run.err.find("repose.grain.spheres") != std::string::npos);
    CHECK(run.err.find("use --d") == std::string::npos);
  }
  CHECK_FALSE(fs::exists(dir.path / "out"));
}

TEST_CASE("coarse graining an own grain scales its spheres, offsets and radii alike", "[host][fidelity][grain]") {
  const repose::SceneFile reference = repose::ParseSceneText(OwnGrainScene(), "own_grain.toml");
  const std::vector<repose::FidelityVariant> variants = repose::SingleKnobVariants(reference);
  const auto cg2 = std::find_if(variants.begin(), variants.end(), [](const auto& v) { return v.name == "cg2"; });
  REQUIRE(cg2 != variants.end());
  REQUIRE(cg2->sets.size() == 1);
  CHECK(cg2->sets[0].rfind("repose.grain.spheres=", 0) == 0);
  const repose::SceneFile coarse = repose::ParseSceneText(OwnGrainScene(), "own_grain.toml", cg2->sets);
  REQUIRE(coarse.repose->grainSpheres.size() == 2);
  CHECK(coarse.repose->grainSpheres[0].offset.x == Approx(-0.004));
  CHECK(coarse.repose->grainSpheres[0].radius == Approx(0.0076));
  CHECK(coarse.repose->grainSpheres[1].radius == Approx(0.006));
}

TEST_CASE("a fidelity map of an own grain runs its one group, the coarse variant on scaled spheres", "[host][fidelity][grain]") {
  TempDir dir("own_grain_fidelity");
  const fs::path out = dir.path / "out";
  const std::string args = "fidelity " + Quote(WriteScene(dir.path)) + " --seeds 1 --variants cg2 --no-combine --jobs 2" +
                           cReduced + " --out " + Quote(out);
  const Outcome run = RunRepose(args, dir.path);
  INFO(run.out << run.err);
  REQUIRE(run.exitCode == repose::cExitOk);
  CHECK(ReadText(out / "cases" / "cg2_grain_s1" / "scene.toml").find("0.0076") != std::string::npos);
  CHECK(fs::exists(out / "cases" / "reference_grain_s1" / "result.json"));
  const nlohmann::json json = ReadJson(out / "fidelity.json");
  CHECK(json["own_grain"] == true);
  CHECK(json["d_mm"].empty());
  const std::string report = ReadText(out / "report.md");
  CHECK(report.find("error at the own grain [deg]") != std::string::npos);
  CHECK(report.find("its own grain ([repose.grain]") != std::string::npos);
  const Outcome again = RunRepose(args, dir.path);
  CHECK(again.out.find("2 cases done, 0 to run") != std::string::npos);
}
