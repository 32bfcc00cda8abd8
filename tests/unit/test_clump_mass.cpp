// Mass properties of the two-sphere union: the closed form against numerical integration.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "clump/mass_properties.h"

using namespace dem;

TEST_CASE("two-sphere union: closed form equals numerical integration", "[clump]") {
  const double r = 0.0038, rho = 1180.0;
  const double fraction = GENERATE(0.0, 0.25, 0.5, 0.75, 1.0);
  const double d = fraction * 2.0 * r;
  const MassProperties exact = TwoSphereUnion(r, d, rho);
  // Numerically, off-centre and tilted, so that the centre and the axes must be found too.
  const double s = std::sqrt(0.5);
  const Vec3 centre{0.001, -0.002, 0.0005}, axis{s, s, 0.0};
  const std::vector<ClumpSphere> spheres{
      {{centre.x - 0.5 * d * axis.x, centre.y - 0.5 * d * axis.y, centre.z}, r},
      {{centre.x + 0.5 * d * axis.x, centre.y + 0.5 * d * axis.y, centre.z}, r}};
  const MassProperties numeric = NumericalUnion(spheres, rho, 1000);
  INFO("d/dmax " << fraction);
  // Design.md's volume formula.
  const double lens = std::numbers::pi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
  CHECK(exact.volume == Approx(2.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r - lens).epsilon(1e-12));
  CHECK(numeric.mass == Approx(exact.mass).epsilon(1e-3));
  CHECK(std::hypot(numeric.centre.x - centre.x, numeric.centre.y - centre.y, numeric.centre.z - centre.z) < 1e-3 * r);
  // Principal moments, sorted: exact (axial, perp, perp); the eigen solver sorts ascending.
  double e[3] = {exact.inertia[0], exact.inertia[1], exact.inertia[2]};
  std::sort(e, e + 3);
  for (int k = 0; k < 3; ++k) CHECK(numeric.inertia[k] == Approx(e[k]).epsilon(1e-3));
  if (fraction == 0.0) CHECK(exact.inertia[0] == Approx(0.4 * exact.mass * r * r).epsilon(1e-12));
  // The kernel's choice for two equal spheres is the closed form, placed and turned.
  const MassProperties used = UnionMassProperties(spheres, rho);
  CHECK(used.mass == Approx(exact.mass).epsilon(1e-14));
  CHECK(used.centre.x == Approx(centre.x).epsilon(1e-12));
}

