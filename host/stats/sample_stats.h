#pragma once
/// A sample's mean, scatter and range, and the difference of two sample means with its standard
/// error (Welch): what a table of repeated runs needs to say how far apart two settings are.

#include <cstdint>
#include <vector>

namespace repose {

struct SampleStats {
  std::int64_t n = 0;
  double mean = 0.0;
  double sd = 0.0;   ///< sample standard deviation (n - 1); 0 for n < 2
  double min = 0.0, max = 0.0;

  /// Standard error of the mean, sd / sqrt(n); 0 for n < 2.
  double Se() const;
};

/// The stats of `values`; n = 0 and zeros for none.
SampleStats Summarise(const std::vector<double>& values);

/// a.mean - b.mean, its standard error sqrt(se_a^2 + se_b^2), and the Welch-Satterthwaite degrees
/// of freedom of that error. Without a scatter estimate on either side (n < 2 for both) se = 0 and
/// dof = 0: the difference is a number with no interval.
struct MeanDifference {
  double value = 0.0;
  double se = 0.0;
  double dof = 0.0;

  bool HasInterval() const { return dof > 0.0; }
  /// Half-width of the two-sided 95% interval, t_{0.975, dof} x se; only when HasInterval().
  double HalfWidth95() const;
};

MeanDifference Difference(const SampleStats& a, const SampleStats& b);

/// One independent variance estimate of a sum of them, with its degrees of freedom.
struct VarianceTerm {
  double variance = 0.0;
  double dof = 0.0;
};

/// Welch-Satterthwaite degrees of freedom of the sum of `terms`: (sum v)^2 / sum (v^2 / dof); the
/// sum of the dofs when every variance is 0 (no scatter, so the t quantile does not matter), 0 for none.
double SatterthwaiteDof(const std::vector<VarianceTerm>& terms);

}  // namespace repose
