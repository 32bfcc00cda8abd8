#pragma once
/// Contour lines of a field sampled on a regular lattice (marching squares), for the plots of a
/// fitted surface or a region: segments in lattice coordinates (i along x, j along y), which the
/// plot maps to its axes.

#include <array>
#include <vector>

namespace repose {

/// The segments (i1, j1, i2, j2) where the field crosses `level`; `field` holds nx x ny values
/// row by row in j. Non-finite values count as above every level.
std::vector<std::array<double, 4>> ContourSegments(const std::vector<double>& field, int nx, int ny, double level);

}  // namespace repose
