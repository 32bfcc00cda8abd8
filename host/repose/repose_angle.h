#pragma once
/// The angle of repose of a pile of grains (paper eqs. 4 and 5, docs/design.md section 4).
///
/// The pile is the largest cluster of grains linked sphere to sphere where the gap between two
/// sphere surfaces is below gapRatio x the mean of their radii (0.1: centre distance < 1.05 x the
/// sum of equal radii); every other grain is a stray and is left out. On the pile:
///   (x0, z0)  centre of the smallest circle around the pile's footprint on the floor,
///   y_max     highest sphere centre, x_max = max |x - x0|, z_max = max |z - z0|,
///   alpha_x = atan(y_max / x_max), alpha_z = atan(y_max / z_max), alpha = their mean.
/// Beside it, a robust angle: a least-squares line through the pile's surface profile (the highest
/// centre in each ring of one sphere diameter around (x0, z0)), over the rings between 15% and 85%
/// of the pile's radius, which leaves out the flat top and the one-grain-thick toe.
/// And two other readings of the paper's "maximal coordinates", to show what the reading decides:
/// alpha_top takes the height to the top of the highest sphere (y_max + its radius), and
/// alpha_com takes every maximum over the pile grains' centres of mass (the same as alpha for
/// single spheres; lower tips and shorter reach for two-sphere grains).

#include <cstdint>
#include <vector>

namespace repose {

struct PileSphere {
  double x = 0, y = 0, z = 0;  ///< centre; floor at y = 0 (unit: m)
  double radius = 0;           ///< (unit: m)
  std::int64_t grain = 0;      ///< which grain it belongs to
};

/// A grain's centre of mass (unit: m).
struct GrainCentre {
  double x = 0, y = 0, z = 0;
};

struct PileAngles {
  double alphaXDeg = 0, alphaZDeg = 0, alphaDeg = 0;  ///< (unit: deg)
  double yMax = 0, xMax = 0, zMax = 0;                ///< (unit: m)
  double x0 = 0, z0 = 0;                              ///< footprint centre (unit: m)
  double footprintRadius = 0;                         ///< radius of the circle around the footprint (unit: m)
  std::int64_t pileGrains = 0;
  std::int64_t excludedGrains = 0;
  double alphaFitDeg = 0;           ///< slope of the fitted surface line (unit: deg); 0 if too few rings
  std::int64_t fitRings = 0;        ///< rings used by the fit
  double fitSlope = 0, fitIntercept = 0;  ///< the line y = fitIntercept + fitSlope rho (unit: 1, m)
  double fitRhoMin = 0, fitRhoMax = 0;    ///< the radii it was fitted over (unit: m)
  double alphaTopDeg = 0;           ///< alpha with y_max + the radius of the highest sphere (unit: deg)
  double alphaComDeg = 0;           ///< alpha from the grains' centres of mass; 0 without them (unit: deg)
};

/// Measures the pile. `grains` is the number of distinct grain ids (0 .. grains-1); with
/// `centres` (one per grain) it also gives alphaComDeg; with `outInPile`, 1 for each sphere of the
/// pile and 0 for each stray, in the order of `spheres`.
PileAngles MeasurePileAngles(const std::vector<PileSphere>& spheres, std::int64_t grains, double gapRatio,
                             const std::vector<GrainCentre>* centres = nullptr,
                             std::vector<std::uint8_t>* outInPile = nullptr);

}  // namespace repose
