// The test statistic by a small dense solve (Eigen), the region by flood fill on a lattice over
// the box and again on a finer one over the part found, so that a region smaller than a lattice
// cell still gets its true extent.

#include "calibrate/joint_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "stats/f_distribution.h"

namespace repose {

namespace {

constexpr double cInf = std::numeric_limits<double>::infinity();

/// T on an n x n lattice over [lo, hi], row by row in u2.
struct Lattice {
  Point2 lo{}, hi{};
  int n = 0;
  std::vector<double> t;
  Point2 At(int i, int j) const {
    return {lo[0] + (hi[0] - lo[0]) * i / (n - 1), lo[1] + (hi[1] - lo[1]) * j / (n - 1)};
  }
  double& T(int i, int j) { return t[static_cast<std::size_t>(j) * n + i]; }
  double T(int i, int j) const { return t[static_cast<std::size_t>(j) * n + i]; }
};

Lattice Evaluate(const JointModel& m, Point2 lo, Point2 hi, int n) {
  Lattice l{lo, hi, n, std::vector<double>(static_cast<std::size_t>(n) * n)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) l.T(i, j) = m.Statistic(l.At(i, j));
  return l;
}

/// The least T over the other parameter at u_a = x, sought near `y` (within `reach` of it: a
/// lattice, then a golden-section search about its best point), so that a walk along a follows
/// one valley of T and not another part of the set. Returns T and where it is least.
std::pair<double, double> Profile(const JointModel& m, int a, double x, double y, double reach, const Point2& lo, const Point2& hi) {
  const int b = 1 - a, n = 17;
  const auto at = [&](double v) {
    Point2 u{};
    u[a] = x, u[b] = v;
    return m.Statistic(u);
  };
  const double from = std::max(lo[b], y - reach), to = std::min(hi[b], y + reach);
  double best = INFINITY, bestY = y;
  const double cell = (to - from) / (n - 1);
  for (int j = 0; j < n; ++j) {
    const double v = from + cell * j, t = at(v);
    if (t < best) best = t, bestY = v;
  }
  double p = std::max(from, bestY - cell), q = std::min(to, bestY + cell);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = q - g * (q - p), d = p + g * (q - p), tc = at(c), td = at(d);
  for (int i = 0; i < 25; ++i) {
    if (tc < td) q = d, d = c, td = tc, c = q - g * (q - p), tc = at(c);
    else p = c, c = d, tc = td, d = p + g * (q - p), td = at(d);
  }
  if (tc < best) best = tc, bestY = c;
  if (td < best) best = td, bestY = d;
  return {best, bestY};
}

/// How far the region reaches from the estimate along parameter a, each way: a walk in lattice
/// steps that follows the valley of T over the other parameter until it passes the critical
/// value, then bisection. A region thinner than a lattice cell keeps its true extent.
struct Reach {
  double lo = 0.0, hi = 0.0;
  bool loBounded = false, hiBounded = false;
};

Reach ReachAlong(const JointModel& m, int a, const Point2& estimate, double critical, const Point2& lo, const Point2& hi, int lattice) {
  Reach reach;
  const int b = 1 - a;
  const double step = (hi[a] - lo[a]) / (lattice - 1), reachB = 8.0 * (hi[b] - lo[b]) / (lattice - 1);
  for (const int dir : {-1, 1}) {
    const double end = dir < 0 ? lo[a] : hi[a];
    double inside = estimate[a], outside = NAN, y = estimate[b];
    while (std::isnan(outside)) {
      const double x = dir < 0 ? std::max(end, inside - step) : std::min(end, inside + step);
      const auto [t, at] = Profile(m, a, x, y, reachB, lo, hi);
      if (t > critical) outside = x;
      else if (x == end) break;
      else inside = x, y = at;
    }
    const bool bounded = !std::isnan(outside);
    if (bounded) {
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (inside + outside);
        (Profile(m, a, mid, y, reachB, lo, hi).first > critical ? outside : inside) = mid;
      }
    } else {
      inside = end;
    }
    (dir < 0 ? reach.lo : reach.hi) = inside;
    (dir < 0 ? reach.loBounded : reach.hiBounded) = bounded;
  }
  return reach;
}

}  // namespace

