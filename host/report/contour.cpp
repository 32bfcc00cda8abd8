#include "report/contour.h"

#include <cmath>

namespace repose {

std::vector<std::array<double, 4>> ContourSegments(const std::vector<double>& field, int nx, int ny, double level) {
  std::vector<std::array<double, 4>> out;
  const auto at = [&](int i, int j) {
    const double v = field[static_cast<std::size_t>(j) * nx + i];
    return std::isfinite(v) ? v : INFINITY;
  };
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      // The corners counter-clockwise from (i, j), and where each edge crosses the level.
      const double x[4] = {double(i), double(i + 1), double(i + 1), double(i)};
      const double y[4] = {double(j), double(j), double(j + 1), double(j + 1)};
      const double v[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      std::vector<std::array<double, 2>> cuts;
      for (int e = 0; e < 4; ++e) {
        const int f = (e + 1) % 4;
        const bool a = v[e] < level, b = v[f] < level;
        if (a == b) continue;
        double s = 0.5;
        if (std::isfinite(v[e]) && std::isfinite(v[f])) s = (level - v[e]) / (v[f] - v[e]);
        cuts.push_back({x[e] + s * (x[f] - x[e]), y[e] + s * (y[f] - y[e])});
      }
      // Two cuts: one segment; four (a saddle): pair them in edge order.
      for (std::size_t c = 0; c + 1 < cuts.size(); c += 2) out.push_back({cuts[c][0], cuts[c][1], cuts[c + 1][0], cuts[c + 1][1]});
    }
  return out;
}

}  // namespace repose
