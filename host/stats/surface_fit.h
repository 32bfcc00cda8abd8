#pragma once
/// Several noisy responses of two variables, y_i(u) = f_i(u) + e_i, fitted together by least
/// squares to a plane or a full quadratic in u = (u1, u2) over the same runs: one design for every
/// response, so the coefficients share (X'X)^-1 and the residuals give the responses' joint
/// scatter, their covariance matrix with n - p degrees of freedom.

#include <array>
#include <vector>

namespace repose {

/// One run: where it was made, and every response it gave.
struct SurfacePoint {
  std::array<double, 2> u{};
  std::vector<double> y;
};

struct SurfaceFit {
  int degree = 0;      ///< 0: no fit; 1: a plane (3 terms); 2: a quadratic (6 terms)
  int terms = 0;
  int responses = 0;
  int runs = 0;
  std::array<double, 2> centre{}, scale{1.0, 1.0};  ///< t = (u - centre) / scale, for conditioning
  std::vector<std::vector<double>> coef;             ///< [response][term], in t
  std::vector<std::vector<double>> xtxInv;           ///< (X'X)^-1 in t, terms x terms
  std::vector<std::vector<double>> covariance;       ///< the residuals' [i][j] (unit: y_i y_j)
  double dof = 0.0;                                  ///< runs - terms: the covariance's degrees of freedom

  std::vector<double> Predict(const std::array<double, 2>& u) const;
  /// d f_i / d u_j at u: [response][variable].
  std::vector<std::array<double, 2>> Gradient(const std::array<double, 2>& u) const;
  /// x(u)' (X'X)^-1 x(u): the variance of a fitted value at u in units of one run's.
  double Leverage(const std::array<double, 2>& u) const;
  /// The residual standard deviation of response i.
  double Sd(int i) const;
};

/// The fit of the given degree (1 or 2), or no fit (degree 0) when the points hold fewer distinct
/// places or runs than its terms need, or the places do not span both variables.
SurfaceFit FitSurface(const std::vector<SurfacePoint>& points, int degree);

/// A quadratic when the points hold six distinct places and at least `quadraticFrom` runs, else a
/// plane.
SurfaceFit FitSurfaceAuto(const std::vector<SurfacePoint>& points, int quadraticFrom);

}  // namespace repose
