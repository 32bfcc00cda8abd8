#pragma once
/// The statistical model of a calibration to several measurements at once
/// (docs/calibration-statistics.md, "Two parameters"): every run gives a vector of measurements
/// m(u) + e, e ~ N(0, Sigma) independent between runs, u = (u1, u2) the two parameters (each the
/// value or its log10), m smooth (a plane, or a quadratic once the runs carry one). The fit pools
/// Sigma, the measurements' covariance (their scatter and correlation), from its residuals. A lab
/// value y (each with its own standard uncertainty) is consistent with u when
///
///     T(u) = r' S(u)^-1 r <= T^2_crit,   r = m_hat(u) - y,   S(u) = h(u) Sigma_hat + Sigma_lab,
///
/// h(u) the fit's leverage at u and T^2_crit Hotelling's critical value for k measurements with the
/// fit's degrees of freedom: the two-dimensional form of the one-parameter interval's inversion
/// (with one measurement it is that test). The region is that set of u.

#include <array>
#include <string>
#include <vector>

#include "stats/surface_fit.h"

namespace repose {

/// One measured value to match: a result.json key, the lab's value and its standard uncertainty.
struct JointTarget {
  std::string name;   ///< "alpha_deg", "bulk_density_kg_m3", ...
  double value = 0.0;
  double sd = 0.0;
};

using Point2 = std::array<double, 2>;

/// The region of u the targets are consistent with, over a box, read on a lattice.
struct JointRegion {
  bool found = false;        ///< some u in the box passes the 95% test
  Point2 estimate{};         ///< where T is least (the parameters' estimate), in u
  double statistic = 0.0;    ///< T at the estimate
  double critical95 = 0.0, critical68 = 0.0;
  Point2 lo95{}, hi95{}, lo68{}, hi68{};  ///< the bounding box of the set's part that holds the estimate
  std::array<bool, 2> lo95Bounded{}, hi95Bounded{};  ///< false: that part runs to the box's edge
  bool band = false;         ///< the part reaches the box's edge at two places far apart: the targets do not fix both
  std::vector<double> predicted;                 ///< m_hat at the estimate
  std::vector<std::array<double, 2>> jacobian;   ///< d m_i / d u_j at the estimate
  double condition = 0.0;    ///< JointSeparation's at the estimate (inf: the measurements move together)
  Point2 linearHalfWidth95{};  ///< of u from the Jacobian and S at the estimate (inf: singular)
  double linearCorrelation = 0.0;
  Point2 boxLo{}, boxHi{};
  int lattice = 0;
  std::vector<double> statistics;  ///< T on the lattice, row by row in u2 (lattice x lattice)
};

/// How well the measurements tell the two parameters apart near a point, from their gradients
/// (d m_i / d u_j) and one run's covariance, over ranges of u.
struct JointSeparation {
  double angleDeg = 0.0;     ///< between the first two measurements' gradients, each u scaled by its range (90: independent)
  double condition = 0.0;    ///< of the gradients scaled by the ranges, each row to unit length (1: orthogonal; inf: parallel)
  Point2 halfWidth95{};      ///< of u from an n-run mean of the lab, the fit's own error aside (inf: not fixed)
};
JointSeparation SeparationOf(const std::vector<std::array<double, 2>>& gradient, const std::vector<std::vector<double>>& covariance,
                             const Point2& range, int labRuns);

class JointModel {
 public:
  /// `fit` holds one response per target, in the targets' order.
  JointModel(SurfaceFit fit, std::vector<JointTarget> targets, Point2 boxLo, Point2 boxHi);

  const SurfaceFit& Fit() const { return mFit; }
  const std::vector<JointTarget>& Targets() const { return mTargets; }
  const Point2& BoxLo() const { return mLo; }
  const Point2& BoxHi() const { return mHi; }
  bool Usable() const;  ///< a fit with enough degrees of freedom for the test
  double Statistic(const Point2& u) const;
  double Critical(double level) const;
  /// The region on a lattice x lattice grid over the box; the estimate nearest `near` among
  /// equally good places.
  JointRegion Region(int lattice, const Point2& near) const;

 private:
  SurfaceFit mFit;
  std::vector<JointTarget> mTargets;
  Point2 mLo, mHi;
};

}  // namespace repose