TEST_CASE("numerical union of three spheres is consistent", "[clump]") {
  // A chain of three touching-ish spheres: symmetric, so the centre is the middle sphere's.
  const double r = 0.002;
  const std::vector<ClumpSphere> chain{{{-0.003, 0, 0}, r}, {{0, 0, 0}, r}, {{0.003, 0, 0}, r}};
  const MassProperties p = NumericalUnion(chain, 1000.0, 600);
  CHECK(std::fabs(p.centre.x) < 1e-3 * r);
  CHECK(p.mass < 3.0 * 1000.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
  CHECK(p.inertia[1] == Approx(p.inertia[2]).epsilon(1e-3));
}

// The numerical union against values derived by hand, for the shapes a user's grain may have. The
// bound the tests hold it to is the one docs/design.md states for the kernel's 1000 x 1000 lines.
namespace {

constexpr double cQuadratureBound = 1e-5;  ///< relative, on volume, centre and each principal moment (worst seen: 2.8e-6)

/// Exact moments of an axisymmetric union of spheres centred on the x axis whose profile is the
/// disc of radius^2 q_i(x) = r_i^2 - (x - c_i)^2 of one sphere at a time, in order along x (a chain:
/// each overlaps only its neighbours, and every sphere shows beyond them). Each piece is a
/// polynomial of degree <= 4 in x, integrated exactly by 3-point Gauss-Legendre.
struct AxisMoments {
  double volume, centre, axial, perpendicular;  // moments per unit density
};

AxisMoments ChainMoments(const std::vector<double>& c, const std::vector<double>& r) {
  std::vector<double> cut{c.front() - r.front()};
  for (std::size_t i = 0; i + 1 < c.size(); ++i)  // where q_i = q_{i+1}
    cut.push_back((r[i] * r[i] - r[i + 1] * r[i + 1] + c[i + 1] * c[i + 1] - c[i] * c[i]) / (2.0 * (c[i + 1] - c[i])));
  cut.push_back(c.back() + r.back());
  const double node[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, weight[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const auto integrate = [&](auto f) {
    double sum = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double mid = 0.5 * (cut[i] + cut[i + 1]), half = 0.5 * (cut[i + 1] - cut[i]);
      for (int k = 0; k < 3; ++k) {
        const double x = mid + half * node[k];
        sum += half * weight[k] * f(x, r[i] * r[i] - (x - c[i]) * (x - c[i]));
      }
    }
    return sum;
  };
  const double pi = std::numbers::pi;
  AxisMoments m{};
  m.volume = pi * integrate([](double, double q) { return q; });
  m.centre = pi * integrate([](double x, double q) { return q * x; }) / m.volume;
  m.axial = 0.5 * pi * integrate([](double, double q) { return q * q; });
  m.perpendicular = pi * integrate([&](double x, double q) { return 0.25 * q * q + q * (x - m.centre) * (x - m.centre); });
  return m;
}

double SphereVolume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

/// The lens two spheres r1, r2 with centres d apart share (r1 - r2 < d < r1 + r2).
double LensVolume(double r1, double r2, double d) {
  return std::numbers::pi * (r1 + r2 - d) * (r1 + r2 - d) * (d * d + 2 * d * (r1 + r2) - 3 * (r1 - r2) * (r1 - r2)) / (12 * d);
}

void CheckWithin(double numeric, double exact, double scale, const char* what) {
  INFO(what << ": numeric " << numeric << ", exact " << exact << ", relative error " << (numeric - exact) / scale);
  CHECK(std::fabs(numeric - exact) <= cQuadratureBound * scale);
}

std::vector<double> Sorted(const double (&v)[3]) {
  std::vector<double> out(v, v + 3);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("numerical union of a chain of three unequal spheres is within its bound of the exact one", "[clump]") {
  // A wheat-like chain along a tilted axis: radii 1.5, 2 and 1.2 mm, neighbours overlapping.
  const std::vector<double> c{-0.0024, 0.0, 0.0021}, r{0.0015, 0.002, 0.0012};
  const AxisMoments exact = ChainMoments(c, r);
  // "Sum of the spheres less the lens caps": the profile integral must agree with it.
  CHECK(exact.volume == Approx(SphereVolume(r[0]) + SphereVolume(r[1]) + SphereVolume(r[2]) -
                               LensVolume(r[0], r[1], c[1] - c[0]) - LensVolume(r[1], r[2], c[2] - c[1]))
                            .epsilon(1e-13));
  const double s = std::sqrt(1.0 / 3.0), rho = 1000.0;
  const Vec3 base{0.0005, -0.001, 0.0002};
  std::vector<ClumpSphere> chain;
  for (int k = 0; k < 3; ++k) chain.push_back({{base.x + c[k] * s, base.y + c[k] * s, base.z + c[k] * s}, r[k]});
  const MassProperties p = UnionMassProperties(chain, rho);
  const double length = c.back() + r.back() - c.front() + r.front();
  CheckWithin(p.volume, exact.volume, exact.volume, "volume");
  CheckWithin(p.centre.x, base.x + exact.centre * s, length, "centre x");
  CheckWithin(p.centre.z, base.z + exact.centre * s, length, "centre z");
  const std::vector<double> moments = Sorted(p.inertia);  // axial is the smallest
  CheckWithin(moments[0], rho * exact.axial, rho * exact.perpendicular, "axial moment");
  CheckWithin(moments[1], rho * exact.perpendicular, rho * exact.perpendicular, "perpendicular moment");
  CheckWithin(moments[2], rho * exact.perpendicular, rho * exact.perpendicular, "perpendicular moment");
}

TEST_CASE("numerical union of a tetrahedral four is within its bound of the exact one", "[clump]") {
  // Four spheres r at the corners of a regular tetrahedron of edge e = 1.8 r: each pair overlaps in
  // a lens, no three share a point (a face's circumradius e / sqrt(3) exceeds r).
  const double r = 0.002, e = 1.8 * r, s = e / (2.0 * std::sqrt(2.0)), rho = 1500.0;
  const std::vector<ClumpSphere> four{{{s, s, s}, r}, {{s, -s, -s}, r}, {{-s, s, -s}, r}, {{-s, -s, s}, r}};
  const double lens = LensVolume(r, r, e);
  const double volume = 4.0 * SphereVolume(r) - 6.0 * lens;
  // Integral of |x|^2 over the union: the spheres' (3/5 r^2 + D^2 each, D^2 = 3 s^2) less each
  // lens's about its own centre (a two-sphere chain's moments less its two spheres') plus V s^2.
  const AxisMoments pair = ChainMoments({-0.5 * e, 0.5 * e}, {r, r});
  // Integral of |x - m|^2 over the pair: y^2 + z^2 is the axial moment, x^2 the perpendicular one
  // less its y^2, half the axial.
  const double pairSecond = pair.perpendicular + 0.5 * pair.axial;
  const double sphereSecond = SphereVolume(r) * 0.6 * r * r;
  const double lensSecond = 2.0 * (sphereSecond + SphereVolume(r) * 0.25 * e * e) - pairSecond;
  const double second = 4.0 * SphereVolume(r) * (0.6 * r * r + 3.0 * s * s) - 6.0 * (lensSecond + lens * s * s);
  const double moment = rho * 2.0 / 3.0 * second;  // the tensor is isotropic by symmetry
  const MassProperties p = UnionMassProperties(four, rho);
  CheckWithin(p.volume, volume, volume, "volume");
  CheckWithin(std::hypot(p.centre.x, p.centre.y, p.centre.z), 0.0, 2.0 * (std::sqrt(3.0) * s + r), "centre");
  for (int k = 0; k < 3; ++k) CheckWithin(p.inertia[k], moment, moment, "moment");
}

TEST_CASE("numerical union of spheres that do not touch is the sum of the spheres", "[clump]") {
  // Two spheres r1 at (+-a, 0, 0) and one r2 at (0, b, 0), apart: mirror symmetry in x makes x, y
  // and z the principal axes; each moment is the spheres' own plus the parallel-axis terms.
  const double r1 = 0.001, r2 = 0.0015, a = 0.0016, b = 0.003, rho = 900.0;
  const std::vector<ClumpSphere> apart{{{-a, 0, 0}, r1}, {{a, 0, 0}, r1}, {{0, b, 0}, r2}};
  const double m1 = rho * SphereVolume(r1), m2 = rho * SphereVolume(r2), mass = 2 * m1 + m2;
  const double y = m2 * b / mass, own = 2 * 0.4 * m1 * r1 * r1 + 0.4 * m2 * r2 * r2;
  const double ixx = own + 2 * m1 * y * y + m2 * (b - y) * (b - y), iyy = own + 2 * m1 * a * a;
  const double moments[3] = {ixx, iyy, ixx + iyy - own};
  const MassProperties p = UnionMassProperties(apart, rho);
  CheckWithin(p.mass, mass, mass, "mass");
  CheckWithin(p.centre.y, y, b + r1 + r2, "centre y");
  CheckWithin(p.centre.x, 0.0, b + r1 + r2, "centre x");
  const std::vector<double> numeric = Sorted(p.inertia), exact = Sorted(moments);
  for (int k = 0; k < 3; ++k) CheckWithin(numeric[k], exact[k], exact[2], "moment");
}
