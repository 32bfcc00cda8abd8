#pragma once
/// What the repose test measures of the final pile: MeasurePile (repose/repose_protocol.h) finds
/// it, the run report carries it into result.json.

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
  /// The same angle under other stray rules: (pile_gap_ratio, alpha_deg, excluded grains), the
  /// last with no exclusion at all; shows how much the rule decides (docs/repose-test.md).
  struct GapVariant {
    double gapRatio;
    double alphaDeg;
    std::int64_t excludedGrains;
  };
  std::vector<GapVariant> byGap;
};

}  // namespace repose
