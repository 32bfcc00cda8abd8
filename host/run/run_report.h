#pragma once
/// What one run did: the numbers behind result.json and the summary on stdout.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/capacity.h"
#include "dem/world.h"

namespace repose {

/// How a run ended; main() maps it to the exit code (0, 130, 3).
/// Refused: a setup check on the built scene (docs/stability.md) said the run would be
/// meaningless; nothing was stepped, and result.json says why (so a batch can record it).
enum class ERunEnd { Completed, Interrupted, Failed, Refused };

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

struct RunReport {
  ERunEnd end = ERunEnd::Completed;
  std::string failure;              ///< dem::Describe(status) or the watchdog's line when end == Failed
  /// What failed: "step" (a StepStatus), or the watchdog's "overlap", "speed", "non_finite", "energy".
  std::string failureQuantity;
  int stopSignal = 0;               ///< SIGINT or SIGTERM when end == Interrupted
  /// FNV-1a over every body's position, velocity and angular velocity at the end, by stable id (the
  /// tests' golden state hash): equal for runs that end in the same bits, on any thread count.
  std::uint64_t stateHash = 0;
  std::optional<std::int64_t> resumedAtStep;  ///< the checkpoint's step, for a resumed run
  std::int64_t checkpointsWritten = 0;
  double checkpointSeconds = 0.0;   ///< wall time writing them (unit: s)
  std::size_t checkpointBytes = 0;  ///< the size of one (unit: bytes)
  std::int64_t watchdogChecks = 0;  ///< checks the watchdog made (run/watchdog.h)
  double watchdogSeconds = 0.0;     ///< wall-clock time of those checks, outside wallSeconds (unit: s)
  std::int64_t grains = 0;          ///< rigid bodies
  std::int64_t spheres = 0;         ///< component spheres
  std::int64_t walls = 0;
  std::int64_t steps = 0;           ///< steps taken
  std::int64_t plannedSteps = 0;    ///< steps to reach the duration
  double dt = 0.0;                  ///< (unit: s)
  double simulated = 0.0;           ///< simulated time reached (unit: s)
  double wallSeconds = 0.0;         ///< wall-clock time of the stepping alone (unit: s)
  double cpuSeconds = 0.0;          ///< CPU time of the stepping, all threads (unit: s)
  double setupSeconds = 0.0;        ///< wall-clock time of building the world (unit: s)
  int threads = 1;
  std::size_t arenaBytes = 0;       ///< bytes of the world's block in use
  dem::Capacity capacity;           ///< what the world was sized for
  dem::PeakUsage peak;              ///< high-water marks, to size a capacity
  std::int64_t neighbourRebuilds = 0;
  double kineticEnergy = 0.0;       ///< at the end (unit: J)
  bool stoppedAtRest = false;       ///< ended before the duration by simulation.rest_speed
  std::optional<double> restRmsSpeed;  ///< the grains' RMS speed at the last rest check (unit: m/s)
  FillMeasure fill;
  PileMeasure pile;
  std::vector<std::string> files;   ///< files written in the output directory, by name
};

}  // namespace repose
