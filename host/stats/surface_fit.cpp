// Least squares by a QR decomposition of the design in centred, scaled coordinates (Eigen).

#include "stats/surface_fit.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Dense>

namespace repose {

namespace {

/// The design row at t: 1, t1, t2 (a plane), then t1^2, t1 t2, t2^2 (a quadratic).
std::array<double, 6> Basis(const std::array<double, 2>& t) {
  return {1.0, t[0], t[1], t[0] * t[0], t[0] * t[1], t[1] * t[1]};
}

int TermsOf(int degree) { return degree == 1 ? 3 : 6; }

}  // namespace

std::vector<double> SurfaceFit::Predict(const std::array<double, 2>& u) const {
  const std::array<double, 6> x = Basis({(u[0] - centre[0]) / scale[0], (u[1] - centre[1]) / scale[1]});
  std::vector<double> y(responses, 0.0);
  for (int i = 0; i < responses; ++i)
    for (int k = 0; k < terms; ++k) y[i] += coef[i][k] * x[k];
  return y;
}

std::vector<std::array<double, 2>> SurfaceFit::Gradient(const std::array<double, 2>& u) const {
  const double t1 = (u[0] - centre[0]) / scale[0], t2 = (u[1] - centre[1]) / scale[1];
  std::vector<std::array<double, 2>> g(responses);
  for (int i = 0; i < responses; ++i) {
    const std::vector<double>& c = coef[i];
    double d1 = c[1], d2 = c[2];
    if (degree == 2) d1 += 2.0 * c[3] * t1 + c[4] * t2, d2 += c[4] * t1 + 2.0 * c[5] * t2;
    g[i] = {d1 / scale[0], d2 / scale[1]};
  }
  return g;
}

double SurfaceFit::Leverage(const std::array<double, 2>& u) const {
  const std::array<double, 6> x = Basis({(u[0] - centre[0]) / scale[0], (u[1] - centre[1]) / scale[1]});
  double h = 0.0;
  for (int a = 0; a < terms; ++a)
    for (int b = 0; b < terms; ++b) h += x[a] * xtxInv[a][b] * x[b];
  return h;
}

double SurfaceFit::Sd(int i) const { return std::sqrt(std::max(0.0, covariance[i][i])); }

SurfaceFit FitSurface(const std::vector<SurfacePoint>& points, int degree) {
  SurfaceFit fit;
  const int n = static_cast<int>(points.size());
  fit.runs = n;
  if (n == 0 || (degree != 1 && degree != 2)) return fit;
  const int p = TermsOf(degree);
  std::set<std::array<double, 2>> places;
  std::array<double, 2> lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  for (const SurfacePoint& q : points) {
    places.insert(q.u);
    for (int j = 0; j < 2; ++j) lo[j] = std::min(lo[j], q.u[j]), hi[j] = std::max(hi[j], q.u[j]);
  }
  if (static_cast<int>(places.size()) < p || n <= p || !(hi[0] > lo[0]) || !(hi[1] > lo[1])) return fit;
  const int k = static_cast<int>(points.front().y.size());
  Eigen::MatrixXd x(n, p), y(n, k);
  for (int j = 0; j < 2; ++j) fit.centre[j] = 0.5 * (lo[j] + hi[j]), fit.scale[j] = 0.5 * (hi[j] - lo[j]);
  for (int r = 0; r < n; ++r) {
    const std::array<double, 6> row = Basis({(points[r].u[0] - fit.centre[0]) / fit.scale[0],
                                             (points[r].u[1] - fit.centre[1]) / fit.scale[1]});
    for (int a = 0; a < p; ++a) x(r, a) = row[a];
    for (int i = 0; i < k; ++i) y(r, i) = points[r].y[i];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < p) return fit;  // the places do not determine every term (all on one line, say)
  const Eigen::MatrixXd beta = qr.solve(y);
  const Eigen::MatrixXd inv = (x.transpose() * x).inverse();
  const Eigen::MatrixXd residual = y - x * beta;
  fit.degree = degree, fit.terms = p, fit.responses = k;
  fit.dof = n - p;
  const Eigen::MatrixXd cov = residual.transpose() * residual / fit.dof;
  fit.coef.assign(k, std::vector<double>(p));
  fit.xtxInv.assign(p, std::vector<double>(p));
  fit.covariance.assign(k, std::vector<double>(k));
  for (int i = 0; i < k; ++i) {
    for (int a = 0; a < p; ++a) fit.coef[i][a] = beta(a, i);
    for (int j = 0; j < k; ++j) fit.covariance[i][j] = cov(i, j);
  }
  for (int a = 0; a < p; ++a)
    for (int b = 0; b < p; ++b) fit.xtxInv[a][b] = inv(a, b);
  return fit;
}

SurfaceFit FitSurfaceAuto(const std::vector<SurfacePoint>& points, int quadraticFrom) {
  std::set<std::array<double, 2>> places;
  for (const SurfacePoint& q : points) places.insert(q.u);
  if (places.size() >= 6 && static_cast<int>(points.size()) >= quadraticFrom) {
    SurfaceFit quadratic = FitSurface(points, 2);
    if (quadratic.degree == 2) return quadratic;
  }
  return FitSurface(points, 1);
}

}  // namespace repose
