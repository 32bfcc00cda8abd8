#include "stats/sample_stats.h"

#include <algorithm>
#include <cmath>

#include "stats/student_t.h"

namespace repose {

double SampleStats::Se() const { return n < 2 ? 0.0 : sd / std::sqrt(static_cast<double>(n)); }

SampleStats Summarise(const std::vector<double>& values) {
  SampleStats s;
  s.n = static_cast<std::int64_t>(values.size());
  if (values.empty()) return s;
  for (const double v : values) s.mean += v / static_cast<double>(values.size());
  double squares = 0.0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = values.size() < 2 ? 0.0 : std::sqrt(squares / static_cast<double>(values.size() - 1));
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}

MeanDifference Difference(const SampleStats& a, const SampleStats& b) {
  MeanDifference d;
  d.value = a.mean - b.mean;
  const double va = a.n < 2 ? 0.0 : a.Se() * a.Se();
  const double vb = b.n < 2 ? 0.0 : b.Se() * b.Se();
  d.se = std::sqrt(va + vb);
  // A side without a scatter estimate adds nothing to the error or its dof.
  std::vector<VarianceTerm> terms;
  if (a.n >= 2) terms.push_back({va, static_cast<double>(a.n - 1)});
  if (b.n >= 2) terms.push_back({vb, static_cast<double>(b.n - 1)});
  d.dof = SatterthwaiteDof(terms);
  return d;
}

double SatterthwaiteDof(const std::vector<VarianceTerm>& terms) {
  double sum = 0.0, denominator = 0.0, dofs = 0.0;
  for (const VarianceTerm& t : terms) {
    sum += t.variance;
    dofs += t.dof;
    if (t.variance > 0.0) denominator += t.variance * t.variance / t.dof;
  }
  return denominator > 0.0 ? sum * sum / denominator : dofs;
}

double MeanDifference::HalfWidth95() const { return StudentTTwoSided(0.95, dof) * se; }

}  // namespace repose
