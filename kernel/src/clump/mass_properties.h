#pragma once
/// Mass, centre of mass and principal inertia of a union of spheres (overlaps counted once),
/// docs/design.md section 3. Two equal spheres have a closed form; any union has a numerical form
/// (exact along one axis, midpoint rule over the other two) that also checks the closed form.

#include <cstdint>
#include <vector>

#include "dem/scene_desc.h"

namespace dem {

struct MassProperties {
  double volume = 0.0;               ///< (unit: m^3)
  double mass = 0.0;                 ///< (unit: kg)
  Vec3 centre;                       ///< centre of mass in the input frame (unit: m)
  double inertia[3] = {0, 0, 0};     ///< principal moments about the centre (unit: kg m^2)
  /// Rotation from the principal frame to the input frame (principal axes as its columns).
  Quat principalToInput;
};

/// Two spheres of radius r whose centres are d apart (0 <= d <= 2r), density rho: the union is
/// axisymmetric; moments are (axial, perpendicular, perpendicular) with the axis along x.
MassProperties TwoSphereUnion(double radius, double d, double density);

/// Any union, by integration over a `resolution` x `resolution` grid of lines parallel to x
/// (the chord lengths are exact, so the error comes only from the rim of the silhouette). At the
/// default 1000 the error is within 1e-5 of the volume, the grain's length and its largest moment
/// (docs/design.md section 3; tests/unit/test_clump_mass.cpp holds it to that against exact values).
MassProperties NumericalUnion(const std::vector<ClumpSphere>& spheres, double density, int resolution = 1000);

/// The mass properties the kernel uses: the closed form for two equal spheres (in any
/// orientation), the numerical form otherwise.
MassProperties UnionMassProperties(const std::vector<ClumpSphere>& spheres, double density);

}  // namespace dem
