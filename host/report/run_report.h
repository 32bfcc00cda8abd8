#pragma once
/// What one run did: the numbers behind result.json and the summary on stdout.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/capacity.h"
#include "dem/world.h"
#include "repose/pile_measure.h"

namespace repose {

/// How a run ended; main() maps it to the exit code (0, 130, 3).
/// Refused: a setup check on the built scene (docs/stability.md) said the run would be
/// meaningless; nothing was stepped, and result.json says why (so a batch can record it).
enum class ERunEnd { Completed, Interrupted, Failed, Refused };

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
  FrontMeasure front;
  PileMeasure pile;
  std::vector<std::string> files;   ///< files written in the output directory, by name
};

}  // namespace repose
