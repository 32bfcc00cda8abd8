// The calibration's planning and its statistics on synthetic responses with random normal scatter
// (no DEM): the coverage of its intervals over many whole calibrations, Fieller's interval against
// its closed form, the grid judged with the scatter, the budgets and the answer's own runs.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "calibrate/calibration_search.h"
#include "calibrate/synthetic_calibration.h"
#include "calibrate/coverage_cases.h"
#include "stats/response_fit.h"
#include "stats/student_t.h"

namespace {

using repose::CalibrationSearch;
using repose::EFidelity;
using repose::SearchRun;
using repose::SearchSettings;
using repose::SearchStep;

/// Drives a search against angle(value, fidelity, seed); returns the last step.
template <typename Angle>
SearchStep Drive(CalibrationSearch& search, Angle angle, int* runs = nullptr) {
  SearchStep step = search.Start();
  for (int guard = 0; guard < 200 && step.kind == SearchStep::EKind::Evaluate; ++guard) {
    std::vector<SearchRun> made;
    for (const repose::PlannedRun& p : step.runs) made.push_back({p.value, step.fidelity, p.seed, angle(p.value, step.fidelity, p.seed), step.phase});
    if (runs) *runs += static_cast<int>(made.size());
    step = search.Next(made);
  }
  return step;
}

}  // namespace

TEST_CASE("over 1,000 whole calibrations the nominal 95% and 68% intervals hold the truth as often as they say",
          "[calibrate][coverage]") {
  // Every case of the coverage table (docs/results/calibration/coverage.md) at 60 trials each: 21
  // cases, 1,260 calibrations, lines and parabolas, log and linear parameters, sigma 0.1 to 1 deg,
  // cheap levels with an offset and another slope, tolerance and budget stops.
  int answered = 0, covered95 = 0, covered68 = 0, trials = 0;
  for (const repose::SyntheticResponse& c : repose::coverage::Cases()) {
    const repose::CoverageTally t = repose::RunCoverage(c, 60, 7);
    INFO(c.name << ": " << t.covered95 << "/" << t.answered << " (95%), " << t.covered68 << " (68%); " << t.firstError);
    CHECK(t.answered >= 57);                     // an answer, not an error, for a response that has one
    CHECK(t.covered95 >= 0.80 * t.answered);     // no case far off (60 trials: a binomial sd of 3%)
    answered += t.answered, covered95 += t.covered95, covered68 += t.covered68, trials += t.trials;
  }
  REQUIRE(trials >= 1000);
  const double p95 = static_cast<double>(covered95) / answered, p68 = static_cast<double>(covered68) / answered;
  INFO("pooled coverage: " << 100.0 * p95 << "% (95%), " << 100.0 * p68 << "% (68%) of " << answered);
  CHECK(p95 >= 0.93);
  CHECK(p95 <= 0.97);
  CHECK(p68 >= 0.64);
  CHECK(p68 <= 0.72);
}

TEST_CASE("the line's interval is Fieller's, by its closed form", "[calibrate][stats]") {
  // y = 2 + 3u + e at u = 0..5, two runs each, e drawn at random; target 9.
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal(0.0, 0.4);
  std::vector<std::pair<double, double>> uy;
  for (int i = 0; i < 12; ++i) uy.emplace_back(i / 2, 2.0 + 3.0 * (i / 2) + normal(random));
  const repose::ResponseFit fit = repose::FitPolynomial(uy, {}, 1);
  const repose::RootInterval r = repose::InvertResponse(fit, 9.0, 0.0, 0.95, -10.0, 20.0, 2.0);
  REQUIRE(r.found);
  // Fieller: the roots of (a + b u - T)^2 = t^2 s^2 (1/n + (u - ubar)^2 / Sxx) in u.
  double ubar = 0.0, ybar = 0.0;
  for (const auto& [u, y] : uy) ubar += u / 12.0, ybar += y / 12.0;
  double sxx = 0.0, sxy = 0.0;
  for (const auto& [u, y] : uy) sxx += (u - ubar) * (u - ubar), sxy += (u - ubar) * (y - ybar);
  const double b = sxy / sxx, a = ybar - b * ubar;
  double rss = 0.0;
  for (const auto& [u, y] : uy) rss += std::pow(y - a - b * u, 2);
  const double s2 = rss / 10.0, t = repose::StudentTTwoSided(0.95, 10.0);
  // (b^2 - t^2 s2/Sxx) u^2 + 2 (b (a - T) + t^2 s2 ubar / Sxx) u + (a - T)^2 - t^2 s2 (1/n + ubar^2/Sxx) = 0
  const double qa = b * b - t * t * s2 / sxx;
  const double qb = 2.0 * (b * (a - 9.0) + t * t * s2 * ubar / sxx);
  const double qc = (a - 9.0) * (a - 9.0) - t * t * s2 * (1.0 / 12.0 + ubar * ubar / sxx);
  const double disc = std::sqrt(qb * qb - 4.0 * qa * qc);
  CHECK(r.lo == Approx((-qb - disc) / (2.0 * qa)).epsilon(1e-6));
  CHECK(r.hi == Approx((-qb + disc) / (2.0 * qa)).epsilon(1e-6));
  CHECK(r.root == Approx((9.0 - a) / b).epsilon(1e-9));
  CHECK(repose::StudentTTwoSided(0.95, 2.0) == Approx(4.302653).epsilon(1e-6));
}

