#pragma once
/// One cell of the stability map (docs/stability.md, "The stability map"): a single binary impact
/// built through the public kernel API, stepped one step at a time until the bodies separate, with
/// the host's guards run on it exactly as `repose run` runs them.

#include <cstdint>
#include <string>

#include "dem/scene_desc.h"

namespace stability {

/// The three impacts the map covers.
enum class EImpactKind {
  SphereSphere,  ///< two spheres head on, zero total momentum
  SphereWall,    ///< one sphere onto the plane y = 0
  ClumpWall,     ///< a two-sphere grain (spheres of radius R, centres R apart, axis level) onto the plane
};

const char* KindName(EImpactKind kind);

/// The inputs of one cell.
struct CellInput {
  EImpactKind kind = EImpactKind::SphereSphere;
  dem::EPrecision precision = dem::EPrecision::Double;
  double shearModulus = 3.0e7;  ///< G of the one material (unit: Pa)
  double restitution = 0.1;     ///< the e asked for (unit: 1)
  double speed = 1.0;           ///< normal approach speed (unit: m/s)
  double dtFraction = 0.25;     ///< the step as a fraction of the Rayleigh step T_R
  double radiusRatio = 1.0;     ///< larger over smaller radius (sphere-sphere only)
  double touchPhase = 0.37;     ///< how far into a step the first touch falls (0 .. 1)
};

/// What came out of one cell.
struct CellResult {
  double dt = 0.0;              ///< (unit: s)
  double rayleighStep = 0.0;    ///< T_R (unit: s)
  double stepsPerContact = 0.0; ///< Hertz contact time at `speed` (elastic, Johnson) over dt
  bool touched = false;         ///< the bodies overlapped at some step
  bool separated = false;       ///< ... and came apart before the step cap
  double restitution = 0.0;     ///< rebound normal speed / approach speed (NaN without separation)
  double restitutionError = 0.0;   ///< |measured / asked - 1|
  double maxOverlapRatio = 0.0; ///< largest overlap over the smaller radius, from the positions
  double energyRatio = 0.0;     ///< kinetic energy at the end / at the start (e^2 expected)
  bool energyCreated = false;   ///< energyRatio > 1.001
  bool refused = false;         ///< CheckContactResolution threw InputError
  std::string watchdog;         ///< quantity the run loop's watchdog (every 200 steps) stopped on, or ""
  std::int64_t watchdogStep = -1;
  std::string watchdogDense;    ///< the same guards checked at every step, or ""
  std::string kernelStatus;     ///< a step that did not return Ok, described; or ""
  std::int64_t steps = 0;
};

CellResult RunCell(const CellInput& input);

/// The worse of two runs of one cell at different touch phases: the larger restitution error, and
/// the worst of every other column (any guard, the deepest overlap, the larger energy ratio).
CellResult Worst(const CellResult& a, const CellResult& b);

}  // namespace stability
