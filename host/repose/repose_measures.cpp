// The fill's bulk density and height, the pile's top height and footprint (repose_measures.h).

#include "repose/repose_measures.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <utility>

namespace repose {

namespace {

double LargestRadius(const std::vector<PileSphere>& spheres) {
  double r = 0.0;
  for (const PileSphere& s : spheres) r = std::max(r, s.radius);
  return r;
}

}  // namespace

FillReading MeasureFill(const std::vector<PileSphere>& spheres, const std::vector<GrainMass>& grains,
                        double tubeRadius, double tubeHeight) {
  FillReading out;
  std::vector<std::uint8_t> inside(grains.size(), 0);
  for (std::size_t g = 0; g < grains.size(); ++g) {
    const GrainMass& c = grains[g];
    if (std::hypot(c.x, c.z) < tubeRadius && c.y >= 0.0 && c.y <= tubeHeight) {
      inside[g] = 1;
      out.massKg += c.mass;
      ++out.grains;
    }
  }
  const double side = cFillCellDiameters * 2.0 * LargestRadius(spheres);
  if (side <= 0.0) return out;
  // Cells centred on the axis: cell (0, 0) spans [-side/2, side/2) in x and z.
  const auto cellOf = [side](double v) { return static_cast<std::int64_t>(std::floor(v / side + 0.5)); };
  std::map<std::pair<std::int64_t, std::int64_t>, double> top;
  const double inner = cFillInnerShare * tubeRadius;
  for (const PileSphere& s : spheres) {
    if (inside[static_cast<std::size_t>(s.grain)] == 0 || std::hypot(s.x, s.z) > inner) continue;
    const auto key = std::make_pair(cellOf(s.x), cellOf(s.z));
    const auto found = top.find(key);
    if (found == top.end()) top.emplace(key, s.y + s.radius);
    else found->second = std::max(found->second, s.y + s.radius);
  }
  double sum = 0.0;
  for (const auto& [key, height] : top) sum += height;
  out.cells = static_cast<std::int64_t>(top.size());
  if (out.cells == 0) return out;
  out.heightM = sum / static_cast<double>(out.cells);
  out.bulkDensity = out.massKg / (std::numbers::pi * tubeRadius * tubeRadius * out.heightM);
  return out;
}

PileReading MeasurePileExtent(const std::vector<PileSphere>& spheres, const std::vector<std::uint8_t>& inPile) {
  PileReading out;
  double rMax = 0.0, yMin = INFINITY;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    if (inPile[k] == 0) continue;
    rMax = std::max(rMax, spheres[k].radius);
    yMin = std::min(yMin, spheres[k].y);
  }
  if (rMax == 0.0) return out;
  const auto bottom = [yMin](const PileSphere& s) { return s.y <= yMin + s.radius; };
  std::int64_t bottomCount = 0;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    if (inPile[k] == 0 || !bottom(spheres[k])) continue;
    out.centreX += spheres[k].x, out.centreZ += spheres[k].z;
    ++bottomCount;
  }
  out.centreX /= static_cast<double>(bottomCount), out.centreZ /= static_cast<double>(bottomCount);
  const double x0 = out.centreX, z0 = out.centreZ;

  // Top height: each grain's highest sphere top among its spheres near the apex.
  const double apexRadius = cFillCellDiameters * 2.0 * rMax;
  std::map<std::int64_t, double> grainTop;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const PileSphere& s = spheres[k];
    if (inPile[k] == 0 || std::hypot(s.x - x0, s.z - z0) > apexRadius) continue;
    const auto found = grainTop.find(s.grain);
    if (found == grainTop.end()) grainTop.emplace(s.grain, s.y + s.radius);
    else found->second = std::max(found->second, s.y + s.radius);
  }
  std::vector<double> tops;
  for (const auto& [grain, height] : grainTop) tops.push_back(height);
  std::sort(tops.begin(), tops.end(), std::greater<>());
  out.topGrains = std::min<std::int64_t>(cPileTopGrains, static_cast<std::int64_t>(tops.size()));
  if (out.topGrains > 0) {
    double sum = 0.0;
    for (std::int64_t k = 0; k < out.topGrains; ++k) sum += tops[static_cast<std::size_t>(k)];
    out.topHeightM = sum / static_cast<double>(out.topGrains);
  }

  // Footprint: the quantile radius of the bottom layer, read as the radius of an evenly covered disc.
  std::vector<double> rho;
  double radiusSum = 0.0;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const PileSphere& s = spheres[k];
    if (inPile[k] == 0 || !bottom(s)) continue;
    rho.push_back(std::hypot(s.x - x0, s.z - z0));
    radiusSum += s.radius;
  }
  out.bottomSpheres = static_cast<std::int64_t>(rho.size());
  out.footprintDiameterM = 2.0 * DiscRadius(rho, radiusSum / static_cast<double>(rho.size()));
  return out;
}

double DiscRadius(std::vector<double> rho, double meanRadius) {
  std::sort(rho.begin(), rho.end());
  const auto at = static_cast<std::size_t>(std::ceil(cFootprintShare * static_cast<double>(rho.size()))) - 1;
  return rho[std::min(at, rho.size() - 1)] / std::sqrt(cFootprintShare) + meanRadius;
}

}  // namespace repose
