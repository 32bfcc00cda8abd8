// The calibration's root finding on synthetic angle functions (no DEM): the root, its interval,
// the stopping rule, the cheap-then-full confirmation and the error cases.

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "calibrate/calibration_search.h"

namespace {

using repose::CalibrationPoint;
using repose::CalibrationSearch;
using repose::EFidelity;
using repose::SearchSettings;
using repose::SearchStep;

/// Angle of a value at a fidelity for one seed (unit: deg).
using AngleFunction = std::function<double(double value, EFidelity fidelity, int seed)>;

/// Seed noise of exactly 0.15 deg standard deviation over seeds 1, 2, 3.
double Noise(int seed) { return 0.15 * (seed - 2); }

/// Like rolling friction: the angle rises with log10 of the value, 6 deg a decade.
double Rolling(double value, EFidelity fidelity, int seed) {
  return 12.0 + 6.0 * std::log10(value / 0.002) + Noise(seed) + (fidelity == EFidelity::Cheap ? 0.6 : 0.0);
}

struct Outcome {
  SearchStep last;
  std::vector<double> values;  ///< every value run, in order
  int cheapValues = 0;
  int fullValues = 0;
};

Outcome Drive(CalibrationSearch& search, const AngleFunction& angle, int seeds = 3) {
  Outcome out;
  SearchStep step = search.Start();
  for (int round = 0; round < 40 && step.kind == SearchStep::EKind::Evaluate; ++round) {
    std::vector<CalibrationPoint> points;
    for (const double v : step.values) {
      CalibrationPoint p;
      p.value = v;
      p.fidelity = step.fidelity;
      for (int s = 1; s <= seeds; ++s) p.anglesDeg.push_back(angle(v, step.fidelity, s));
      points.push_back(p);
      out.values.push_back(v);
      (step.fidelity == EFidelity::Cheap ? out.cheapValues : out.fullValues)++;
    }
    step = search.Next(points);
  }
  out.last = step;
  return out;
}

SearchSettings RollingSettings() {
  SearchSettings s;
  s.lo = 0.002, s.hi = 0.05;
  s.targetDeg = Rolling(0.013, EFidelity::Full, 2);  // 16.88 deg, off the grid
  s.toleranceDeg = 0.1;
  return s;
}

}  // namespace

TEST_CASE("a log-scale calibration recovers the value within its interval and stops by the rule", "[calibrate]") {
  CalibrationSearch search(RollingSettings());
  REQUIRE(repose::LogScale(search.Settings()));
  const Outcome out = Drive(search, Rolling);
  REQUIRE(out.last.kind == SearchStep::EKind::Done);
  const repose::CalibrationAnswer& a = *search.Answer();
  CHECK(a.converged);
  CHECK(a.confirmed);
  CHECK(a.intervalLo < 0.013);
  CHECK(a.intervalHi > 0.013);
  CHECK(a.value == Approx(0.013).epsilon(0.03));
  // One seed mean's SE (0.15 / sqrt 3) and the slope, 6 deg a decade at 0.013.
  CHECK(a.seDeg == Approx(0.15 / std::sqrt(3.0)).epsilon(1e-9));
  CHECK(a.slopeDegPerUnit == Approx(6.0 / (0.013 * std::log(10.0))).epsilon(0.05));
  // Every value near the root pools its seeds into the line, so the interval is narrower than one
  // value's +-2 SE over the slope, but not narrower than all of them pooled.
  const double oneValue = 4.0 * a.seDeg / a.slopeDegPerUnit;
  const double nearRoot = static_cast<double>(out.values.size() - 5 + 2);  // the grid bracket's ends and the refinements
  CHECK(a.intervalHi - a.intervalLo < oneValue);
  CHECK(a.intervalHi - a.intervalLo > oneValue / std::sqrt(nearRoot) * 0.99);
  // The grid (5) and a few Illinois steps, not a fine grid.
  CHECK(out.values.size() <= 9);
  CHECK(out.cheapValues == 0);
}

