#pragma once
/// A noisy response y(u) = f(u) + e, e ~ N(0, sigma^2), fitted near one point by least squares to a
/// line or a parabola, with sigma pooled from the residuals and, where one is known, a prior
/// estimate of it; then inverted: which u are consistent with a target value of f. For a line the
/// inversion is Fieller's interval for the root; for a parabola the same test, point by point.

#include <optional>
#include <utility>
#include <vector>

namespace repose {

/// An earlier estimate of the scatter: its standard deviation and degrees of freedom (0: none).
struct ScatterPrior {
  double sd = 0.0;
  double dof = 0.0;
};

/// A least-squares polynomial in u of degree 1 or 2, about a centre and a scale of u (for
/// conditioning), with its pooled scatter.
struct ResponseFit {
  int degree = 0;             ///< 0: no fit (too few runs or distinct u)
  int runs = 0;
  double centre = 0.0, scale = 1.0;
  double coef[3] = {0.0, 0.0, 0.0};  ///< in t = (u - centre) / scale
  double xtxInv[3][3] = {};          ///< (X'X)^-1 in t
  double residualSd = 0.0;    ///< of the fit alone (0 with no residual degrees of freedom)
  double residualDof = 0.0;   ///< runs - coefficients
  double sd = 0.0;            ///< pooled with the prior: sqrt((nu s^2 + nu0 s0^2) / (nu + nu0))
  double dof = 0.0;           ///< nu + nu0; 0: the scatter is unknown and no interval exists

  double Predict(double u) const;
  double Slope(double u) const;     ///< df/du
  double VarPredict(double u) const;  ///< variance of Predict(u) (unit: y^2), with sd
};

/// Fits the (u, y) pairs: a parabola when they hold at least `quadraticFrom` runs at four or more
/// distinct u, else a line (two distinct u at least), else no fit (degree 0). The parabola is
/// kept even where its curvature is not told from zero: a line chosen by a test is biased at the
/// root by the curvature the test missed, and the coverage shows it.
ResponseFit FitResponse(const std::vector<std::pair<double, double>>& uy, ScatterPrior prior, int quadraticFrom = 6);

/// The same with the degree given (1 or 2; fewer distinct u than it needs: no fit).
ResponseFit FitPolynomial(const std::vector<std::pair<double, double>>& uy, ScatterPrior prior, int degree);

/// The set of u in [uMin, uMax] where the target is consistent with the fit at `level`:
/// (f(u) - target)^2 <= t^2 (Var f(u) + targetSd^2), t the two-sided Student quantile at the fit's
/// degrees of freedom; the connected part of it around the root of f nearest `near`.
struct RootInterval {
  bool found = false;       ///< f crosses the target in [uMin, uMax] (or comes within the test of it)
  double root = 0.0;        ///< the root of f - target nearest `near` (or the closest approach)
  double lo = 0.0, hi = 0.0;
  bool loBounded = false;   ///< false: the set runs to uMin (the runs cannot bound it there)
  bool hiBounded = false;
};
RootInterval InvertResponse(const ResponseFit& fit, double target, double targetSd, double level, double uMin, double uMax,
                            double near);

}  // namespace repose