TEST_CASE("a calibration with random scatter stops at the tolerance, runs its answer and predicts it", "[calibrate]") {
  SearchSettings s;
  s.lo = 0.002, s.hi = 0.05, s.targetDeg = 16.0, s.toleranceDeg = 0.25;
  REQUIRE(repose::LogScale(s));
  CalibrationSearch search(s);
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal(0.0, 0.3);
  const double truth = 0.013;
  int runs = 0;
  const SearchStep last = Drive(search, [&](double v, EFidelity, std::uint64_t) {
    return 16.0 + 4.0 * std::log10(v / truth) + normal(random);
  }, &runs);
  REQUIRE(last.kind == SearchStep::EKind::Done);
  const repose::CalibrationAnswer& a = *search.Answer();
  CHECK(a.converged);
  CHECK(a.halfWidthDeg <= 0.25);
  CHECK(a.lo95 < truth);
  CHECK(a.hi95 > truth);
  CHECK(a.lo68 >= a.lo95);
  CHECK(a.hi68 <= a.hi95);
  CHECK(a.ownAnglesDeg.size() == 3);  // the answer run at the seeds asked
  CHECK(a.meanLo < 16.0);
  CHECK(a.meanHi > 16.0);
  CHECK(a.oneRunHi - a.oneRunLo > a.meanHi - a.meanLo);
  CHECK(a.fullRuns >= s.minFullRuns);
  // Every run after the grid took a seed of its own: no fill repeats.
  std::vector<std::pair<double, std::uint64_t>> seen;
  for (const SearchRun& r : search.History()) {
    for (const auto& [v, seed] : seen) CHECK_FALSE((v == r.value && seed == r.seed && r.phase != "answer"));
    if (r.phase != "answer") seen.emplace_back(r.value, r.seed);
  }
}

