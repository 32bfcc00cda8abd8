#include "clump/mass_properties.h"

#include "dem/clump_volume.h"

#include <algorithm>
#include <cmath>
#include <numbers>

// GCC 12 reports -Wmaybe-uninitialized inside Eigen's AVX-512 packet code once it is inlined here
// (a false positive located in GCC's own avx512fintrin.h, which the system-header rule misses).
// The warning state is tracked by location, so it goes off before the include that first reads
// those headers and stays off for this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>

namespace dem {

namespace {

constexpr double cPi = std::numbers::pi;

Quat ToQuat(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

/// Principal moments and axes of a symmetric inertia tensor, as a right-handed rotation.
void Diagonalise(const Eigen::Matrix3d& tensor, MassProperties& out) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensor);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  for (int k = 0; k < 3; ++k) out.inertia[k] = solver.eigenvalues()[k];
  out.principalToInput = ToQuat(Eigen::Quaterniond(axes).normalized());
}

}  // namespace

MassProperties TwoSphereUnion(double radius, double d, double density) {
  // Along the axis the union's cross-section is the larger of the two discs. With u the axial
  // coordinate from the nearer centre, rho^2 = R^2 - u^2 for u in [-d/2, R], mirrored at the
  // middle; every integral below is that of a polynomial in u over [-d/2, R], times two.
  const double r = radius, c = 0.5 * d, r2 = r * r;
  auto between = [&](auto antiderivative) { return antiderivative(r) - antiderivative(-c); };
  const double area = between([&](double u) { return r2 * u - u * u * u / 3.0; });
  const double quartic = between([&](double u) {  // integral of (R^2 - u^2)^2
    return r2 * r2 * u - 2.0 * r2 * u * u * u / 3.0 + u * u * u * u * u / 5.0;
  });
  const double offAxis = between([&](double u) {  // integral of (R^2 - u^2)(u + d/2)^2
    const double u2 = u * u, u3 = u2 * u;
    return r2 * u3 / 3.0 + c * r2 * u2 + c * c * r2 * u - u3 * u2 / 5.0 - c * u2 * u2 / 2.0 - c * c * u3 / 3.0;
  });
  MassProperties out;
  out.volume = 2.0 * cPi * area;
  out.mass = density * out.volume;
  // Disc of radius rho: axial moment (pi/2) rho^4, diametral (pi/4) rho^4, plus pi rho^2 x^2 off
  // centre (parallel axes).
  out.inertia[0] = density * 2.0 * (cPi / 2.0) * quartic;
  out.inertia[1] = out.inertia[2] = density * 2.0 * ((cPi / 4.0) * quartic + cPi * offAxis);
  return out;
}

MassProperties NumericalUnion(const std::vector<ClumpSphere>& spheres, double density, int resolution) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const ClumpSphere& s : spheres) {
    const double c[3] = {s.offset.x, s.offset.y, s.offset.z};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a] - s.radius), hi[a] = std::max(hi[a], c[a] + s.radius);
  }
  const double hy = (hi[1] - lo[1]) / resolution, hz = (hi[2] - lo[2]) / resolution, cell = hy * hz;
  double volume = 0, mx = 0, my = 0, mz = 0;
  double sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
  std::vector<std::pair<double, double>> chords;
  for (int iy = 0; iy < resolution; ++iy) {
    const double y = lo[1] + (iy + 0.5) * hy;
    for (int iz = 0; iz < resolution; ++iz) {
      const double z = lo[2] + (iz + 0.5) * hz;
      chords.clear();
      for (const ClumpSphere& s : spheres) {
        const double h2 = s.radius * s.radius - (y - s.offset.y) * (y - s.offset.y) - (z - s.offset.z) * (z - s.offset.z);
        if (h2 > 0.0) chords.emplace_back(s.offset.x - std::sqrt(h2), s.offset.x + std::sqrt(h2));
      }
      if (chords.empty()) continue;
      std::sort(chords.begin(), chords.end());
      // Merge overlapping chords so shared volume counts once; integrate 1, x, x^2 exactly.
      double length = 0, first = 0, second = 0;
      double a = chords[0].first, b = chords[0].second;
      auto close = [&] {
        length += b - a;
        first += (b * b - a * a) / 2.0;
        second += (b * b * b - a * a * a) / 3.0;
      };
      for (std::size_t k = 1; k < chords.size(); ++k) {
        if (chords[k].first > b) {
          close();
          a = chords[k].first;
        }
        b = std::max(b, chords[k].second);
      }
      close();
      volume += length * cell;
      mx += first * cell, my += y * length * cell, mz += z * length * cell;
      sxx += second * cell, syy += y * y * length * cell, szz += z * z * length * cell;
      sxy += y * first * cell, sxz += z * first * cell, syz += y * z * length * cell;
    }
  }
  MassProperties out;
  out.volume = volume;
  out.mass = density * volume;
  out.centre = {mx / volume, my / volume, mz / volume};
  const Eigen::Vector3d g(out.centre.x, out.centre.y, out.centre.z);
  Eigen::Matrix3d second;  // integral of r r^T about the centre of mass
  second << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
  second -= volume * g * g.transpose();
  const Eigen::Matrix3d tensor = density * (second.trace() * Eigen::Matrix3d::Identity() - second);
  Diagonalise(tensor, out);
  return out;
}

MassProperties UnionMassProperties(const std::vector<ClumpSphere>& spheres, double density) {
  if (spheres.size() == 1) {
    const double r = spheres[0].radius;
    MassProperties out;
    out.volume = 4.0 / 3.0 * cPi * r * r * r;
    out.mass = density * out.volume;
    out.centre = spheres[0].offset;
    out.inertia[0] = out.inertia[1] = out.inertia[2] = 0.4 * out.mass * r * r;
    return out;
  }
  if (spheres.size() == 2 && spheres[0].radius == spheres[1].radius) {
    const Eigen::Vector3d a(spheres[0].offset.x, spheres[0].offset.y, spheres[0].offset.z);
    const Eigen::Vector3d b(spheres[1].offset.x, spheres[1].offset.y, spheres[1].offset.z);
    const double d = (b - a).norm();
    // Offsets given in a turned frame may put touching spheres a rounding error beyond 2r.
    if (d <= 2.0 * spheres[0].radius * (1.0 + 1e-12)) {
      MassProperties out = TwoSphereUnion(spheres[0].radius, std::min(d, 2.0 * spheres[0].radius), density);
      const Eigen::Vector3d mid = 0.5 * (a + b);
      out.centre = {mid.x(), mid.y(), mid.z()};
      // The closed form's axis is x: rotate it onto the line of centres.
      const Eigen::Vector3d axis = d > 0.0 ? Eigen::Vector3d((b - a) / d) : Eigen::Vector3d::UnitX();
      out.principalToInput = ToQuat(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), axis).normalized());
      return out;
    }
  }
  return NumericalUnion(spheres, density);
}

double UnionVolume(const std::vector<ClumpSphere>& spheres) { return UnionMassProperties(spheres, 1.0).volume; }

}  // namespace dem
