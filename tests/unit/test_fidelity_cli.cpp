// `repose fidelity` from the outside: a reduced map through the binary (a tiny tube, two variants,
// one d, two seeds), its four files checked against each other and against the cases' own
// result.json, a rerun that runs nothing, and the combination stage. A test of the machinery and
// of its accounting, not of the physics.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_repose.h"

#include "common/exit_codes.h"

namespace {

namespace fs = std::filesystem;
using namespace repose::test;

const std::string cReduced =
    " --set repose.scale=0.15 --set repose.cylinder_height=1.0 --set repose.settle_time=0.1 --set simulation.duration=0.25";

std::vector<std::vector<std::string>> CsvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::size_t begin = 0;
    while (true) {
      const std::size_t comma = line.find(',', begin);
      fields.push_back(line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    rows.push_back(fields);
  }
  return rows;
}

}  // namespace

TEST_CASE("a reduced fidelity map writes consistent files, and a rerun runs nothing", "[host][fidelity]") {
  TempDir dir("fidelity");
  const fs::path out = dir.path / "out";
  const std::string args = "fidelity --d 0 --seeds 1,2 --variants G1e6,dt0.4 --no-combine --jobs 2" + cReduced +
                           " --out " + Quote(out);
  const Outcome first = RunRepose(args, dir.path);
  INFO(first.out << first.err);
  REQUIRE(first.exitCode == repose::cExitOk);
  CHECK(first.out.find("6 cases (3 variants x 1 d x 2 seeds)") != std::string::npos);
  CHECK(first.out.find("6 of 6 cases done (6 run now), 0 failed") != std::string::npos);
  CHECK(first.out.find("pick:  ") != std::string::npos);

  // fidelity.csv: one row per run, each the case's own result.
  const auto rows = CsvRows(ReadText(out / "fidelity.csv"));
  REQUIRE(rows.size() == 7);
  REQUIRE(rows[0].size() == 21);
  CHECK(rows[0][0] == "variant");
  CHECK(rows[0][15] == "bulk_density_kg_m3");
  CHECK(rows[0][20] == "stray_share");
  std::map<std::string, double> sphereSteps;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::string name = rows[r][0] + "_d0_s" + rows[r][4];
    const nlohmann::json result = nlohmann::json::parse(ReadText(out / "cases" / name / "result.json"));
    CHECK(result["end"] == "completed");
    CHECK(result["threads"] == 1);
    CHECK(std::stod(rows[r][5]) == Approx(result["alpha_deg"].get<double>()).margin(1e-6));
    CHECK(std::stod(rows[r][13]) == Approx(result["sphere_steps"].get<double>()));
    CHECK(std::stod(rows[r][15]) == Approx(result["bulk_density_kg_m3"].get<double>()).epsilon(1e-3));
    CHECK(std::stod(rows[r][20]) == Approx(result["stray_share"].get<double>()).margin(1e-4));
    sphereSteps[rows[r][0]] += std::stod(rows[r][13]);
  }
  // The cost accounting: a grain 30x softer has a Rayleigh step sqrt(30)x longer.
  REQUIRE(sphereSteps.count("reference") == 1);
  CHECK(sphereSteps["reference"] / sphereSteps["G1e6"] == Approx(std::sqrt(30.0)).epsilon(0.01));
  CHECK(sphereSteps["reference"] / sphereSteps["dt0.4"] == Approx(0.4 / 0.25).epsilon(0.01));

  // fidelity.json: every variant, the pick within the tolerance, speed-ups from the CSV's sums.
  const nlohmann::json json = nlohmann::json::parse(ReadText(out / "fidelity.json"));
  CHECK(json["tolerance_deg"] == 0.5);
  CHECK(json["runs_done"] == 6);
  CHECK(json["reference_complete"] == true);
  std::map<std::string, nlohmann::json> byName;
  for (const auto& v : json["variants"]) byName[v["variant"].get<std::string>()] = v;
  REQUIRE(byName.count("G1e6") == 1);
  REQUIRE(byName.count("G1e6 x1") == 1);
  CHECK(byName["G1e6"]["speedup_sphere_steps"].get<double>() ==
        Approx(sphereSteps["reference"] / sphereSteps["G1e6"]));
  CHECK(byName["G1e6"]["sets"] == nlohmann::json::array({"materials.grain.shear_modulus=1e+06"}));
  CHECK(byName["reference"]["max_abs_error_deg"] == 0.0);
  if (!json["pick"].is_null()) {
    CHECK(json["pick"]["max_bound95_deg"].get<double>() <= 0.5);
    CHECK(json["pick"]["command"].get<std::string>().rfind("repose run", 0) == 0);
  }
  CHECK_FALSE(json["front"].empty());

  const std::string svg = ReadText(out / "pareto.svg");
  CHECK(svg.find("</svg>") != std::string::npos);
  // The plot names the Pareto front's points (which variants make it depends on their CPU times).
  for (const auto& name : json["front"]) CHECK(svg.find(">" + name.get<std::string>() + "<") != std::string::npos);
  const std::string report = ReadText(out / "report.md");
  CHECK(report.rfind("# Fidelity map: angle error against run time\n\n**", 0) == 0);  // the answer first
  CHECK(report.find("| G1e6 |") != std::string::npos);
  CHECK(report.find("## The Pareto front") != std::string::npos);
  // Every reading is judged like the angle: the reference's bulk density has a bound of its own.
  CHECK(report.find("## Every reading, not only the angle") != std::string::npos);
  const nlohmann::json& density = json["measurements"]["bulk_density_kg_m3"];
  CHECK(density["tolerance"].get<double>() > 0.0);
  REQUIRE_FALSE(density["variants"].empty());
  CHECK(density["variants"][0]["variant"] == "reference");
  CHECK(density["variants"][0]["max_bound95"].is_number());

  const auto stamp = fs::last_write_time(out / "cases" / "reference_d0_s1" / "result.json");
  const Outcome second = RunRepose(args, dir.path);
  CHECK(second.exitCode == repose::cExitOk);
  CHECK(second.out.find("6 cases done, 0 to run") != std::string::npos);
  CHECK(fs::last_write_time(out / "cases" / "reference_d0_s1" / "result.json") == stamp);

  // --collect-only rewrites the files from what DIR holds and runs nothing, even a missing case.
  fs::remove(out / "report.md");
  fs::remove_all(out / "cases" / "G1e6_d0_s2");
  const Outcome collect = RunRepose(args + " --collect-only", dir.path);
  CHECK(collect.exitCode == repose::cExitOk);
  CHECK(collect.out.find("5 cases done, 1 to run") != std::string::npos);
  CHECK(collect.out.find("(0 run now)") != std::string::npos);
  CHECK(fs::exists(out / "report.md"));
  CHECK_FALSE(fs::exists(out / "cases" / "G1e6_d0_s2"));
}

