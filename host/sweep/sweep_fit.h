#pragma once
/// The quadratic of the paper's Table 3: alpha = a2 x^2 + a1 x + a0 over all runs, x = d / d_max,
/// fitted by least squares, with R^2 = 1 - SS_res / SS_tot (docs/design.md section 4).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace repose {

/// A fitted quadratic. The coefficients are empty when the data cannot fix a quadratic (fewer
/// than 3 distinct x); r2 is empty also when every y is the same (SS_tot = 0). `reason` says why.
struct QuadraticFit {
  std::optional<double> a2;    ///< (unit: deg)
  std::optional<double> a1;    ///< (unit: deg)
  std::optional<double> a0;    ///< (unit: deg)
  std::optional<double> r2;    ///< coefficient of determination (unit: 1)
  std::int64_t n = 0;          ///< points fitted
  std::int64_t distinctX = 0;  ///< distinct x among them
  std::string reason;          ///< empty when every field is set

  bool HasCurve() const { return a2.has_value(); }
  /// a2 x^2 + a1 x + a0 (unit: deg); only when HasCurve().
  double At(double x) const { return (*a2 * x + *a1) * x + *a0; }
};

/// Least-squares quadratic through (x[i], y[i]); x and y have the same length.
QuadraticFit FitQuadratic(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace repose
