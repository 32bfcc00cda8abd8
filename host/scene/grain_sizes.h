#pragma once
/// The repose test's grain (docs/repose-test.md, "The grain and its sizes"): its spheres at scale 1
/// and the size classes of [repose.size], each a scale factor of those spheres. A class is one
/// clump template in the kernel, so the classes are few: at most cMaxSizeClasses.

#include <cstddef>
#include <vector>

#include "dem/scene_desc.h"
#include "scene/scene_file.h"

namespace repose {

/// repose.grain.spheres holds 1 to this many spheres.
inline constexpr std::size_t cMaxGrainSpheres = 16;
/// repose.size.classes, and the sieve classes (sieve_mm: one more entry), are at most this many.
inline constexpr int cMaxSizeClasses = 16;

/// Two spheres of `radius` with centres `d` apart along the body x axis, or one sphere when d = 0.
std::vector<dem::ClumpSphere> TwoSpheres(double radius, double d);

/// The grain at scale 1: repose.grain.spheres, or the paper's two spheres of d and sphere_radius.
std::vector<dem::ClumpSphere> GrainTemplate(const ReposeSettings& settings);

/// `spheres` with every offset and radius times `factor`.
std::vector<dem::ClumpSphere> Scaled(const std::vector<dem::ClumpSphere>& spheres, double factor);

/// A grain's sieve size: the diameter of its largest sphere (a chain's width). (unit: m)
double SieveSize(const std::vector<dem::ClumpSphere>& spheres);

/// One size class: the grains of the template scaled by `scale`, making up `share` of the fill's
/// mass (sieve classes) or of its number of grains (uniform, lognormal, a single size).
struct SizeClass {
  double scale = 1.0;
  double share = 1.0;
};

struct SizeClasses {
  std::vector<SizeClass> classes;  ///< ascending in scale; shares sum to 1
  bool byMass = false;             ///< shares are of the mass (sieve), else of the number
};

/// The classes of repose.size: one class of scale 1 when there is no [repose.size]; a sieve class
/// per pair of apertures, scaled to their geometric mean; `classes` classes of equal number at the
/// mid-probability quantiles of a uniform or (truncated) lognormal scale factor.
SizeClasses GrainSizeClasses(const ReposeSettings& settings);

/// The smallest sphere radius of any grain of the fill (the Rayleigh step and the skin follow it),
/// and the largest width of any grain (2 x its bounding radius about the reference point). (unit: m)
double SmallestGrainSphere(const ReposeSettings& settings);
double LargestGrainWidth(const ReposeSettings& settings);

}  // namespace repose