TEST_CASE("the knobs that keep the angle are combined, cheapest saving first", "[host][fidelity]") {
  TempDir dir("fidelity_combine");
  const fs::path out = dir.path / "out";
  // A tolerance no variant can miss: every knob joins the combinations.
  const Outcome run = RunRepose("fidelity --d 0 --seeds 1 --variants dt0.4,G1e6 --tolerance 90 --jobs 2" + cReduced +
                                    " --out " + Quote(out),
                                dir.path);
  INFO(run.out << run.err);
  REQUIRE(run.exitCode == repose::cExitOk);
  CHECK(run.out.find("then 1 combinations") != std::string::npos);
  CHECK(fs::exists(out / "cases" / "G1e6+dt0.4_d0_s1" / "result.json"));
  const std::string scene = ReadText(out / "cases" / "G1e6+dt0.4_d0_s1" / "scene.toml");
  CHECK(scene.find("dt_rayleigh_fraction = 0.4") != std::string::npos);
  CHECK(scene.find("shear_modulus = 1000000") != std::string::npos);
  CHECK(ReadText(out / "fidelity.csv").find("G1e6+dt0.4,G+dt,") != std::string::npos);
}

TEST_CASE("a variant the setup checks refuse is a result: broke, with the reason, and not run again", "[host][fidelity]") {
  TempDir dir("fidelity_refused");
  const fs::path out = dir.path / "out";
  // A 1 m tube: the fastest fall resolves the grain contact in about 3.4 steps at 0.8 T_R, below the 4 needed.
  const std::string args = "fidelity --d 0 --seeds 1 --variants dt0.8 --no-combine" + cReduced + " --out " + Quote(out);
  const Outcome run = RunRepose(args, dir.path);
  INFO(run.out << run.err);
  REQUIRE(run.exitCode == repose::cExitOk);
  CHECK(run.out.find("dt0.8, d = 0 mm, seed 1: refused at setup (simulation.dt_rayleigh_fraction: 0.8") != std::string::npos);
  const nlohmann::json result = nlohmann::json::parse(ReadText(out / "cases" / "dt0.8_d0_s1" / "result.json"));
  CHECK(result["end"] == "refused");
  CHECK(result["steps"] == 0);
  const nlohmann::json json = nlohmann::json::parse(ReadText(out / "fidelity.json"));
  bool broke = false;
  for (const auto& v : json["variants"]) broke = broke || (v["variant"] == "dt0.8" && v["broke"] == true);
  CHECK(broke);
  CHECK(ReadText(out / "report.md").find("`dt0.8` at d = 0 mm, seed 1: refused at setup: ") != std::string::npos);
  // No number stands for a broken variant's error, in any file.
  for (const auto& v : json["variants"]) {
    if (v["variant"] != "dt0.8") continue;
    CHECK(v["max_abs_error_deg"] == "broke");
    CHECK(v["max_bound95_deg"] == "broke");
    CHECK(v["by_d"][0]["error_deg"] == "broke");
    CHECK(v["by_d"][0]["within_seed_scatter"] == "broke");
  }
  CHECK(ReadText(out / "report.md").find("| dt0.8 | dt | broke (1 failed) |") != std::string::npos);
  CHECK(ReadText(out / "fidelity.csv").find(",0,1,broke,broke,broke,true,") != std::string::npos);
  CHECK(ReadText(out / "pareto.svg").find("dt0.8: broke") != std::string::npos);
  const Outcome again = RunRepose(args, dir.path);
  CHECK(again.out.find("2 cases done, 0 to run") != std::string::npos);
}

