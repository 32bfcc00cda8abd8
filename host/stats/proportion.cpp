#include "stats/proportion.h"

#include <cmath>
#include <cstdio>

namespace repose {

std::pair<double, double> WilsonInterval95(int hits, int n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959964, p = static_cast<double>(hits) / n, d = 1.0 + z * z / n;
  const double c = (p + z * z / (2.0 * n)) / d, h = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / d;
  return {c - h, c + h};
}

std::string WilsonPercentText95(int hits, int n) {
  const auto [lo, hi] = WilsonInterval95(hits, n);
  char text[64];
  std::snprintf(text, sizeof text, "%.1f-%.1f", 100.0 * lo, 100.0 * hi);
  return text;
}

}  // namespace repose
