// Least squares on the n x 3 Vandermonde matrix [x^2 x 1]. Column-pivoted Householder QR rather
// than the normal equations: it works on the matrix itself, so its error grows with cond(V), not
// cond(V)^2, and its rank estimate tells an underdetermined fit from a poorly scaled one.

#include "sweep/sweep_fit.h"

#include <algorithm>
#include <cmath>

// GCC 12 reports -Wmaybe-uninitialized inside Eigen's AVX-512 packet code once it is inlined here
// (a false positive: the location is GCC's own avx512fintrin.h, so the system-header rule does not
// catch it). The warning state is tracked by location, so it must be off where those headers are
// first read, that is, for this include; it is left off for the rest of this file, which has no
// other code that could trip it.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>

namespace repose {

namespace {

/// Distinct values after sorting; exact comparison, since the sweep's x values are computed the
/// same way for every seed of one d.
std::int64_t CountDistinct(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return static_cast<std::int64_t>(std::unique(values.begin(), values.end()) - values.begin());
}

}  // namespace

QuadraticFit FitQuadratic(const std::vector<double>& x, const std::vector<double>& y) {
  QuadraticFit fit;
  fit.n = static_cast<std::int64_t>(std::min(x.size(), y.size()));
  fit.distinctX = CountDistinct(std::vector<double>(x.begin(), x.begin() + fit.n));
  if (fit.distinctX < 3) {
    // Three coefficients need three distinct abscissae: with two, a whole family of parabolas
    // passes through the points' means, and any one of them would be an arbitrary choice.
    fit.reason = "a quadratic needs at least 3 distinct d/d_max values, got " + std::to_string(fit.distinctX);
    return fit;
  }

  const Eigen::Index rows = static_cast<Eigen::Index>(fit.n);
  Eigen::MatrixXd vandermonde(rows, 3);
  Eigen::VectorXd values(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const double xi = x[static_cast<std::size_t>(i)];
    vandermonde(i, 0) = xi * xi;
    vandermonde(i, 1) = xi;
    vandermonde(i, 2) = 1.0;
    values(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(vandermonde);
  const Eigen::Vector3d coefficients = qr.solve(values);
  fit.a2 = coefficients(0);
  fit.a1 = coefficients(1);
  fit.a0 = coefficients(2);

  const double mean = values.mean();
  const double ssTot = (values.array() - mean).square().sum();
  const double ssRes = (vandermonde * coefficients - values).squaredNorm();
  if (ssTot > 0.0) {
    fit.r2 = 1.0 - ssRes / ssTot;
  } else {
    fit.reason = "R^2 is undefined: every angle is the same (SS_tot = 0)";
  }
  return fit;
}

}  // namespace repose