TEST_CASE("the stopping rule: a tolerance wider than the grid's bracket stops at the grid", "[calibrate]") {
  SearchSettings s = RollingSettings();
  s.toleranceDeg = 5.0;
  CalibrationSearch search(s);
  const Outcome out = Drive(search, Rolling);
  REQUIRE(out.last.kind == SearchStep::EKind::Done);
  CHECK(out.values.size() == 5);
  CHECK(search.Answer()->toleranceLo < search.Answer()->intervalLo);
}

TEST_CASE("the same angles give the same values: a resumed calibration replans what it ran", "[calibrate]") {
  CalibrationSearch a(RollingSettings()), b(RollingSettings());
  CHECK(Drive(a, Rolling).values == Drive(b, Rolling).values);
}

TEST_CASE("cheap runs find the bracket, the answer is confirmed at the scene's own settings", "[calibrate]") {
  SearchSettings s = RollingSettings();
  s.cheap = true;
  s.toleranceDeg = 0.25;
  CalibrationSearch search(s);
  // The cheap fidelity reads 0.6 deg high: its answer misses at full fidelity, a secant step with
  // its slope brackets the target, and Illinois at full fidelity finishes.
  const Outcome out = Drive(search, Rolling);
  REQUIRE(out.last.kind == SearchStep::EKind::Done);
  const repose::CalibrationAnswer& a = *search.Answer();
  CHECK(a.fidelity == EFidelity::Full);
  CHECK(a.confirmed);
  CHECK(a.intervalLo < 0.013);
  CHECK(a.intervalHi > 0.013);
  CHECK(out.cheapValues >= 5);
  CHECK(out.fullValues >= 2);
  CHECK(out.fullValues <= 5);
  // A cheap fidelity without bias: the first confirmation is the answer.
  CalibrationSearch unbiased(s);
  const Outcome fair = Drive(unbiased, [](double v, EFidelity, int seed) { return Rolling(v, EFidelity::Full, seed); });
  REQUIRE(fair.last.kind == SearchStep::EKind::Done);
  CHECK(fair.fullValues == 1);
  CHECK(unbiased.Answer()->confirmed);
}

TEST_CASE("a linear range: static friction, angle falling with the value", "[calibrate]") {
  SearchSettings s;
  s.lo = 0.1, s.hi = 0.9;
  const auto falling = [](double v, EFidelity, int seed) { return 30.0 - 15.0 * v + Noise(seed); };
  s.targetDeg = 30.0 - 15.0 * 0.37;
  s.toleranceDeg = 0.05;
  CalibrationSearch search(s);
  REQUIRE_FALSE(repose::LogScale(s));
  const Outcome out = Drive(search, falling);
  REQUIRE(out.last.kind == SearchStep::EKind::Done);
  CHECK(search.Answer()->value == Approx(0.37).margin(0.01));
  CHECK(search.Answer()->slopeDegPerUnit == Approx(-15.0).epsilon(0.01));
  CHECK(search.Answer()->intervalLo < 0.37);
  CHECK(search.Answer()->intervalHi > 0.37);
}

TEST_CASE("a target outside the range's angles is an error that shows the curve", "[calibrate]") {
  SearchSettings s = RollingSettings();
  s.targetDeg = 40.0;
  CalibrationSearch search(s);
  const Outcome out = Drive(search, Rolling);
  REQUIRE(out.last.kind == SearchStep::EKind::Error);
  CHECK(out.last.error.find("the target 40.00 deg lies outside the angles over the range (12.00 to 20.39 deg): widen --range") !=
        std::string::npos);
  CHECK(out.last.error.find("The angle so far: 0.002: 12.00 deg; ") != std::string::npos);
}

