#pragma once
/// The confidence interval of a proportion from hits out of n trials (Wilson's score interval),
/// for coverage figures: it stays inside [0, 1] and keeps its level near 0 and 1.

#include <string>
#include <utility>

namespace repose {

/// The two-sided 95% interval of hits / n, as (lo, hi) fractions; (0, 1) when n is 0.
std::pair<double, double> WilsonInterval95(int hits, int n);

/// WilsonInterval95 in percent with one decimal, "lo-hi": how the coverage tables print it.
std::string WilsonPercentText95(int hits, int n);

}  // namespace repose
