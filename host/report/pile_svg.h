#pragma once
/// pile.svg: a picture of the final pile that shows why its angles differ. Left, the side profile:
/// every sphere at (distance from the pile's centre, height), strays in grey, the two lines of the
/// paper's max-coordinate rule (to x_max and z_max) and the fitted surface line, each with its
/// angle. Right, the top view of the footprint with the enclosing circle. Spheres hidden behind
/// others at the drawing's resolution are left out, so the file stays small at 20,000 spheres.

#include <cstdint>
#include <string>
#include <vector>

#include "repose/repose_angle.h"

namespace repose {

/// `inPile`: one flag per sphere (MeasurePileAngles' outInPile); `title`: one line at the top.
std::string PileSvgText(const std::vector<PileSphere>& spheres, const std::vector<std::uint8_t>& inPile,
                        const PileAngles& angles, const std::string& title);

}  // namespace repose