TEST_CASE("a parameter that barely moves the angle is an error", "[calibrate]") {
  SearchSettings s = RollingSettings();
  CalibrationSearch search(s);
  const Outcome out = Drive(search, [](double v, EFidelity, int seed) { return 15.0 + 0.01 * v + Noise(seed); });
  REQUIRE(out.last.kind == SearchStep::EKind::Error);
  CHECK(out.last.error.find("moves the angle too little over its range") != std::string::npos);
}

TEST_CASE("an angle that is not monotonic in the parameter is an error", "[calibrate]") {
  SearchSettings s = RollingSettings();
  CalibrationSearch search(s);
  // Rises, then falls by 3 deg in the middle of the range, then rises again.
  const auto bumpy = [](double v, EFidelity f, int seed) {
    return Rolling(v, f, seed) - (v > 0.005 && v < 0.015 ? 6.0 : 0.0);
  };
  const Outcome out = Drive(search, bumpy);
  REQUIRE(out.last.kind == SearchStep::EKind::Error);
  CHECK(out.last.error.find("not monotonic") != std::string::npos);
}

TEST_CASE("values are snapped to 6 significant digits, the digits the runs are given", "[calibrate]") {
  CHECK(CalibrationSearch::Snap(0.0044721359549995) == 0.00447214);
  CHECK(CalibrationSearch::Snap(0.1) == 0.1);
}

TEST_CASE("the full-scale rolling-friction round trip, replayed: the answer's interval holds the true value", "[calibrate]") {
  // The angles of the full-scale round trip (docs/results/calibration/rolling_friction_d3.8):
  // the paper's d = 3.8 mm scene, target 15.8132 deg = its own 3-seed mean at rolling friction
  // 0.01; cheap = one seed at the scene's own settings. The cheap bracket ended between two single
  // runs 0.16 deg apart and the confirmation came 0.19 deg low, within the 0.25 deg tolerance. Taking
  // that bracket's slope alone for the confirmation's value gives 0.00658, interval 0.0057 to
  // 0.0076, without 0.01; the line fitted to every run near the answer holds it.
  const auto angle = [](double v, EFidelity fidelity, int seed) {
    if (fidelity == EFidelity::Cheap) {
      if (v == 0.002) return 14.983529778580072;
      if (v == 0.00584804) return 15.705890673088504;
      if (v == 0.0170998) return 16.334159130400693;
      if (v == 0.05) return 19.27444735216175;
      if (v == 0.00702444) return 15.873030222442054;
    } else if (v == 0.00657846) {
      const double seeds[] = {15.627777114825541, 15.496265602100621, 15.722277700668123};
      return seeds[seed - 1];
    }
    FAIL("the replay asks for a value the round trip did not run: " << v << (fidelity == EFidelity::Cheap ? " cheap" : " full"));
    return 0.0;
  };
  SearchSettings s;
  s.lo = 0.002, s.hi = 0.05;
  s.targetDeg = 15.813215;
  s.toleranceDeg = 0.25;
  s.gridPoints = 4;
  s.cheap = true;
  CalibrationSearch search(s);
  SearchStep step = search.Start();
  while (step.kind == SearchStep::EKind::Evaluate) {
    std::vector<CalibrationPoint> points;
    for (const double v : step.values) {
      CalibrationPoint p;
      p.value = v;
      p.fidelity = step.fidelity;
      for (int seed = 1; seed <= (step.fidelity == EFidelity::Cheap ? 1 : 3); ++seed) p.anglesDeg.push_back(angle(v, step.fidelity, seed));
      points.push_back(p);
    }
    step = search.Next(points);
  }
  REQUIRE(step.kind == SearchStep::EKind::Done);
  const repose::CalibrationAnswer& a = *search.Answer();
  CHECK(a.confirmed);
  CHECK(a.intervalLo < 0.01);
  CHECK(a.intervalHi > 0.01);
  // The confirmation read low, so the root lies above it.
  CHECK(a.value > 0.00657846);
}