JointSeparation SeparationOf(const std::vector<std::array<double, 2>>& gradient, const std::vector<std::vector<double>>& covariance,
                             const Point2& range, int labRuns) {
  JointSeparation out;
  const int k = static_cast<int>(gradient.size());
  out.condition = cInf, out.halfWidth95 = {cInf, cInf};
  if (k < 2) return out;
  Eigen::MatrixXd unit(k, 2), j(k, 2), sigma(k, k);
  for (int i = 0; i < k; ++i) {
    const double g0 = gradient[i][0] * range[0], g1 = gradient[i][1] * range[1], n = std::hypot(g0, g1);
    unit(i, 0) = n > 0.0 ? g0 / n : 0.0, unit(i, 1) = n > 0.0 ? g1 / n : 0.0;
    j(i, 0) = gradient[i][0], j(i, 1) = gradient[i][1];
    for (int b = 0; b < k; ++b) sigma(i, b) = covariance[i][b] / labRuns;
  }
  const double cosine = std::fabs(unit(0, 0) * unit(1, 0) + unit(0, 1) * unit(1, 1));
  out.angleDeg = std::acos(std::min(1.0, cosine)) * 180.0 / std::acos(-1.0);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(unit).singularValues();
  if (sv(1) > 1e-12) out.condition = sv(0) / sv(1);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(sigma);
  if (ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() > 0.0) {
    const Eigen::Matrix2d information = j.transpose() * ldlt.solve(j);
    if (std::fabs(information.determinant()) > 1e-300) {
      const Eigen::Matrix2d cov = information.inverse();
      if (cov(0, 0) > 0.0 && cov(1, 1) > 0.0) out.halfWidth95 = {1.959964 * std::sqrt(cov(0, 0)), 1.959964 * std::sqrt(cov(1, 1))};
    }
  }
  return out;
}

JointModel::JointModel(SurfaceFit fit, std::vector<JointTarget> targets, Point2 boxLo, Point2 boxHi)
    : mFit(std::move(fit)), mTargets(std::move(targets)), mLo(boxLo), mHi(boxHi) {}

bool JointModel::Usable() const {
  return mFit.degree > 0 && mFit.responses == static_cast<int>(mTargets.size()) && mFit.dof >= mFit.responses + 1.0;
}

double JointModel::Critical(double level) const {
  return HotellingCritical(level, static_cast<int>(mTargets.size()), mFit.dof);
}

double JointModel::Statistic(const Point2& u) const {
  const int k = static_cast<int>(mTargets.size());
  const std::vector<double> m = mFit.Predict(u);
  const double h = mFit.Leverage(u);
  const auto s = [&](int i, int j) {
    return h * mFit.covariance[i][j] + (i == j ? mTargets[i].sd * mTargets[i].sd : 0.0);
  };
  if (k == 1) {
    const double r = m[0] - mTargets[0].value, v = s(0, 0);
    return v > 0.0 ? r * r / v : cInf;
  }
  if (k == 2) {  // the common case, solved in closed form
    const double r0 = m[0] - mTargets[0].value, r1 = m[1] - mTargets[1].value;
    const double a = s(0, 0), b = s(0, 1), d = s(1, 1), det = a * d - b * b;
    if (!(a > 0.0 && det > 0.0)) return cInf;
    return (d * r0 * r0 - 2.0 * b * r0 * r1 + a * r1 * r1) / det;
  }
  Eigen::MatrixXd sm(k, k);
  Eigen::VectorXd r(k);
  for (int i = 0; i < k; ++i) {
    r(i) = m[i] - mTargets[i].value;
    for (int j = 0; j < k; ++j) sm(i, j) = s(i, j);
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(sm);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0.0)) return cInf;
  return r.dot(ldlt.solve(r));
}

