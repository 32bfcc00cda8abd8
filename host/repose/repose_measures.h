#pragma once
/// The repose test's other lab readings (docs/repose-test.md, "Other measurements"): the poured
/// bulk density of the fill in the tube just before it lifts, and the pile's top height and
/// footprint diameter at the end. Each is read from sphere centres the way a lab reads it: a level
/// laid on the fill's top surface, a gauge on the pile's apex, a ruler across its base.
///
/// Fill (at settle_time, the tube still standing on the floor, axis y through (0, 0)):
///   fill mass   the mass of the grains whose centre of mass is inside the tube (radially within
///               its inner radius R, between the floor and the tube's top),
///   fill height the mean over occupied cells of the highest sphere top (centre height + radius) in
///               each cell of a square grid of side 2 sphere diameters (4 r), centred on the axis,
///               taking the spheres of those grains whose centres lie within 0.8 R of the axis,
///   bulk density fill mass / (pi R^2 x fill height).
/// Pile (at the end, on the pile of MeasurePileAngles):
///   centre      the mean (x, z) of the pile's bottom-layer spheres (centre at most one radius above
///               the pile's lowest centre): the footprint's centre of area, which a thin toe moves
///               little (the smallest circle's centre (x0, z0) moves by half the toe's length),
///   top height  the mean of the 3 highest grain tops (a grain's top: its highest sphere top) among
///               the pile's spheres whose centres lie within 2 sphere diameters of the centre
///               horizontally,
///   footprint   2 (rho_90 / sqrt(0.9) + r): rho_90 is the 90% quantile of the horizontal distance
///               of the bottom-layer spheres from the centre; for centres spread evenly over a disc
///               of radius R_c the share within rho is (rho / R_c)^2, so rho_90 / sqrt(0.9) reads
///               R_c, and + r reaches the grains' outer edge. A thin toe beyond the last tenth of
///               the bottom layer moves it little.

#include <cstdint>
#include <optional>
#include <vector>

#include "repose/repose_angle.h"

namespace repose {

/// Cell side of the fill's surface grid and radius of the pile's apex disc, in sphere diameters.
inline constexpr double cFillCellDiameters = 2.0;
/// Share of the tube's inner radius over which the fill's surface is read.
inline constexpr double cFillInnerShare = 0.8;
/// Grains whose tops are averaged for the pile's top height.
inline constexpr int cPileTopGrains = 3;
/// Share of the bottom layer inside the footprint's quantile radius.
inline constexpr double cFootprintShare = 0.9;

/// One grain's centre of mass and mass.
struct GrainMass {
  double x = 0, y = 0, z = 0;  ///< (unit: m)
  double mass = 0;             ///< (unit: kg)
};

struct FillReading {
  double massKg = 0;          ///< grains' mass inside the tube (unit: kg)
  double heightM = 0;         ///< mean top surface height over the inner disc (unit: m)
  double bulkDensity = 0;     ///< massKg / (pi R^2 heightM) (unit: kg/m^3); 0 when heightM is 0
  std::int64_t grains = 0;    ///< grains counted in massKg
  std::int64_t cells = 0;     ///< occupied cells averaged for heightM
};

/// The fill in a tube of inner radius `tubeRadius` and height `tubeHeight` standing on y = 0
/// around the y axis. `spheres[k].grain` indexes `grains`.
FillReading MeasureFill(const std::vector<PileSphere>& spheres, const std::vector<GrainMass>& grains,
                        double tubeRadius, double tubeHeight);

struct PileReading {
  double centreX = 0, centreZ = 0;  ///< the footprint's centre of area (unit: m)
  double topHeightM = 0;            ///< mean of the highest grain tops near the centre (unit: m)
  double footprintDiameterM = 0;    ///< diameter of the footprint on the floor (unit: m)
  std::int64_t topGrains = 0;       ///< grains averaged for topHeightM
  std::int64_t bottomSpheres = 0;   ///< bottom-layer spheres behind footprintDiameterM
};

/// The radius of the disc that centres at distances `rho` (not empty) from its middle cover, out to
/// the spheres' edge: rho_90 / sqrt(0.9) + meanRadius (the footprint's rule above).
double DiscRadius(std::vector<double> rho, double meanRadius);

/// The pile's top height and footprint; `inPile` (one per sphere, 1 for the pile) is
/// MeasurePileAngles's.
PileReading MeasurePileExtent(const std::vector<PileSphere>& spheres, const std::vector<std::uint8_t>& inPile);

}  // namespace repose
