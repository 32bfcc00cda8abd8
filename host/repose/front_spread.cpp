#include "repose/front_spread.h"

#include <algorithm>
#include <cmath>

#include "repose/repose_measures.h"

namespace repose {

double FrontRadius(const std::vector<PileSphere>& spheres) {
  std::vector<double> rho;
  double radiusSum = 0.0;
  for (const PileSphere& s : spheres) {
    if (s.y > cFloorLayerRadii * s.radius) continue;
    rho.push_back(std::hypot(s.x, s.z));
    radiusSum += s.radius;
  }
  if (rho.empty()) return 0.0;
  return DiscRadius(rho, radiusSum / static_cast<double>(rho.size()));
}

std::optional<double> SpreadHalfTime(const std::vector<FrontSample>& samples) {
  if (samples.size() < 2) return std::nullopt;
  const double start = samples.front().radiusM, end = samples.back().radiusM;
  if (!(end > start)) return std::nullopt;
  const double half = start + 0.5 * (end - start);
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const FrontSample &a = samples[k - 1], &b = samples[k];
    if (b.radiusM < half) continue;
    const double share = (half - a.radiusM) / (b.radiusM - a.radiusM);
    return a.timeS + share * (b.timeS - a.timeS);
  }
  return std::nullopt;  // unreachable: the last sample is at or past half
}

}  // namespace repose
