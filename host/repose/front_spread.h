#pragma once
/// How fast the grains spread over the floor while the tube lifts (docs/repose-test.md, "The
/// front's spread"): a reading of the test's dynamics, beside the final pile's statics, for a
/// parameter that acts while grains roll (rolling friction) more than where they rest.
///
///   front radius   R_f(t): the radius of the disc the floor layer covers about the tube's axis,
///                  the footprint's rule (repose_measures.h) without the pile rule, since there is
///                  no pile yet: rho_90 / sqrt(0.9) + r over the spheres whose centres lie at most
///                  1.5 radii above the floor (resting on it, or rolling over it), rho their
///                  horizontal distances from the axis, r their mean radius;
///   half time      the time after the lift starts at which R_f first reaches halfway from its value
///                  at the start to its value at the end of the run, linear between samples: the
///                  front's own time scale, which a steeper final pile does not set.

#include <optional>
#include <vector>

#include "repose/repose_angle.h"

namespace repose {

/// The most samples of R_f a run takes: its reading's interval stretches so that the lift's time
/// needs one fewer, and the end takes the last (a checkpoint holds them all).
inline constexpr int cFrontSamples = 64;

/// Height above the floor, in sphere radii, up to which a centre counts in the floor layer.
inline constexpr double cFloorLayerRadii = 1.5;

/// R_f of `spheres` about the axis x = z = 0 (unit: m); 0 when none lies on the floor.
double FrontRadius(const std::vector<PileSphere>& spheres);

/// One reading of R_f, `timeS` after the lift starts.
struct FrontSample {
  double timeS = 0.0;    ///< (unit: s)
  double radiusM = 0.0;  ///< (unit: m)
};

/// The half time of samples in time order (unit: s); none with fewer than two samples or a front
/// that does not advance.
std::optional<double> SpreadHalfTime(const std::vector<FrontSample>& samples);

}  // namespace repose
