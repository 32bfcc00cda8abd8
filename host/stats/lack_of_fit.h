#pragma once
/// The lack-of-fit test of a surface fit (surface_fit.h) against replicate runs: runs made at the
/// same place with different seeds scatter by the runs' own noise alone, whatever the response's
/// shape, so their scatter ("pure error") is what the fit's residuals must come down to if the
/// fitted shape is right. With SS_res the residual sum of squares of response i over the fit's n
/// runs (n - p degrees of freedom) and SS_pe the sum of squares within the replicate groups
/// (sum of n_g - 1 degrees of freedom),
///
///     F = [(SS_res - SS_pe) / (n - p - dof_pe)] / [SS_pe / dof_pe]  ~  F(n - p - dof_pe, dof_pe)
///
/// when the fit's shape holds (Draper and Smith, "Applied Regression Analysis", section 2.1); a
/// large F says the residuals hold a misfit the runs' noise does not explain, and a region drawn
/// from that fit covers less than it says.

#include <vector>

#include "stats/surface_fit.h"

namespace repose {

struct LackOfFit {
  bool tested = false;   ///< replicates left degrees of freedom on both sides
  double f = 0.0;
  double dofLackOfFit = 0.0, dofPure = 0.0;
  double p = 1.0;        ///< P(F > f) when the shape holds
  double pureSd = 0.0;   ///< one run's sd from the replicates alone
  double fitSd = 0.0;    ///< one run's sd from the fit's residuals
};

/// The test of `fit`'s response `response` over `points`, the very runs it was fitted to (places
/// equal to the last bit are replicates). Untested without replicates or without residual
/// degrees of freedom beyond them.
LackOfFit LackOfFitTest(const std::vector<SurfacePoint>& points, const SurfaceFit& fit, int response);

}  // namespace repose