TEST_CASE("a coarse-grained case runs at k x the map's d and is reported at the map's d", "[host][fidelity]") {
  TempDir dir("fidelity_coarse");
  const fs::path out = dir.path / "out";
  const Outcome run = RunRepose("fidelity --d 3.8 --seeds 1 --variants cg2 --no-combine" + cReduced + " --out " + Quote(out),
                                dir.path);
  INFO(run.out << run.err);
  REQUIRE(run.exitCode == repose::cExitOk);
  const std::string scene = ReadText(out / "cases" / "cg2_d3.8_s1" / "scene.toml");
  CHECK(scene.find("sphere_radius = 0.0076\n") != std::string::npos);
  CHECK(scene.find("\nd = 0.0076\n") != std::string::npos);  // 2 x 3.8 mm
  const nlohmann::json json = nlohmann::json::parse(ReadText(out / "fidelity.json"));
  for (const auto& v : json["variants"]) {
    if (v["variant"] != "cg2") continue;
    CHECK(v["d_scale"] == 2.0);
    CHECK(v["by_d"][0]["d_mm"] == 3.8);
  }
  CHECK((json["pick"].is_null() || json["pick"]["variant"].get<std::string>().rfind("cg", 0) != 0));
}

TEST_CASE("bad fidelity input exits 2 with one line, before any case runs", "[host][fidelity]") {
  TempDir dir("fidelity_bad");
  const std::string out = " --out " + Quote(dir.path / "out");
  const Outcome variant = RunRepose("fidelity --variants dt9" + out, dir.path);
  CHECK(variant.exitCode == repose::cExitBadInput);
  CHECK(variant.err.find("--variants: no variant \"dt9\"") != std::string::npos);
  const Outcome d = RunRepose("fidelity --set repose.d=0.001" + out, dir.path);
  CHECK(d.exitCode == repose::cExitBadInput);
  CHECK(d.err.find("use --d") != std::string::npos);
  const Outcome tolerance = RunRepose("fidelity --tolerance 0" + out, dir.path);
  CHECK(tolerance.exitCode == repose::cExitBadInput);
  CHECK(tolerance.err.find("--tolerance") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path / "out"));
}
