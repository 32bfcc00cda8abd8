// The joint calibration of two parameters to several measurements (calibrate/joint_*.h, no DEM
// but the last test): the surface fit against exact data, the test statistic against the
// one-parameter form, the coverage of the joint regions over many whole calibrations of synthetic
// responses with random correlated scatter, the band told from a closed region, the command line's
// errors, and one small joint calibration through the binary.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "calibrate/calibrate_cli.h"
#include "calibrate/joint_model.h"
#include "calibrate/synthetic_joint.h"
#include "common/exit_codes.h"
#include "common/input_error.h"
#include "stats/f_distribution.h"
#include "stats/lack_of_fit.h"
#include "stats/student_t.h"
#include "stats/surface_fit.h"
#include "support/run_repose.h"

namespace {

using repose::Point2;

repose::CalibrateOptions Parse(std::vector<std::string> targets, std::vector<std::string> params, std::vector<std::string> ranges,
                               std::string tolerance = "", std::string grid = "") {
  repose::CalibrateCommandLine line;
  line.targets = std::move(targets), line.params = std::move(params), line.ranges = std::move(ranges);
  line.tolerance = std::move(tolerance), line.grid = std::move(grid);
  return repose::CalibrateOptionsOf(line);
}

}  // namespace

TEST_CASE("a quadratic surface fitted to exact data gives its coefficients and no scatter", "[calibrate][joint]") {
  std::vector<repose::SurfacePoint> points;
  const auto f = [](double x, double y) { return 3.0 + 2.0 * x - y + 0.5 * x * x + 0.25 * x * y - 2.0 * y * y; };
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) points.push_back({{0.5 * i, 0.1 * j}, {f(0.5 * i, 0.1 * j), 7.0 - 0.5 * i}});
  const repose::SurfaceFit fit = repose::FitSurfaceAuto(points, 10);
  REQUIRE(fit.degree == 2);
  CHECK(fit.dof == 6);
  CHECK(fit.Predict({0.7, 0.13})[0] == Approx(f(0.7, 0.13)).margin(1e-9));
  CHECK(fit.Predict({0.7, 0.13})[1] == Approx(7.0 - 0.7).margin(1e-9));  // 7 - x
  CHECK(fit.Gradient({0.7, 0.13})[0][0] == Approx(2.0 + 0.7 + 0.25 * 0.13).margin(1e-9));
  CHECK(fit.Gradient({0.7, 0.13})[0][1] == Approx(-1.0 + 0.25 * 0.7 - 4.0 * 0.13).margin(1e-9));
  CHECK(fit.Sd(0) < 1e-9);
  // All on one line: the second variable is not spanned, so no fit.
  std::vector<repose::SurfacePoint> line;
  for (int i = 0; i < 8; ++i) line.push_back({{double(i), 2.0 * i}, {double(i)}});
  CHECK(repose::FitSurface(line, 1).degree == 0);
}

TEST_CASE("with one measurement the joint test is the one-parameter test: Hotelling's bound is t^2", "[calibrate][joint]") {
  for (const double nu : {2.0, 5.0, 30.0}) {
    const double t = repose::StudentTTwoSided(0.95, nu);
    CHECK(repose::HotellingCritical(0.95, 1, nu) == Approx(t * t).epsilon(1e-9));
  }
  // k = 2 with infinite degrees of freedom: chi^2_2, whose 95% point is -2 ln 0.05.
  CHECK(repose::HotellingCritical(0.95, 2, INFINITY) == Approx(-2.0 * std::log(0.05)).epsilon(1e-9));
  // The closed form for two measurements against a general solve: a model with three.
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<repose::SurfacePoint> points;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = i, y = j;
      points.push_back({{x, y}, {x + y + normal(random), x - y + normal(random), 2.0 * x + normal(random)}});
    }
  const repose::SurfaceFit fit = repose::FitSurface(points, 1);
  const repose::JointModel three(fit, {{"a", 3.0, 0.2}, {"b", 1.0, 0.1}, {"c", 4.0, 0.0}}, {0, 0}, {4, 3});
  repose::SurfaceFit two = fit;
  two.responses = 2;
  two.coef.resize(2);
  two.covariance = {{fit.covariance[0][0], fit.covariance[0][1]}, {fit.covariance[1][0], fit.covariance[1][1]}};
  const repose::JointModel pair(two, {{"a", 3.0, 0.2}, {"b", 1.0, 0.1}}, {0, 0}, {4, 3});
  CHECK(pair.Statistic({2.0, 1.0}) >= 0.0);
  CHECK(three.Statistic({2.0, 1.0}) >= pair.Statistic({2.0, 1.0}));  // a third measurement only adds
}

