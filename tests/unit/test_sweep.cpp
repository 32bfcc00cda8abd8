// The sweep's pieces that need no processes: the quadratic fit (checked on the paper's own table),
// table3.csv, the lists of the command line, fit.json, the plot and the report.

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "sweep/sweep.h"
#include "sweep/sweep_fit.h"
#include "sweep/sweep_outputs.h"
#include "sweep/sweep_paper.h"
#include "sweep/sweep_plot.h"
#include "sweep/sweep_report.h"
#include "sweep/sweep_table.h"

using namespace repose;

namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string cPaperCsvPath = std::string(DEM_TEST_DATA_DIR) + "/paper_table3.csv";

Table3Row Row(double dMm, double dOverDmax, double alpha, std::int64_t seed) {
  Table3Row row;
  row.dMm = dMm;
  row.dOverDmax = dOverDmax;
  row.alphaXDeg = alpha - 0.1;
  row.alphaZDeg = alpha + 0.1;
  row.alphaMeanDeg = alpha;
  row.repetition = seed;
  return row;
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("fitting the paper's 27 rows gives the paper's quadratic", "[host][sweep]") {
  // From the test data file itself, with x = d / 7.6 mm (docs/design.md section 4 gives the digits).
  const std::vector<Table3Row> rows = ParseTable3Csv(ReadText(cPaperCsvPath), "paper_table3.csv");
  REQUIRE(rows.size() == 27);
  std::vector<double> x, y;
  for (const Table3Row& row : rows) {
    x.push_back(row.dMm / 7.6);
    y.push_back(row.alphaMeanDeg);
  }
  const QuadraticFit fit = FitQuadratic(x, y);
  REQUIRE(fit.HasCurve());
  REQUIRE(fit.r2.has_value());
  CHECK(*fit.a2 == Approx(-12.213).margin(5e-4));
  CHECK(*fit.a1 == Approx(28.051).margin(5e-4));
  CHECK(*fit.a0 == Approx(5.7117).margin(5e-4));
  CHECK(*fit.r2 == Approx(0.99277).margin(5e-4));
  CHECK(fit.n == 27);
  CHECK(fit.distinctX == 9);
  CHECK(fit.reason.empty());

  // The paper's printed fit is this one rounded (it prints -12.214, 28.052, 5.7117, 0.9928).
  CHECK(*fit.a2 == Approx(PaperPrintedFit::a2).margin(2e-3));
  CHECK(*fit.a1 == Approx(PaperPrintedFit::a1).margin(2e-3));
  CHECK(*fit.a0 == Approx(PaperPrintedFit::a0).margin(2e-3));
  CHECK(*fit.r2 == Approx(PaperPrintedFit::r2).margin(1e-4));
}

TEST_CASE("the embedded paper table is tests/data/paper_table3.csv", "[host][sweep]") {
  CHECK(PaperTable3Text() == ReadText(cPaperCsvPath));
  const std::vector<Table3Row>& rows = PaperTable3Rows();
  REQUIRE(rows.size() == 27);
  CHECK(rows.front().dMm == 0.0);
  CHECK(rows.back().dMm == 7.6);
  CHECK(rows.back().dOverDmax == 1.0);
  CHECK(rows[3].dOverDmax == Approx(1.0 / 7.6));  // exact, not the printed 0.132
  CHECK(rows[3].alphaMeanDeg == 8.308);
  const QuadraticFit fit = FitRows(rows);
  REQUIRE(fit.HasCurve());
  CHECK(*fit.a2 == Approx(-12.213).margin(5e-4));
}

TEST_CASE("the fit recovers an exact quadratic with R^2 = 1", "[host][sweep]") {
  std::vector<double> x, y;
  for (int i = 0; i <= 8; ++i) {
    x.push_back(i / 8.0);
    y.push_back(-10.0 * x.back() * x.back() + 25.0 * x.back() + 6.0);
  }
  const QuadraticFit fit = FitQuadratic(x, y);
  REQUIRE(fit.HasCurve());
  CHECK(*fit.a2 == Approx(-10.0).margin(1e-9));
  CHECK(*fit.a1 == Approx(25.0).margin(1e-9));
  CHECK(*fit.a0 == Approx(6.0).margin(1e-9));
  CHECK(*fit.r2 == Approx(1.0).margin(1e-12));
  CHECK(fit.At(0.5) == Approx(-2.5 + 12.5 + 6.0));
}

TEST_CASE("fewer than 3 distinct x give no coefficients and say why", "[host][sweep]") {
  // Two d values with two seeds each: four points, but only two abscissae.
  const QuadraticFit two = FitQuadratic({0.0, 0.0, 1.0, 1.0}, {6.0, 6.4, 21.0, 21.8});
  CHECK_FALSE(two.HasCurve());
  CHECK_FALSE(two.a1.has_value());
  CHECK_FALSE(two.a0.has_value());
  CHECK_FALSE(two.r2.has_value());
  CHECK(two.n == 4);
  CHECK(two.distinctX == 2);
  CHECK(two.reason.find("at least 3 distinct") != std::string::npos);

  const QuadraticFit none = FitQuadratic({}, {});
  CHECK_FALSE(none.HasCurve());
  CHECK(none.n == 0);

  // fit.json carries the nulls and the reason.
  const nlohmann::json json = nlohmann::json::parse(FitJsonText(two, none, FitRows(PaperTable3Rows())));
  CHECK(json["a2"].is_null());
  CHECK(json["a1"].is_null());
  CHECK(json["a0"].is_null());
  CHECK(json["r2"].is_null());
  CHECK(json["n"] == 4);
  CHECK(json["reason"].get<std::string>().find("3 distinct") != std::string::npos);
  CHECK(json["paper"]["a2"].get<double>() == Approx(-12.213).margin(5e-4));
  CHECK(json["paper"]["n"] == 27);
  CHECK(json["paper_printed"]["a1"] == 28.052);
  CHECK(json["top_of_grain"]["a2"].is_null());
  CHECK(json["top_of_grain"]["n"] == 0);
}

TEST_CASE("the top-of-grain reading is fitted over the runs that have it", "[host][sweep]") {
  std::vector<Table3Row> rows = {Row(0.0, 0.0, 5.0, 1), Row(3.8, 0.5, 15.0, 1), Row(7.6, 1.0, 19.0, 1), Row(7.6, 1.0, 19.5, 2)};
  // On the parabola 6 + 20 x - 6 x^2, exactly; the fourth run has no top reading.
  rows[0].alphaTopDeg = 6.0;
  rows[1].alphaTopDeg = 14.5;
  rows[2].alphaTopDeg = 20.0;
  const QuadraticFit top = FitRows(rows, EAngleReading::TopOfGrain);
  REQUIRE(top.HasCurve());
  CHECK(top.n == 3);
  CHECK(*top.a2 == Approx(-6.0));
  CHECK(*top.a1 == Approx(20.0));
  CHECK(*top.a0 == Approx(6.0));
  CHECK(FitRows(rows).n == 4);
}

TEST_CASE("equal angles everywhere: a flat fit and no R^2", "[host][sweep]") {
  const QuadraticFit fit = FitQuadratic({0.0, 0.5, 1.0}, {20.0, 20.0, 20.0});
  REQUIRE(fit.HasCurve());
  CHECK(*fit.a0 == Approx(20.0));
  CHECK(*fit.a2 == Approx(0.0).margin(1e-9));
  CHECK_FALSE(fit.r2.has_value());
  CHECK(fit.reason.find("SS_tot = 0") != std::string::npos);
}

TEST_CASE("table3.csv has the fifteen columns and reads back", "[host][sweep]") {
  std::vector<Table3Row> rows{Row(7.6, 1.0, 21.0, 2), Row(0.0, 0.0, 6.25, 1), Row(7.6, 1.0, 21.5, 1)};
  rows[1].alphaFitDeg = 7.5;
  rows[1].excludedGrains = 12;
  rows[1].wallSeconds = 301.25;
  rows[1].bulkDensity = 612.34;
  rows[1].fillHeight = 0.2575;
  rows[1].fillMass = 5.56;
  rows[1].pileTopHeight = 0.0301;
  rows[1].footprintDiameter = 0.5123;
  rows[1].strayShare = 0.0125;
  rows[1].alphaTopDeg = 6.875;
  SortTable3Rows(rows);
  CHECK(rows[0].dMm == 0.0);
  CHECK(rows[1].repetition == 1);
  CHECK(rows[2].repetition == 2);
  const std::string text = Table3CsvText(rows);
  CHECK(text.rfind("d_mm,d_over_dmax,alpha_x_deg,alpha_z_deg,alpha_mean_deg,repetition,alpha_fit_deg,"
                   "excluded_grains,wall_s,bulk_density_kg_m3,fill_height_m,fill_mass_kg,pile_top_height_m,"
                   "pile_footprint_diameter_m,stray_share,alpha_top_deg\n"
                   "0,0,6.150,6.350,6.250,1,7.500,12,301.25,612.3,0.257500,5.560000,0.030100,0.512300,0.0125,6.875\n",
                   0) == 0);
  CHECK(text.find("\n7.6,1,21.400,21.600,21.500,1,,,,,,,,,,\n") != std::string::npos);
  const std::vector<Table3Row> back = ParseTable3Csv(text, "table3.csv");
  REQUIRE(back.size() == 3);
  CHECK(back[0].excludedGrains == 12);
  CHECK(back[0].wallSeconds == 301.25);
  CHECK(back[0].bulkDensity == Approx(612.3));
  CHECK(back[0].footprintDiameter == Approx(0.5123));
  CHECK(back[0].strayShare == Approx(0.0125));
  CHECK(back[0].alphaTopDeg == Approx(6.875));
  CHECK_FALSE(back[2].alphaTopDeg.has_value());
  CHECK_FALSE(back[1].bulkDensity.has_value());
  // An older table of nine columns reads as before, without the other measurements.
  const std::vector<Table3Row> old = ParseTable3Csv(
      "d_mm,d_over_dmax,alpha_x_deg,alpha_z_deg,alpha_mean_deg,repetition,alpha_fit_deg,excluded_grains,wall_s\n"
      "0,0,6.150,6.350,6.250,1,7.500,12,301.25\n",
      "old.csv");
  REQUIRE(old.size() == 1);
  CHECK(old[0].wallSeconds == 301.25);
  CHECK_FALSE(old[0].bulkDensity.has_value());
  CHECK_FALSE(back[1].alphaFitDeg.has_value());
  CHECK(back[2].alphaMeanDeg == 21.0);
}

TEST_CASE("a malformed table is an error naming the line", "[host][sweep]") {
  CHECK_THROWS_AS(ParseTable3Csv("d,alpha\n0,6\n", "t.csv"), InputError);
  CHECK_THROWS_WITH(ParseTable3Csv("d_mm,d_over_dmax,alpha_x_deg,alpha_z_deg,alpha_mean_deg,repetition\n0,0,6,6,x,1\n",
                                   "t.csv"),
                    Catch::Contains("t.csv:2: alpha_mean_deg: not a number"));
  CHECK_THROWS_WITH(ParseTable3Csv("d_mm,d_over_dmax,alpha_x_deg,alpha_z_deg,alpha_mean_deg,repetition\n0,0,6\n",
                                   "t.csv"),
                    Catch::Contains("t.csv:2: expected 6 fields, got 3"));
}

TEST_CASE("a table of an own grain reads back without d, and neither kind reads as the other", "[host][sweep][grain]") {
  const char* const header = "d_mm,d_over_dmax,alpha_x_deg,alpha_z_deg,alpha_mean_deg,repetition\n";
  const std::vector<Table3Row> own = ParseTable3Csv(std::string(header) + ",,14,15,14.5,1\n,,13,14,13.5,2\n", "own.csv", false);
  REQUIRE(own.size() == 2);
  CHECK(own[1].alphaMeanDeg == 13.5);
  CHECK(own[1].repetition == 2);
  CHECK(own[1].dMm == 0.0);
  CHECK_THROWS_WITH(ParseTable3Csv(std::string(header) + ",,14,15,14.5,1\n", "own.csv"),
                    Catch::Contains("own.csv:2: d_mm and d_over_dmax are empty"));
  CHECK_THROWS_WITH(ParseTable3Csv(std::string(header) + "3.8,0.5,20,21,20.5,1\n", "d.csv", false),
                    Catch::Contains("d.csv:2: d_mm is 3.8: a table of the paper's grain by d"));
}

TEST_CASE("the d and seed lists of the command line: sorted, deduplicated, strict", "[host][sweep]") {
  CHECK(ParseDListMm("7.6, 0,1,0", "--d") == std::vector<double>{0.0, 1.0, 7.6});
  CHECK(ParseDListMm("0,1,2,3,4,5,6,7,7.6", "--d") == PaperDValuesMm());
  CHECK(ParseSeedList("3,1,2,1", "--seeds") == std::vector<std::uint64_t>{1, 2, 3});
  CHECK_THROWS_WITH(ParseDListMm("1,x", "--d"), Catch::Contains("--d: not a number of mm, got \"x\""));
  CHECK_THROWS_WITH(ParseDListMm("-1", "--d"), Catch::Contains("--d: d must be >= 0"));
  CHECK_THROWS_WITH(ParseDListMm("1,,2", "--d"), Catch::Contains("--d: empty item"));
  CHECK_THROWS_WITH(ParseSeedList("1.5", "--seeds"), Catch::Contains("--seeds: not a non-negative integer"));
  CHECK_THROWS_WITH(ParseSeedList("-2", "--seeds"), Catch::Contains("--seeds"));
  CHECK(CaseDirName(7.6, 1) == "d7.6_s1");
  CHECK(CaseDirName(0.0, 3) == "d0_s3");
}

TEST_CASE("the plot has axes, labels, both data sets, both curves and a legend", "[host][sweep]") {
  PlotInput input;
  input.ours = {Row(0.0, 0.0, 5.0, 1), Row(3.8, 0.5, 15.0, 1), Row(7.6, 1.0, 19.0, 1)};
  input.ourFit = FitRows(input.ours);
  input.paper = PaperTable3Rows();
  input.paperFit = FitRows(input.paper);
  input.note = "repose sweep --d 0,3.8,7.6 & more";
  const std::string svg = PlotSvgText(input);
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
  CHECK(svg.find("</svg>\n") == svg.size() - 7);
  CHECK(svg.find(">d/d_max</text>") != std::string::npos);
  CHECK(svg.find(">angle of repose [deg]</text>") != std::string::npos);
  CHECK(svg.find("&amp; more") != std::string::npos);  // the note is escaped
  CHECK(Count(svg, "<circle") == 3 + 1);               // our runs, and the legend's marker
  CHECK(Count(svg, "<polygon") == 27 + 1);             // the paper's runs, and the legend's marker
  CHECK(Count(svg, "<polyline") == 2);                 // both fits
  CHECK(svg.find("our fit: \u03b1 = ") != std::string::npos);

  // No fit of ours: no curve, and the legend says why.
  input.ourFit = FitQuadratic({0.0, 1.0}, {5.0, 19.0});
  const std::string noFit = PlotSvgText(input);
  CHECK(Count(noFit, "<polyline") == 1);
  CHECK(noFit.find("our fit: none (a quadratic needs at least 3 distinct") != std::string::npos);

  // The top-of-grain reading: a ring per run that has it, its curve and two more legend rows.
  for (Table3Row& row : input.ours) row.alphaTopDeg = row.alphaMeanDeg + 0.7;
  input.ourFit = FitRows(input.ours);
  input.ourTopFit = FitRows(input.ours, EAngleReading::TopOfGrain);
  const std::string withTop = PlotSvgText(input);
  CHECK(Count(withTop, "<circle") == 3 + 1 + 3 + 1);
  CHECK(Count(withTop, "<polyline") == 3);
  CHECK(withTop.find("height to the top of the highest grain") != std::string::npos);
}

TEST_CASE("the report compares per d, with the fits, machine and build", "[host][sweep]") {
  ReportInput input;
  input.ours = {Row(0.0, 0.0, 6.0, 1), Row(0.0, 0.0, 7.0, 2), Row(7.6, 1.0, 20.0, 1)};
  input.ours[2].wallSeconds = 90.0;
  input.ourFit = FitRows(input.ours);
  input.paper = PaperTable3Rows();
  input.paperFit = FitRows(input.paper);
  input.settings = "repose sweep --d 0,7.6 --seeds 1,2";
  input.casesPlanned = 4;
  input.unfinished = {"d = 7.6 mm, seed 2: failed (exit 3)"};
  input.machine = MachineDescription();
  input.build = "simd=test";
  const std::string md = ReportMarkdownText(input);
  // d = 0: our mean 6.5 over 2 runs (spread 1), the paper's mean 6.236 (spread 6.464 - 6.079).
  CHECK(md.find("| 0 | 0.000 | 2 | 6.500 | 1.000 | 6.236 | 0.385 | +0.264 |") != std::string::npos);
  CHECK(md.find("| 7.6 | 1.000 | 1 | 20.000 | 0.000 | 21.514 | 0.831 | -1.514 |") != std::string::npos);
  CHECK(md.find("| 1 | 0.132 | 0 | – |") != std::string::npos);  // a d only the paper ran
  CHECK(md.find("Runs finished: 3 of 4 (a partial sweep") != std::string::npos);
  CHECK(md.find("d = 7.6 mm, seed 2: failed (exit 3)") != std::string::npos);
  CHECK(md.find("Our fit: a quadratic needs at least 3 distinct") != std::string::npos);
  CHECK(md.find("| a2 [deg] | – | – | -12.2127 | -12.2140 |") != std::string::npos);
  CHECK(md.find("- Machine: " + input.machine) != std::string::npos);
  CHECK(md.find("- Build: simd=test") != std::string::npos);
  CHECK(md.find("1 min 30 s of stepping") != std::string::npos);
  CHECK_FALSE(input.machine.empty());
}

TEST_CASE("the report sets both readings beside the paper with their uncertainty", "[host][sweep]") {
  ReportInput input;
  input.ours = {Row(0.0, 0.0, 6.0, 1), Row(0.0, 0.0, 7.0, 2), Row(7.6, 1.0, 20.0, 1)};
  input.ours[0].alphaTopDeg = 6.3;
  input.ours[1].alphaTopDeg = 7.4;
  input.ours[2].alphaTopDeg = 21.2;
  input.paper = PaperTable3Rows();
  input.casesPlanned = 3;
  // d = 7.6: the paper's fills 21.002, 21.833, 21.708 (mean 21.5143, se 0.25870, 2 dof, t = 4.30265);
  // our one run has no scatter of its own, so the half-width is the paper's alone: 1.113.
  const std::string md = ReportMarkdownText(input);
  CHECK(md.find("| 7.6 | 1 | 20.000 | 21.200 | 21.514 (21.002–21.833) | -1.514 ± 1.113 (se 0.259) | -0.314 ± 1.113 (se 0.259) | no / yes | 1.200 |") !=
        std::string::npos);
  // d = 0: 6.5 ± 0.5 and 6.85 ± 0.55; top - rule 0.3 and 0.4 over the same runs: 0.35 ± 0.05.
  CHECK(md.find("| 0 | 2 | 6.500 ± 0.500 | 6.850 ± 0.550 | 6.236 (6.079–6.464) |") != std::string::npos);
  CHECK(md.find("| no / no | 0.350 ± 0.050 |") != std::string::npos);
  CHECK(md.find("Inside the range of the paper's fills: 0 of 2 d by the paper's rule, 1 of 2 by the top of grain.") !=
        std::string::npos);
  CHECK(md.find("## Against another sweep") == std::string::npos);

  // Against a baseline of two runs at d = 7.6 (19.0 and 19.4: mean 19.2, se 0.2, 1 dof, t = 12.7062).
  input.baseline = {Row(7.6, 1.0, 19.0, 1), Row(7.6, 1.0, 19.4, 2)};
  input.baselineName = "sweep/table3.csv";
  const std::string against = ReportMarkdownText(input);
  CHECK(against.find("This sweep against sweep/table3.csv") != std::string::npos);
  CHECK(against.find("| 7.6 | 1 / 2 | 19.200 ± 0.200 | +0.800 ± 2.541 (se 0.200) | – | – | +2.000 ± 2.541 (se 0.200) |") != std::string::npos);
}
