// The rolling lever of a two-sphere grain (simulation.rolling_lever): a dumbbell rolling on its
// two spheres across a floor, about its own long axis, decelerates as the CDT torque with each
// lever predicts. Per sphere the normal force is M g / 2 and the torque mu_r |F_n| R_i opposes the
// spin, so rolling without slip at v = omega a gives
//   dv/dt = -mu_r g (L / a) / (1 + I_axis / (M a^2)),
// with a = R - dn/2 the contact point's distance from the sphere's centre and L the lever:
// L = a for "sphere" (docs/design.md) and L = sqrt((d/2)^2 + a^2) for "body" (the contact point's
// distance from the grain's centre of mass). The ratio of the two decelerations is L / a, whatever
// the inertia.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "clump/mass_properties.h"
#include "support/hertz_theory.h"
#include "support/scene_builders.h"

using namespace dem;
using namespace dem::test;

namespace {

constexpr double cG = 9.81, cRadius = 0.0038, cD = 0.0057, cMuR = 0.05, cV0 = 0.1;

/// The contact point's distance from each sphere's centre when the grain rests on both spheres.
double ContactArm(const MaterialDesc& grain, const MassProperties& p) {
  const double overlap = StaticOverlap(0.5 * p.mass * cG, EffectiveYoungsModulus(Props(grain), Props(grain)), cRadius);
  return ContactLeverArm(cRadius, overlap);
}

/// The measured deceleration (least-squares slope of v(t) over 10% .. 90% of the predicted
/// rolling time) of the dumbbell with the given lever.
double MeasuredDeceleration(ERollingLever lever, double predicted) {
  const MaterialDesc grain = SoftGrain();
  const MassProperties p = TwoSphereUnion(cRadius, cD, grain.density);
  const double a = ContactArm(grain, p);
  // The grain's axis along z, rolling in +x over a floor with normal +y: v = -omega_z a.
  // Centres at the static overlap dn = 2 (R - a) above the floor.
  SceneDesc scene = SphereAbovePlane(grain, grain, cRadius, 2.0 * a - cRadius, {cV0, 0.0, 0.0}, {0.0, 0.0, -cV0 / a},
                                     ContactLaw{0.5, 0.5, cMuR}, {0.0, -cG, 0.0}, 0.0);
  scene.bodies[0].spheres = {{{0.0, 0.0, -0.5 * cD}, cRadius}, {{0.0, 0.0, 0.5 * cD}, cRadius}};
  scene.rollingLever = lever;
  OwnedWorld world(scene);

  const double stopTime = cV0 / predicted;
  double st = 0, sv = 0, stt = 0, stv = 0;
  int n = 0;
  while (world->Time() < 0.9 * stopTime) {
    REQUIRE(world->Step(1).Ok());
    const double t = world->Time(), v = world->Body(0).velocity.x;
    if (t < 0.1 * stopTime) continue;
    st += t, sv += v, stt += t * t, stv += t * v;
    ++n;
  }
  REQUIRE(n > 100);
  return -(n * stv - st * sv) / (n * stt - st * st);
}

}  // namespace

TEST_CASE("A rolling two-sphere grain decelerates as its rolling lever predicts", "[regression][contact][rolling][clump]") {
  const MassProperties p = TwoSphereUnion(cRadius, cD, SoftGrain().density);
  const double a = ContactArm(SoftGrain(), p), bodyLever = std::sqrt(0.25 * cD * cD + a * a);
  const auto predict = [&](double lever) { return cMuR * cG * (lever / a) / (1.0 + p.inertia[0] / (p.mass * a * a)); };
  const double sphereTheory = predict(a), bodyTheory = predict(bodyLever);
  const double sphereMeasured = MeasuredDeceleration(ERollingLever::Sphere, sphereTheory);
  const double bodyMeasured = MeasuredDeceleration(ERollingLever::Body, bodyTheory);
  const double ratio = bodyMeasured / sphereMeasured, ratioTheory = bodyLever / a;
  std::printf(
      "MEASURED: rolling dumbbell d = %.1f mm, mu_r = %.2f: deceleration with the sphere lever %.6f m/s^2 (theory "
      "%.6f, err %.3e), with the body lever %.6f (theory %.6f, err %.3e); ratio %.5f (L/a = %.5f, err %.3e)\n",
      cD * 1e3, cMuR, sphereMeasured, sphereTheory, RelError(sphereMeasured, sphereTheory), bodyMeasured, bodyTheory,
      RelError(bodyMeasured, bodyTheory), ratio, ratioTheory, RelError(ratio, ratioTheory));
  std::fflush(stdout);
  CHECK(RelError(sphereMeasured, sphereTheory) < 0.02);
  CHECK(RelError(bodyMeasured, bodyTheory) < 0.02);
  CHECK(RelError(ratio, ratioTheory) < 0.005);
}

TEST_CASE("The body lever is refused for the float contact law, naming the key", "[regression][contact][rolling]") {
  SceneDesc scene = SphereAbovePlane(SoftGrain(), SoftGrain(), cRadius, cRadius, {}, {}, ContactLaw{0.5, 0.5, cMuR},
                                     {0.0, -cG, 0.0}, 0.0);
  scene.rollingLever = ERollingLever::Body;
  scene.precision = EPrecision::Float;
  CHECK_THROWS_WITH(OwnedWorld(scene), Catch::Contains("SceneDesc::rollingLever"));
}