TEST_CASE("the joint regions cover the truth near their nominal levels and tell a band from a closed region",
          "[calibrate][joint][coverage]") {
  // Every case of docs/results/calibration/joint/coverage.md at 40 trials each: 320 calibrations.
  int n = 0, c95 = 0, c68 = 0;
  for (const repose::SyntheticJoint& c : repose::JointCoverageCases()) {
    const repose::JointTally t = repose::RunJointCoverage(c, 40, 11);
    INFO(c.name << ": " << t.firstError);
    CHECK(t.answered == t.trials);
    n += t.answered, c95 += t.covered95, c68 += t.covered68;
    if (c.band) CHECK(t.bands >= 0.8 * t.answered);
    if (c.name == "planes, separated") CHECK(t.bands == 0);
  }
  const double p95 = 100.0 * c95 / n, p68 = 100.0 * c68 / n;
  INFO("pooled: " << p95 << "% for 95%, " << p68 << "% for 68% over " << n);
  CHECK(p95 >= 91.0);
  CHECK(p95 <= 98.5);
  CHECK(p68 >= 58.0);
  CHECK(p68 <= 76.0);
}

TEST_CASE("the lack-of-fit test: a plane through a parabola fails against its replicates, a quadratic holds",
          "[calibrate][joint]") {
  // y = u1^2 on a 3 x 3 grid, every place twice as y + e and y - e. The plane's fit is 2 u1 - 1/3
  // (by symmetry, no u2), its residuals at u1 = 0, 1, 2 are 1/3, -2/3, 1/3 on 6 runs each:
  // SS_lof = 6 (1 + 4 + 1) / 9 = 4 on 18 - 3 - 9 = 6 dof; SS_pe = 9 x 2 e^2 on 9 dof; so
  // F = (4 / 6) / (2 e^2) = 1 / (3 e^2). P(F_{6,9} > 4/3) = 0.3348 (by quadrature of the density).
  const auto points = [](double e) {
    std::vector<repose::SurfacePoint> p;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (const double sign : {1.0, -1.0}) p.push_back({{double(a), double(b)}, {a * a + sign * e}});
    return p;
  };
  const repose::LackOfFit coarse = repose::LackOfFitTest(points(0.5), repose::FitSurface(points(0.5), 1), 0);
  REQUIRE(coarse.tested);
  CHECK(coarse.dofLackOfFit == 6.0);
  CHECK(coarse.dofPure == 9.0);
  CHECK(coarse.f == Approx(4.0 / 3.0).epsilon(1e-9));
  CHECK(coarse.p == Approx(0.33483).epsilon(1e-4));
  CHECK(coarse.pureSd == Approx(0.5 * std::sqrt(2.0)).epsilon(1e-9));
  const repose::LackOfFit fine = repose::LackOfFitTest(points(0.1), repose::FitSurface(points(0.1), 1), 0);
  CHECK(fine.f == Approx(100.0 / 3.0).epsilon(1e-9));
  CHECK(fine.p < 1e-4);
  // The quadratic follows the parabola: nothing left for the replicates to explain.
  const repose::LackOfFit quadratic = repose::LackOfFitTest(points(0.1), repose::FitSurface(points(0.1), 2), 0);
  REQUIRE(quadratic.tested);
  CHECK(quadratic.dofLackOfFit == 3.0);
  CHECK(quadratic.f == Approx(0.0).margin(1e-9));
  CHECK(quadratic.p == Approx(1.0).margin(1e-6));
  // Without replicates there is nothing to test against.
  std::vector<repose::SurfacePoint> once = points(0.1);
  for (std::size_t i = 1; i < once.size(); i += 2) once[i].u[1] += 0.5;
  CHECK_FALSE(repose::LackOfFitTest(once, repose::FitSurface(once, 1), 0).tested);
}

TEST_CASE("the lack-of-fit test doubts a fit that holds at its own level and finds a cubic the quadratic misses",
          "[calibrate][joint][coverage]") {
  // docs/results/calibration/joint/coverage.md's second table at 30 trials a case.
  int holding = 0, doubted = 0;
  for (const repose::SyntheticJoint& c : repose::LackOfFitCases()) {
    const repose::JointTally t = repose::RunJointCoverage(c, 30, 5);
    INFO(c.name << ": doubted " << t.fitDoubted << " of " << t.answered << "; " << t.firstError);
    REQUIRE(t.answered == t.trials);
    CHECK(t.lackOfFitTested == t.answered);
    if (c.cubic.empty()) {
      holding += t.answered, doubted += t.fitDoubted;
    } else if (c.name.find("cubic angle") != std::string::npos) {
      CHECK(t.fitDoubted >= 24);  // 100% of 400 in the bench
    } else {
      CHECK(t.fitDoubted >= 8);   // 58% of 400 in the bench
    }
  }
  // At most 5% when the fit holds (the bench: 3-4%); 11 of 90 is far beyond what 5% gives.
  INFO("doubted " << doubted << " of " << holding << " fits that hold");
  CHECK(doubted <= 11);
}

