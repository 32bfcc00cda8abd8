#pragma once
/// plot.svg: angle of repose against d/d_max, our runs and fit beside the paper's (and our
/// top-of-grain reading with its fit, when the runs have it). Hand-written
/// SVG 1.1 that a browser shows as it is: no scripts, no external fonts or styles.

#include <string>
#include <vector>

#include "sweep/sweep_fit.h"
#include "sweep/sweep_table.h"

namespace repose {

struct PlotInput {
  std::vector<Table3Row> ours;   ///< our runs; each is a point at (dOverDmax, alphaMeanDeg)
  QuadraticFit ourFit;           ///< drawn when it has a curve; otherwise the legend says why not
  QuadraticFit ourTopFit;        ///< the fit of our top-of-grain reading; drawn with its points when any run has it
  std::vector<Table3Row> paper;  ///< the paper's runs
  QuadraticFit paperFit;         ///< the paper's printed quadratic
  std::string note;              ///< one line under the title (settings of the sweep); may be empty
};

/// The whole SVG document.
std::string PlotSvgText(const PlotInput& input);

}  // namespace repose
