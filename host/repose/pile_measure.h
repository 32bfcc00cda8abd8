#pragma once
/// What the repose test measures of the fill before the lift and of the final pile: MeasurePile and
/// MeasureFillInTube (repose/repose_protocol.h) find them, the run report carries them into
/// result.json.

#include <cstdint>
#include <optional>
#include <vector>

namespace repose {

/// The repose test's measures of the final pile (docs/design.md section 4); all empty for other scenes.
struct PileMeasure {
  std::optional<double> alphaXDeg;              ///< atan(y_max / x_max) (unit: deg)
  std::optional<double> alphaZDeg;              ///< atan(y_max / z_max) (unit: deg)
  std::optional<double> alphaDeg;               ///< mean of the two (unit: deg)
  std::optional<double> pileHeight;             ///< y_max, highest grain centre of the pile (unit: m)
  std::optional<double> xMax;                   ///< largest |x - x0| over the pile (unit: m)
  std::optional<double> zMax;                   ///< largest |z - z0| over the pile (unit: m)
  std::optional<std::int64_t> excludedGrains;   ///< strays left out of the pile
  std::optional<std::int64_t> pileGrains;       ///< grains in the pile
  std::optional<double> x0;                     ///< centre of the pile's footprint (unit: m)
  std::optional<double> z0;
  std::optional<double> footprintRadius;        ///< radius of the circle around the footprint (unit: m)
  std::optional<double> alphaFitDeg;            ///< robust angle: fitted surface line (unit: deg)
  std::optional<double> alphaTopDeg;            ///< alpha with y_max to the top of the highest sphere (unit: deg)
  std::optional<double> alphaComDeg;            ///< alpha from the grains' centres of mass (unit: deg)
  std::optional<double> pileTopHeight;          ///< mean of the highest grain tops near the pile's centre (unit: m)
  std::optional<double> footprintDiameter;      ///< diameter of the pile's footprint on the floor (unit: m)
  std::optional<double> strayShare;             ///< excludedGrains over all grains (unit: 1)
  /// The same angle under other stray rules: (pile_gap_ratio, alpha_deg, excluded grains), the
  /// last with no exclusion at all; shows how much the rule decides (docs/repose-test.md).
  struct GapVariant {
    double gapRatio;
    double alphaDeg;
    std::int64_t excludedGrains;
  };
  std::vector<GapVariant> byGap;
};

/// The repose test's fill in the tube at settle_time, just before the lift (repose/repose_measures.h);
/// all empty for other scenes and for a run resumed from a checkpoint taken after settle_time.
struct FillMeasure {
  std::optional<double> massKg;       ///< grains' mass inside the tube (unit: kg)
  std::optional<double> heightM;      ///< mean height of the fill's top surface over the inner disc (unit: m)
  std::optional<double> bulkDensity;  ///< massKg / (tube cross-section x heightM) (unit: kg/m^3)
};

/// How the grains spread over the floor while the tube lifts (repose/front_spread.h): the front's
/// radius at fixed times from the lift's start, and its half time; empty for other scenes.
struct FrontMeasure {
  std::vector<double> timeS;            ///< after the lift starts (unit: s)
  std::vector<double> radiusM;          ///< R_f at each time (unit: m)
  std::optional<double> halfTimeS;      ///< R_f halfway from its start to its end (unit: s)
};

}  // namespace repose