TEST_CASE("the joint command line: named targets, a share for the stop, and errors that name the fault", "[calibrate][joint][cli]") {
  const repose::CalibrateOptions o = Parse({"alpha_deg=17+-0.5", "bulk_density_kg_m3=720"}, {"repose.d", "interactions.0.rolling_friction"},
                                           {"0,0.0076", "0.0025,0.04"}, "", "5,3");
  REQUIRE(o.targets.size() == 2);
  CHECK(o.targets[0].name == "alpha_deg");
  CHECK(o.targets[0].sd == 0.5);
  CHECK(o.targets[1].value == 720.0);
  CHECK(o.toleranceShare == 0.05);
  CHECK(o.jointGrid == std::array<int, 2>{5, 3});
  CHECK(Parse({"17"}, {"repose.d"}, {"0,0.0076"}).targetDeg == 17.0);
  CHECK_THROWS_WITH(Parse({"bulk_density_kg_m3=720"}, {"repose.d"}, {"0,0.0076"}), Catch::Contains("one target calibrates the angle"));
  CHECK_THROWS_WITH(Parse({"alpha_deg=17", "bulk_density_kg_m3=720"}, {"repose.d", "interactions.0.rolling_friction"},
                          {"0,0.0076", "0.0025,0.04"}, "0.25deg"),
                    Catch::Contains("as a share of each range"));
  CHECK_THROWS_WITH(Parse({"17"}, {"repose.d"}, {"0,0.0076"}, "5%"), Catch::Contains("a share (%) is for several targets"));
  CHECK_THROWS_WITH(Parse({"17"}, {"repose.d"}, {"0,0.0076"}, "", "2"), Catch::Contains("from 3 to 50"));
  repose::CalibrateOptions bad = Parse({"alpha_deg=17", "density=720"}, {"repose.d", "interactions.0.rolling_friction"}, {"0,0.0076", "0.0025,0.04"});
  CHECK_THROWS_WITH(repose::RunCalibrate(bad), Catch::Contains("--target density: not a measurement result.json reports"));
  bad = Parse({"alpha_deg=17", "bulk_density_kg_m3=720"}, {"repose.d"}, {"0,0.0076"});
  CHECK_THROWS_WITH(repose::RunCalibrate(bad), Catch::Contains("takes two parameters"));
}

TEST_CASE("a small joint calibration runs, writes its files and a rerun runs nothing", "[host][calibrate][joint][rig]") {
  using namespace repose::test;
  TempDir dir("joint");
  const std::filesystem::path out = dir.path / "out";
  const std::string args = "calibrate --target alpha_deg=16 --target bulk_density_kg_m3=640 --param repose.d --range 0.002,0.0076 "
                           "--param interactions.0.rolling_friction --range 0.0025,0.04 --grid 3 --max-runs 14 --seeds 1 --jobs 2" +
                           cSmallRig + " --out " + Quote(out);
  const Outcome first = RunRepose(args, dir.path);
  INFO(first.out << first.err);
  REQUIRE(first.exitCode == repose::cExitOk);
  const nlohmann::json json = nlohmann::json::parse(ReadText(out / "calibration.json"));
  CHECK(json["status"] == "done");
  REQUIRE(json["answer"].is_object());
  CHECK(json["runs"].size() == 15);  // the 3 x 3 grid, one round of five, the answer's run
  CHECK(json["sensitivity"]["per_u"]["bulk_density_kg_m3"].size() == 2);
  // One seed a grid point: no replicates, so the fit's shape is untested, not "holds".
  CHECK(json["answer"]["fit_holds"].is_null());
  CHECK(json["answer"]["lack_of_fit"]["alpha_deg"]["tested"] == false);
  for (const char* file : {"region.svg", "maps.svg", "report.md", "calibrated.toml"}) CHECK(std::filesystem::exists(out / file));
  const Outcome again = RunRepose(args, dir.path);
  CHECK(again.exitCode == repose::cExitOk);
  CHECK(again.out.find("0 run now") != std::string::npos);
  CHECK(nlohmann::json::parse(ReadText(out / "calibration.json"))["answer"] == json["answer"]);
}
