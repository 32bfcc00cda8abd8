/// LIGGGHTS's rolling model (model.rolling = "liggghts_cdt", ERollingModel::RelativeSpin) against
/// its formula: between two spheres M = mu_r F_n R* w_hat, w the spin of i relative to j, less its
/// part along the normal; i takes -M, j +M. Two equal spheres pressed together and turning like
/// gears (omega_j = -omega_i across the normal, so their contact points move together and no
/// tangential force arises), with a spin about the normal as well, which the model ignores.

#include <catch2/catch.hpp>

#include <cmath>

#include "support/hertz_theory.h"
#include "support/scene_builders.h"

using namespace dem;
using namespace dem::test;

TEST_CASE("LIGGGHTS's rolling model turns two spheres by mu_r F_n R* along their relative spin, less torsion",
          "[regression][contact][rolling]") {
  const MaterialDesc grain = SoftGrain();
  const MaterialProps p = Props(grain);
  const double r = 0.0038, overlap = 1.0e-5, muR = 0.05;
  const double dt = 1.0e-7;  // short: the overlap hardly changes in the one step measured
  SceneDesc scene = TwoSpheresHeadOn(grain, r, r, 0.0, -overlap, ContactLaw{0.5, 0.5, muR}, dt);
  // Spins: about z opposite (gears), about the normal x on i only.
  scene.bodies[0].angularVelocity = {2.0, 0.0, 5.0};
  scene.bodies[1].angularVelocity = {0.0, 0.0, -5.0};
  scene.rollingModel = ERollingModel::RelativeSpin;
  OwnedWorld world(scene);
  REQUIRE(world->Step(1).Ok());

  // Velocity Verlet: omega(dt) = omega(0) + dt (M(0) + M(dt)) / (2 I), and M barely moves in one step.
  const double fn = HertzConstant(EffectiveYoungsModulus(p, p), EffectiveRadius(r, r)) * std::pow(overlap, 1.5);
  const double w[3] = {2.0, 0.0, 10.0};  // omega_i - omega_j
  const double size = muR * fn * EffectiveRadius(r, r) / std::sqrt(w[0] * w[0] + w[2] * w[2]);
  const double inertia = SphereInertia(SphereMass(grain.density, r), r);
  const double expected = -dt * size * w[2] / inertia;  // the z part; the x part (along n) is removed
  const Vec3 wi = world->Body(0).angularVelocity, wj = world->Body(1).angularVelocity;
  CHECK(RelError(wi.z - 5.0, expected) < 1e-3);
  CHECK(RelError(wj.z + 5.0, -expected) < 1e-3);
  CHECK(std::fabs(wi.x - 2.0) < 1e-9 * std::fabs(expected));  // no torsion torque
  CHECK(std::fabs(wj.x) < 1e-9 * std::fabs(expected));
  CHECK(std::fabs(wi.y) < 1e-9 * std::fabs(expected));

  // EDEM's model on the same scene turns each sphere against its own spin instead, torsion and all.
  scene.rollingModel = ERollingModel::OwnSpin;
  OwnedWorld edem(scene);
  REQUIRE(edem->Step(1).Ok());
  CHECK(edem->Body(0).angularVelocity.x < 2.0);
}
