#pragma once
/// The stability map's pictures: one SVG per impact kind, precision and radius ratio, a panel per
/// (G, e) and in each panel a cell per (step fraction, impact speed), coloured by the restitution
/// error and marked with the guard that caught it.

#include <string>
#include <vector>

#include "stability_impact.h"

namespace stability {

struct Cell {
  CellInput input;
  CellResult result;
  /// The restitution of the same impact at a fine step (cFineFraction T_R): the contact law's own
  /// answer, so that result.restitution / fineRestitution - 1 is the error the step alone makes.
  double fineRestitution = 0.0;
  double stepError = 0.0;  ///< |result.restitution / fineRestitution - 1|; 0 when neither rebounds
};

struct MapAxes {
  std::vector<double> shearModuli, restitutions, speeds, dtFractions;
};

/// The SVG of the cells of one kind, precision and radius ratio.
std::string HeatMapSvg(const std::vector<Cell>& cells, const MapAxes& axes, EImpactKind kind,
                       dem::EPrecision precision, double radiusRatio, const std::string& buildConfig);

}  // namespace stability