JointRegion JointModel::Region(int lattice, const Point2& near) const {
  JointRegion region;
  region.boxLo = mLo, region.boxHi = mHi, region.lattice = lattice;
  if (!Usable()) return region;
  region.critical95 = Critical(0.95);
  region.critical68 = Critical(0.68);
  const Lattice coarse = Evaluate(*this, mLo, mHi, lattice);
  region.statistics = coarse.t;
  // The estimate: the lattice's least T (the nearest to `near` among ties), refined twice on a
  // finer lattice about it.
  Point2 best = near;
  double bestT = cInf, bestD = cInf;
  Lattice search = coarse;
  for (int pass = 0; pass < 3; ++pass) {
    for (int j = 0; j < search.n; ++j)
      for (int i = 0; i < search.n; ++i) {
        const Point2 u = search.At(i, j);
        const double d = std::hypot((u[0] - near[0]) / (mHi[0] - mLo[0]), (u[1] - near[1]) / (mHi[1] - mLo[1]));
        const double t = search.T(i, j);
        if (t < bestT - 1e-12 || (std::fabs(t - bestT) <= 1e-12 && d < bestD)) best = u, bestT = t, bestD = d;
      }
    Point2 lo{}, hi{};
    for (int a = 0; a < 2; ++a) {
      const double cell = (search.hi[a] - search.lo[a]) / (search.n - 1);
      lo[a] = std::max(mLo[a], best[a] - cell), hi[a] = std::min(mHi[a], best[a] + cell);
    }
    search = Evaluate(*this, lo, hi, 21);
  }
  region.estimate = best;
  region.statistic = bestT;
  region.predicted = mFit.Predict(best);
  region.jacobian = mFit.Gradient(best);
  region.found = bestT <= region.critical95;
  if (region.found) {
    // The region's extent along each parameter is the set where its profile passes the test,
    // which a region thinner than a lattice cell keeps too. A region that runs to both ends of a
    // range is a band: the targets do not fix that parameter within it.
    const double c68 = std::max(region.critical68, bestT);
    for (int a = 0; a < 2; ++a) {
      const Reach r95 = ReachAlong(*this, a, best, region.critical95, mLo, mHi, lattice);
      const Reach r68 = ReachAlong(*this, a, best, c68, mLo, mHi, lattice);
      region.lo95[a] = r95.lo, region.hi95[a] = r95.hi, region.lo68[a] = r68.lo, region.hi68[a] = r68.hi;
      region.lo95Bounded[a] = r95.loBounded, region.hi95Bounded[a] = r95.hiBounded;
      region.band = region.band || (!r95.loBounded && !r95.hiBounded);
    }
  }
  // The Jacobian scaled by one run's sd and the box: how many sds each measurement moves over it.
  const int k = static_cast<int>(mTargets.size());
  Eigen::MatrixXd j(k, 2), s(k, k);
  const double h = mFit.Leverage(best);
  for (int i = 0; i < k; ++i) {
    for (int a = 0; a < 2; ++a) j(i, a) = region.jacobian[i][a];
    for (int b = 0; b < k; ++b) s(i, b) = h * mFit.covariance[i][b] + (i == b ? mTargets[i].sd * mTargets[i].sd : 0.0);
  }
  region.condition = SeparationOf(region.jacobian, mFit.covariance, {mHi[0] - mLo[0], mHi[1] - mLo[1]}, 1).condition;
  const Eigen::Matrix2d information = j.transpose() * s.ldlt().solve(j);
  region.linearHalfWidth95 = {cInf, cInf};
  if (std::fabs(information.determinant()) > 1e-300) {
    const Eigen::Matrix2d cov = information.inverse();
    if (cov(0, 0) > 0.0 && cov(1, 1) > 0.0) {
      const double c = std::sqrt(region.critical95);
      region.linearHalfWidth95 = {c * std::sqrt(cov(0, 0)), c * std::sqrt(cov(1, 1))};
      region.linearCorrelation = cov(0, 1) / std::sqrt(cov(0, 0) * cov(1, 1));
    }
  }
  return region;
}

}  // namespace repose
