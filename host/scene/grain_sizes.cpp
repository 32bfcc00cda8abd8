#include "scene/grain_sizes.h"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/lognormal.hpp>

namespace repose {

namespace {

/// The scale factor of `classes` classes of equal number, each at its own mid-probability (its
/// median), of a distribution given by its quantile over [pLo, pHi].
template <class Quantile>
SizeClasses EqualNumberClasses(int classes, double pLo, double pHi, Quantile quantile) {
  SizeClasses out;
  for (int k = 0; k < classes; ++k) {
    const double p = pLo + (pHi - pLo) * (k + 0.5) / classes;
    out.classes.push_back({quantile(p), 1.0 / classes});
  }
  return out;
}

}  // namespace

std::vector<dem::ClumpSphere> TwoSpheres(double radius, double d) {
  if (d == 0.0) return {{{0.0, 0.0, 0.0}, radius}};
  return {{{-0.5 * d, 0.0, 0.0}, radius}, {{0.5 * d, 0.0, 0.0}, radius}};
}

std::vector<dem::ClumpSphere> GrainTemplate(const ReposeSettings& settings) {
  return settings.grainSpheres.empty() ? TwoSpheres(settings.sphereRadius, settings.d) : settings.grainSpheres;
}

std::vector<dem::ClumpSphere> Scaled(const std::vector<dem::ClumpSphere>& spheres, double factor) {
  std::vector<dem::ClumpSphere> out = spheres;
  for (dem::ClumpSphere& s : out) {
    s.offset = {s.offset.x * factor, s.offset.y * factor, s.offset.z * factor};
    s.radius *= factor;
  }
  return out;
}

double SieveSize(const std::vector<dem::ClumpSphere>& spheres) {
  double largest = 0.0;
  for (const dem::ClumpSphere& s : spheres) largest = std::max(largest, s.radius);
  return 2.0 * largest;
}

SizeClasses GrainSizeClasses(const ReposeSettings& settings) {
  const GrainSizeSpec& size = settings.size;
  using EKind = GrainSizeSpec::EKind;
  if (size.kind == EKind::Uniform) {
    return EqualNumberClasses(size.classes, 0.0, 1.0, [&](double p) { return size.min + p * (size.max - size.min); });
  }
  if (size.kind == EKind::Lognormal) {
    const boost::math::lognormal_distribution<double> law(std::log(size.median), size.spread);
    const double pLo = size.min > 0.0 ? boost::math::cdf(law, size.min) : 0.0;
    const double pHi = size.max > 0.0 ? boost::math::cdf(law, size.max) : 1.0;
    return EqualNumberClasses(size.classes, pLo, pHi, [&](double p) { return boost::math::quantile(law, p); });
  }
  if (size.kind == EKind::Sieve) {
    // A grain retained between two sieves is as wide as their geometric mean.
    SizeClasses out;
    out.byMass = true;
    const double width = SieveSize(GrainTemplate(settings));
    double total = 0.0;
    for (const double f : size.massFraction) total += f;
    for (std::size_t k = 0; k + 1 < size.sieveMm.size(); ++k) {
      if (size.massFraction[k] == 0.0) continue;
      const double mm = std::sqrt(size.sieveMm[k] * size.sieveMm[k + 1]);
      out.classes.push_back({1.0e-3 * mm / width, size.massFraction[k] / total});
    }
    return out;
  }
  return SizeClasses{{SizeClass{}}, false};
}

double SmallestGrainSphere(const ReposeSettings& settings) {
  double smallest = INFINITY;
  for (const dem::ClumpSphere& s : GrainTemplate(settings)) smallest = std::min(smallest, s.radius);
  return smallest * GrainSizeClasses(settings).classes.front().scale;
}

double LargestGrainWidth(const ReposeSettings& settings) {
  const double largestScale = GrainSizeClasses(settings).classes.back().scale;
  if (settings.grainSpheres.empty()) return (2.0 * settings.sphereRadius + settings.d) * largestScale;
  double reach = 0.0;
  for (const dem::ClumpSphere& s : settings.grainSpheres)
    reach = std::max(reach, std::hypot(s.offset.x, s.offset.y, s.offset.z) + s.radius);
  return 2.0 * reach * largestScale;
}

}  // namespace repose
