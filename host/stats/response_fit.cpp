// Least squares by the normal equations in a centred, scaled coordinate (Eigen), and the
// inversion of the fitted response by marching out from the root and bisecting each edge.

#include "stats/response_fit.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Dense>

#include "stats/student_t.h"

namespace repose {

namespace {

double Basis(int k, double t) { return k == 0 ? 1.0 : (k == 1 ? t : t * t); }

}  // namespace

double ResponseFit::Predict(double u) const {
  const double t = (u - centre) / scale;
  double y = 0.0;
  for (int k = 0; k <= degree; ++k) y += coef[k] * Basis(k, t);
  return y;
}

double ResponseFit::Slope(double u) const {
  const double t = (u - centre) / scale;
  return (coef[1] + (degree == 2 ? 2.0 * coef[2] * t : 0.0)) / scale;
}

double ResponseFit::VarPredict(double u) const {
  const double t = (u - centre) / scale;
  double v = 0.0;
  for (int i = 0; i <= degree; ++i)
    for (int j = 0; j <= degree; ++j) v += Basis(i, t) * xtxInv[i][j] * Basis(j, t);
  return v * sd * sd;
}

ResponseFit FitResponse(const std::vector<std::pair<double, double>>& uy, ScatterPrior prior, int quadraticFrom) {
  std::set<double> distinct;
  for (const auto& [u, y] : uy) distinct.insert(u);
  const bool parabola = distinct.size() >= 4 && static_cast<int>(uy.size()) >= quadraticFrom;
  return FitPolynomial(uy, prior, parabola ? 2 : 1);
}

ResponseFit FitPolynomial(const std::vector<std::pair<double, double>>& uy, ScatterPrior prior, int degree) {
  ResponseFit fit;
  std::set<double> distinct;
  double lo = INFINITY, hi = -INFINITY, sum = 0.0;
  for (const auto& [u, y] : uy) distinct.insert(u), lo = std::min(lo, u), hi = std::max(hi, u), sum += u;
  const int n = static_cast<int>(uy.size());
  fit.runs = n;
  if (static_cast<int>(distinct.size()) < degree + 1) return fit;
  fit.degree = degree;
  fit.centre = sum / n;
  fit.scale = 0.5 * (hi - lo);
  const int p = fit.degree + 1;
  Eigen::MatrixXd x(n, p);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    const double t = (uy[i].first - fit.centre) / fit.scale;
    for (int k = 0; k < p; ++k) x(i, k) = Basis(k, t);
    y(i) = uy[i].second;
  }
  const Eigen::MatrixXd inv = (x.transpose() * x).inverse();
  const Eigen::VectorXd beta = inv * (x.transpose() * y);
  for (int k = 0; k < p; ++k) {
    fit.coef[k] = beta(k);
    for (int j = 0; j < p; ++j) fit.xtxInv[k][j] = inv(k, j);
  }
  const double rss = (y - x * beta).squaredNorm();
  fit.residualDof = n - p;
  fit.residualSd = fit.residualDof > 0 ? std::sqrt(rss / fit.residualDof) : 0.0;
  fit.dof = fit.residualDof + prior.dof;
  fit.sd = fit.dof > 0.0 ? std::sqrt((rss + prior.dof * prior.sd * prior.sd) / fit.dof) : 0.0;
  return fit;
}

RootInterval InvertResponse(const ResponseFit& fit, double target, double targetSd, double level, double uMin, double uMax,
                            double near) {
  RootInterval r;
  if (fit.degree == 0 || fit.dof <= 0.0) return r;
  // The root nearest `near`, or where f comes closest to the target.
  const double g0 = fit.coef[0] - target, g1 = fit.coef[1], g2 = fit.degree == 2 ? fit.coef[2] : 0.0;
  std::vector<double> roots;  // in t
  if (g2 == 0.0) {
    if (g1 != 0.0) roots.push_back(-g0 / g1);
  } else {
    const double disc = g1 * g1 - 4.0 * g2 * g0;
    if (disc >= 0.0) {
      const double q = -0.5 * (g1 + std::copysign(std::sqrt(disc), g1));
      roots.push_back(q / g2);
      if (q != 0.0) roots.push_back(g0 / q);
    } else {
      roots.push_back(-g1 / (2.0 * g2));  // the vertex: the closest approach
    }
  }
  if (roots.empty()) return r;
  double best = INFINITY;
  for (const double t : roots) {
    const double u = std::clamp(fit.centre + fit.scale * t, uMin, uMax);
    if (std::fabs(u - near) < std::fabs(best - near)) best = u;
  }
  r.root = best;
  const double tq = StudentTTwoSided(level, fit.dof);
  const auto inside = [&](double u) {
    const double g = fit.Predict(u) - target;
    return g * g <= tq * tq * (fit.VarPredict(u) + targetSd * targetSd);
  };
  if (!inside(r.root)) return r;  // a clamped or closest-approach root the runs reject
  r.found = true;
  const double step = (uMax - uMin) / 1000.0;  // finer than any gap of a two-piece Fieller set worth seeing
  const auto edge = [&](double direction, bool& bounded) {
    double in = r.root;
    for (;;) {
      const double out = std::clamp(in + direction * step, uMin, uMax);
      if (out == in) {
        bounded = false;
        return in;
      }
      if (!inside(out)) {
        double a = in, b = out;
        for (int i = 0; i < 60; ++i) {
          const double m = 0.5 * (a + b);
          (inside(m) ? a : b) = m;
        }
        bounded = true;
        return 0.5 * (a + b);
      }
      in = out;
    }
  };
  r.lo = edge(-1.0, r.loBounded);
  r.hi = edge(+1.0, r.hiBounded);
  return r;
}

}  // namespace repose