TEST_CASE("a grid step against the trend gets more seeds before it is called non-monotonic", "[calibrate]") {
  // One-seed grid angles like a half-scale long-grain calibration's: 19.57, 17.92, 19.31, 21.65,
  // 22.66 deg for a response that rises, with about 1 deg of scatter and the target between the
  // last values. The fall at the second value is one draw, not the response.
  SearchSettings s;
  s.lo = 0.005, s.hi = 0.08, s.targetDeg = 21.0, s.toleranceDeg = 0.5, s.maxRuns = 30;
  CalibrationSearch search(s);
  SearchStep step = search.Start();
  REQUIRE(step.runs.size() == 5);
  const std::vector<double> first{19.57, 17.92, 19.31, 21.65, 22.66};
  std::vector<SearchRun> made;
  for (std::size_t i = 0; i < 5; ++i) made.push_back({step.runs[i].value, EFidelity::Full, step.runs[i].seed, first[i], "grid"});
  step = search.Next(made);
  REQUIRE(step.kind == SearchStep::EKind::Evaluate);
  CHECK(step.phase == "grid");
  REQUIRE(step.runs.size() == 2);
  CHECK(step.runs[0].value == made[0].value);
  CHECK(step.runs[1].value == made[1].value);
  CHECK(step.runs[0].seed > 3);  // a new fill at the same value
  // The rest from the rising response with random scatter: the search goes on to an answer.
  std::mt19937_64 random(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto angle = [&](double v) { return 18.8 + 4.0 * std::log10(v / 0.005) + normal(random); };
  for (int guard = 0; guard < 100 && step.kind == SearchStep::EKind::Evaluate; ++guard) {
    made.clear();
    for (const repose::PlannedRun& p : step.runs) made.push_back({p.value, step.fidelity, p.seed, angle(p.value), step.phase});
    step = search.Next(made);
  }
  INFO(step.error);
  CHECK(step.kind == SearchStep::EKind::Done);
}

TEST_CASE("a response that is flat or really turns is an error after the seeds that resolve it", "[calibrate]") {
  std::mt19937_64 random(9);
  std::normal_distribution<double> normal(0.0, 0.3);
  SearchSettings s;
  s.lo = 0.05, s.hi = 0.6, s.targetDeg = 15.0;
  {
    CalibrationSearch search(s);
    const SearchStep last = Drive(search, [&](double, EFidelity, std::uint64_t) { return 15.0 + normal(random); });
    REQUIRE(last.kind == SearchStep::EKind::Error);
    CHECK(last.error.find("moves the angle too little") != std::string::npos);
  }
  {
    CalibrationSearch search(s);
    const SearchStep last = Drive(search, [&](double v, EFidelity, std::uint64_t) {
      return 10.0 + 40.0 * std::fabs(v - 0.2) + normal(random);  // 16 deg at the ends, 10 at 0.2
    });
    REQUIRE(last.kind == SearchStep::EKind::Error);
    CHECK(last.error.find("not monotonic") != std::string::npos);
    CHECK(last.error.find("99% bound of the seed scatter") != std::string::npos);
  }
}

TEST_CASE("a budget ends the search with the interval it has, said as such", "[calibrate]") {
  SearchSettings s;
  s.lo = 0.0, s.hi = 0.0076, s.targetDeg = 17.0, s.toleranceDeg = 0.05, s.maxRuns = 18;
  CalibrationSearch search(s);
  std::mt19937_64 random(2);
  std::normal_distribution<double> normal(0.0, 0.6);
  const SearchStep last = Drive(search, [&](double v, EFidelity, std::uint64_t) { return 10.0 + 1570.0 * v + normal(random); });
  REQUIRE(last.kind == SearchStep::EKind::Done);
  const repose::CalibrationAnswer& a = *search.Answer();
  CHECK_FALSE(a.converged);
  CHECK(a.stopReason.find("run budget (18 runs)") != std::string::npos);
  CHECK(a.halfWidthDeg > 0.05);
  CHECK(a.ownAnglesDeg.size() == 3);

  CalibrationSearch stopped(s);
  SearchStep step = stopped.Start();
  std::vector<SearchRun> made;
  for (const repose::PlannedRun& p : step.runs) made.push_back({p.value, step.fidelity, p.seed, 10.0 + 1570.0 * p.value + normal(random), "grid"});
  step = stopped.Next(made);
  for (int i = 0; i < 3 && step.kind == SearchStep::EKind::Evaluate; ++i) {
    made.clear();
    for (const repose::PlannedRun& p : step.runs) made.push_back({p.value, step.fidelity, p.seed, 10.0 + 1570.0 * p.value + normal(random), step.phase});
    step = stopped.Next(made);
  }
  step = stopped.Stop("the CPU budget (1 h) ended");
  REQUIRE(step.kind == SearchStep::EKind::Evaluate);
  CHECK(step.phase == "answer");
  CHECK(stopped.Answer()->stopReason == "the CPU budget (1 h) ended");
}

TEST_CASE("a cheap level places the runs; the answer rests on the full runs and reports the offset", "[calibrate]") {
  SearchSettings s;
  s.lo = 0.0, s.hi = 0.0076, s.targetDeg = 17.0, s.toleranceDeg = 0.3, s.cheap = true;
  CalibrationSearch search(s);
  std::mt19937_64 random(4);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double truth = 0.0044;
  int cheapRuns = 0;
  const SearchStep last = Drive(search, [&](double v, EFidelity level, std::uint64_t) {
    const double du = v - truth;
    if (level == EFidelity::Cheap) return ++cheapRuns, 17.8 + 1100.0 * du + 0.5 * normal(random);  // high, flatter
    return 17.0 + 1570.0 * du + 0.3 * normal(random);
  });
  REQUIRE(last.kind == SearchStep::EKind::Done);
  const repose::CalibrationAnswer& a = *search.Answer();
  CHECK(cheapRuns >= 5);
  CHECK(a.lo95 < truth);
  CHECK(a.hi95 > truth);
  REQUIRE(a.cheapOffsetDeg);
  CHECK(*a.cheapOffsetDeg == Approx(0.8).margin(4.0 * a.cheapOffsetSeDeg + 0.05));
  CHECK(a.slopeDegPerUnit == Approx(1570.0).epsilon(0.35));
}

TEST_CASE("known runs join the fits and a run of the same scene counts once", "[calibrate]") {
  SearchSettings s;
  s.lo = 0.0, s.hi = 0.0076, s.targetDeg = 17.0;
  CalibrationSearch search(s);
  search.AddKnownRuns({{0.0, EFidelity::Full, 1, 10.0, "grid"}, {0.0044, EFidelity::Full, 7, 17.1, "round"}});
  REQUIRE(search.History().size() == 2);
  CHECK(search.History()[0].phase == "known");
  SearchStep step = search.Start();
  REQUIRE(step.runs.front().value == 0.0);
  REQUIRE(step.runs.front().seed == 1);
  std::vector<SearchRun> made;
  for (const repose::PlannedRun& p : step.runs) made.push_back({p.value, step.fidelity, p.seed, 10.0 + 1570.0 * p.value, "grid"});
  search.Next(made);
  int atZero = 0;
  for (const SearchRun& r : search.History()) atZero += r.value == 0.0 && r.seed == 1;
  CHECK(atZero == 1);
  CHECK(search.History().front().value == 0.0044);  // the other known run stays
}

TEST_CASE("values are snapped to 6 significant digits, the digits the runs are given", "[calibrate]") {
  CHECK(CalibrationSearch::Snap(0.0123456789) == 0.0123457);
  CHECK(CalibrationSearch::Snap(4.43e-3) == 0.00443);
  SearchSettings s;
  s.lo = 0.002, s.hi = 0.05;
  CalibrationSearch search(s);
  for (const repose::PlannedRun& p : search.Start().runs) CHECK(CalibrationSearch::Snap(p.value) == p.value);
}
